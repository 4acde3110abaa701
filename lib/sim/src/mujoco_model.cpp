#include "mujoco_model.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

namespace dcmstress::sim {
namespace {

constexpr const char* kFileName = "robot.xml";

/// Appends numbers in their shortest round-trip form, space separated.
class Text {
 public:
  Text& operator<<(const std::string& s) {
    out_ += s;
    return *this;
  }
  Text& operator<<(const char* s) {
    out_ += s;
    return *this;
  }
  Text& operator<<(double x) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
    out_.append(buffer.data(), result.ptr);
    return *this;
  }
  Text& operator<<(int x) { return *this << std::to_string(x); }
  Text& operator<<(const Eigen::Vector3d& v) { return *this << v.x() << " " << v.y() << " " << v.z(); }
  /// MuJoCo's quaternion order: w x y z.
  Text& operator<<(const Eigen::Quaterniond& q) {
    return *this << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  }
  std::string str() && { return std::move(out_); }

 private:
  std::string out_;
};

Eigen::Quaterniond rotation(const Eigen::Isometry3d& X) { return Eigen::Quaterniond(X.linear()).normalized(); }

void write_geom(Text& xml, const CollisionPrimitive& p, int segment, int index, double friction) {
  xml << "<geom name=\"s" << segment << "_g" << index << "\" ";
  switch (p.kind) {
    case CollisionPrimitive::Kind::kBox: xml << "type=\"box\" size=\"" << Eigen::Vector3d(0.5 * p.size); break;
    case CollisionPrimitive::Kind::kCylinder:
      xml << "type=\"cylinder\" size=\"" << p.size.x() << " " << 0.5 * p.size.y();
      break;
    case CollisionPrimitive::Kind::kSphere: xml << "type=\"sphere\" size=\"" << p.size.x(); break;
    case CollisionPrimitive::Kind::kHull:
      xml << "type=\"mesh\" margin=\"" << kMujocoMeshMargin << "\" gap=\"" << kMujocoMeshMargin << "\" mesh=\"s"
          << segment << "_m" << index;
      break;
  }
  xml << "\" pos=\"" << Eigen::Vector3d(p.X_owner_shape.translation()) << "\" quat=\"" << rotation(p.X_owner_shape)
      << "\" contype=\"0\" conaffinity=\"1\" condim=\"3\" priority=\"1\" friction=\"" << friction << " 0 0\"/>\n";
}

void write_body(Text& xml, const RobotDescription& robot, const SimConfig& config,
                const std::vector<int>& foot_of_segment, int s) {
  const Segment& segment = robot.segments[s];
  xml << "<body name=\"s" << s << "\" pos=\"" << Eigen::Vector3d(segment.X_parent_joint.translation()) << "\" quat=\""
      << rotation(segment.X_parent_joint) << "\">\n";
  if (s == 0) {
    if (!config.fixed_base) xml << "<freejoint/>\n";
  } else {
    xml << "<joint type=\"hinge\" pos=\"0 0 0\" axis=\"" << segment.axis << "\"";
    if (segment.limited) {
      xml << " limited=\"true\" range=\"" << segment.lower << " " << segment.upper << "\" solreflimit=\""
          << kMujocoLimitTimeConstant << " 1\"";
    }
    xml << "/>\n";
  }
  xml << "<inertial pos=\"" << Eigen::Vector3d(segment.X_segment_com.translation()) << "\" quat=\""
      << rotation(segment.X_segment_com) << "\" mass=\"" << segment.mass << "\" diaginertia=\""
      << segment.principal_inertia << "\"/>\n";
  const double own = foot_of_segment[s] >= 0 ? config.foot_friction : config.link_friction;
  for (std::size_t k = 0; k < segment.shapes.size(); ++k) {
    write_geom(xml, segment.shapes[k], s, static_cast<int>(k), own * config.ground_friction);
  }
  for (std::size_t c = 0; c < robot.segments.size(); ++c) {
    if (robot.segments[c].parent == s) write_body(xml, robot, config, foot_of_segment, static_cast<int>(c));
  }
  xml << "</body>\n";
}

/// A mesh asset per hull, named after its geom: our hull's vertices, of which
/// MuJoCo takes the convex hull again (the same one). Nothing without hulls.
void write_mesh_assets(Text& xml, const RobotDescription& robot) {
  bool open = false;
  for (std::size_t s = 0; s < robot.segments.size(); ++s) {
    const std::vector<CollisionPrimitive>& shapes = robot.segments[s].shapes;
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      if (shapes[k].kind != CollisionPrimitive::Kind::kHull) continue;
      if (!open) xml << "<asset>\n";
      open = true;
      xml << "<mesh name=\"s" << static_cast<int>(s) << "_m" << static_cast<int>(k) << "\" vertex=\"";
      for (std::size_t v = 0; v < shapes[k].vertices.size(); ++v) xml << (v > 0 ? " " : "") << shapes[k].vertices[v];
      xml << "\"/>\n";
    }
  }
  if (open) xml << "</asset>\n";
}

/// Explicit contact pairs between the geoms of different feet.
void write_foot_pairs(Text& xml, const RobotDescription& robot, const SimConfig& config,
                      const std::vector<int>& foot_of_segment) {
  const double mu = config.foot_friction * config.foot_friction;
  for (std::size_t a = 0; a < robot.segments.size(); ++a) {
    for (std::size_t b = a + 1; b < robot.segments.size(); ++b) {
      if (foot_of_segment[a] < 0 || foot_of_segment[b] < 0) continue;
      for (std::size_t i = 0; i < robot.segments[a].shapes.size(); ++i) {
        for (std::size_t j = 0; j < robot.segments[b].shapes.size(); ++j) {
          xml << "<pair geom1=\"s" << static_cast<int>(a) << "_g" << static_cast<int>(i) << "\" geom2=\"s"
              << static_cast<int>(b) << "_g" << static_cast<int>(j) << "\" condim=\"3\" friction=\"" << mu << " " << mu
              << " 0 0 0\"/>\n";
        }
      }
    }
  }
}

/// The height field's extent (MuJoCo's hfield size: half-lengths, elevation range, base).
void write_height_field_asset(Text& xml, const HeightField& h) {
  const auto [low, high] = std::minmax_element(h.heights.begin(), h.heights.end());
  xml << "<asset>\n<hfield name=\"terrain\" nrow=\"" << h.ny << "\" ncol=\"" << h.nx << "\" size=\""
      << 0.5 * (h.nx - 1) * h.cell << " " << 0.5 * (h.ny - 1) * h.cell << " "
      << std::max(*high - *low, kMujocoHeightFieldElevationMin) << " " << kMujocoHeightFieldBase << "\"/>\n</asset>\n";
}

/// The static world after the plane: boxes, then the height field.
void write_world_geoms(Text& xml, const World& world, double friction) {
  for (std::size_t k = 0; k < world.boxes.size(); ++k) {
    const WorldBox& box = world.boxes[k];
    xml << "<geom name=\"world_box" << static_cast<int>(k) << "\" type=\"box\" size=\"" << box.half_size << "\" pos=\""
        << Eigen::Vector3d(box.X_W_box.translation()) << "\" quat=\"" << rotation(box.X_W_box)
        << "\" contype=\"1\" conaffinity=\"0\" condim=\"3\" friction=\"" << friction << " 0 0\"/>\n";
  }
  if (world.height_field) {
    const HeightField& h = *world.height_field;
    const double low = *std::min_element(h.heights.begin(), h.heights.end());
    xml << "<geom name=\"terrain\" type=\"hfield\" hfield=\"terrain\" pos=\""
        << Eigen::Vector3d(h.p_W_center.x(), h.p_W_center.y(), low)
        << "\" contype=\"1\" conaffinity=\"0\" condim=\"3\" friction=\"" << friction << " 0 0\"/>\n";
  }
}

}  // namespace

std::string mujoco_mjcf(const RobotDescription& robot, const SimConfig& config, const World& world,
                        const std::vector<int>& foot_of_segment) {
  const bool rough = world.height_field.has_value();
  Text xml;
  xml << "<mujoco model=\"dcmstress\">\n"
      << "<compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" boundinertia=\"0\"/>\n"
      << "<option timestep=\"" << config.dt / config.substeps << "\" gravity=\"" << config.gravity_W
      << "\" integrator=\"Euler\" solver=\"Newton\" cone=\"elliptic\" impratio=\"" << kMujocoImpRatio << "\"/>\n"
      << "<size nconmax=\"" << (rough ? kMujocoMaxContactsHeightField : kMujocoMaxContacts) << "\" njmax=\""
      << (rough ? kMujocoMaxRowsHeightField : kMujocoMaxConstraintRows) << "\"/>\n"
      << "<default><geom solref=\"" << kMujocoContactTimeConstant << " 1\"/></default>\n";
  if (rough) write_height_field_asset(xml, *world.height_field);
  write_mesh_assets(xml, robot);
  xml << "<worldbody>\n"
      << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" ";
  if (world.base_height != 0.0) xml << "pos=\"0 0 " << world.base_height << "\" ";
  xml << "contype=\"1\" conaffinity=\"0\" condim=\"3\" friction=\"" << config.ground_friction << " 0 0\"/>\n";
  write_world_geoms(xml, world, config.ground_friction);
  write_body(xml, robot, config, foot_of_segment, 0);
  xml << "</worldbody>\n";
  if (config.foot_foot_collision) {
    xml << "<contact>\n";
    write_foot_pairs(xml, robot, config, foot_of_segment);
    xml << "</contact>\n";
  }
  xml << "</mujoco>\n";
  return std::move(xml).str();
}

void MujocoModelDeleter::operator()(mjModel_* model) const noexcept { mj_deleteModel(model); }

MujocoModelPtr compile_mujoco_model(const std::string& mjcf) {
  // mjVFS holds fixed arrays of about 2 MB: on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kFileName, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("MuJoCo: could not create the in-memory model file");
  }
  std::memcpy(vfs->filedata[vfs->nfile - 1], mjcf.data(), mjcf.size());
  std::array<char, 1000> error{};
  MujocoModelPtr model(mj_loadXML(kFileName, vfs.get(), error.data(), static_cast<int>(error.size())));
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("MuJoCo could not compile the robot model: ") + error.data());
  return model;
}

}  // namespace dcmstress::sim
