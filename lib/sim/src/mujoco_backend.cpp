// The whole robot in MuJoCo, behind PhysicsBackend (docs/mujoco.md).

#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "contact_sensing.hpp"
#include "mujoco_model.hpp"
#include "mujoco_world.hpp"
#include "physics_backend.hpp"

namespace dcmstress::sim {
namespace {

/// MuJoCo's process-wide warning handler, set once to one that prints
/// nothing: by default MuJoCo prints warnings and appends them to
/// MUJOCO_LOG.TXT in the working directory. The warnings stay counted in
/// mjData, and the backend turns the ones that mean divergence into errors.
void silence_mujoco_warnings() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = [](const char*) {}; });
}

struct DataDeleter {
  void operator()(mjData* data) const noexcept { mj_deleteData(data); }
};

Eigen::Vector3d vec3(const mjtNum* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }

class MujocoBackend final : public PhysicsBackend {
 public:
  MujocoBackend(const RobotDescription& robot, const SimConfig& config, const World& world,
                const std::vector<int>& foot_of_segment, int num_feet)
      : robot_(robot),
        foot_of_segment_(foot_of_segment),
        free_base_(!config.fixed_base),
        q_offset_(free_base_ ? 7 : 0),
        v_offset_(free_base_ ? 6 : 0),
        sensor_(num_feet) {
    silence_mujoco_warnings();
    model_ = compile_mujoco_model(mujoco_mjcf(robot, config, world, foot_of_segment));
    apply_mujoco_world(*model_, world);
    obstacle_geom_ = mujoco_obstacle_geoms(*model_, world);
    data_.reset(mj_makeData(model_.get()));
    if (!data_) throw std::runtime_error("MuJoCo could not allocate the simulation data");
  }

  /// mj_resetData clears every field of mjData, warm starts included: MuJoCo
  /// keeps no other state, so a reset world is a fresh one (tests/sim check it).
  void reset(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) override {
    mjModel* m = model_.get();
    mjData* d = data_.get();
    const int n = static_cast<int>(robot_.joint_names.size());
    const Eigen::Quaterniond q_W_base = Eigen::Quaterniond(q0[6], q0[3], q0[4], q0[5]).normalized();
    if (!free_base_) {
      // The base is welded to the world at the pose of q0 (body 1 of the model).
      for (int k = 0; k < 3; ++k) m->body_pos[3 + k] = q0[k];
      m->body_quat[4] = q_W_base.w();
      m->body_quat[5] = q_W_base.x();
      m->body_quat[6] = q_W_base.y();
      m->body_quat[7] = q_W_base.z();
    }
    mj_resetData(m, d);
    if (free_base_) {
      // qpos: position, quaternion (w, x, y, z); qvel: the origin's velocity
      // in W, the angular velocity in the base frame.
      for (int k = 0; k < 3; ++k) d->qpos[k] = q0[k];
      d->qpos[3] = q_W_base.w();
      d->qpos[4] = q_W_base.x();
      d->qpos[5] = q_W_base.y();
      d->qpos[6] = q_W_base.z();
      const Eigen::Vector3d w_B = q_W_base.conjugate() * Eigen::Vector3d(v0.segment<3>(3));
      for (int k = 0; k < 3; ++k) {
        d->qvel[k] = v0[k];
        d->qvel[3 + k] = w_B[k];
      }
    }
    for (int i = 0; i < n; ++i) {
      d->qpos[q_offset_ + i] = q0[7 + i];
      d->qvel[v_offset_ + i] = v0[6 + i];
    }
    update_kinematics();
  }

  void begin_step() override { sensor_.begin_step(); }

  int substep(double h, const Eigen::VectorXd& tau, std::span<const SegmentForce> forces) override {
    const mjModel* m = model_.get();
    mjData* d = data_.get();
    mju_zero(d->xfrc_applied, 6 * m->nbody);
    for (const SegmentForce& f : forces) {
      const int body = f.segment + 1;
      const Eigen::Vector3d tau_W = (f.p_W - vec3(d->xipos + 3 * body)).cross(f.f_W);
      for (int k = 0; k < 3; ++k) {
        d->xfrc_applied[6 * body + k] += f.f_W[k];
        d->xfrc_applied[6 * body + 3 + k] += tau_W[k];
      }
    }
    for (int i = 0; i < tau.size(); ++i) d->qfrc_applied[v_offset_ + i] = tau[i];
    mj_step(m, d);
    check_warnings();
    update_kinematics();
    return read_contacts(h);
  }

  void finish_step(double dt, const std::vector<Eigen::Vector3d>& p_W_foot,
                   std::vector<FootContact>& feet) const override {
    sensor_.finish(dt, p_W_foot, feet);
  }

  Eigen::Isometry3d X_W_segment(int s) const override {
    const mjData* d = data_.get();
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const mjtNum* R = d->xmat + 9 * (s + 1);
    X.linear() << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    X.translation() = vec3(d->xpos + 3 * (s + 1));
    return X;
  }

  Eigen::Vector3d p_W_segment_com(int s) const override { return vec3(data_->xipos + 3 * (s + 1)); }

  /// Sum of m v over the bodies; mj_comVel fills mjData's velocity fields,
  /// which the next mj_step recomputes anyway.
  Eigen::Vector3d linear_momentum_W() const override {
    const mjModel* m = model_.get();
    mjData* d = data_.get();
    mj_comVel(m, d);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int b = 1; b < m->nbody; ++b) {
      mjtNum v[6];
      mj_objectVelocity(m, d, mjOBJ_BODY, b, v, 0);
      p += m->body_mass[b] * vec3(v + 3);
    }
    return p;
  }

  void read_state(Eigen::VectorXd& q, Eigen::VectorXd& v) const override {
    const mjModel* m = model_.get();
    const mjData* d = data_.get();
    const int n = static_cast<int>(robot_.joint_names.size());
    q.resize(7 + n);
    v.resize(6 + n);
    const mjtNum* p = free_base_ ? d->qpos : m->body_pos + 3;
    const mjtNum* r = free_base_ ? d->qpos + 3 : m->body_quat + 4;
    const Eigen::Quaterniond q_W_base(r[0], r[1], r[2], r[3]);
    q.head<3>() = vec3(p);
    q.segment<4>(3) = q_W_base.coeffs();  // (x, y, z, w)
    v.head<6>().setZero();
    if (free_base_) {
      v.head<3>() = vec3(d->qvel);
      v.segment<3>(3) = q_W_base * vec3(d->qvel + 3);
    }
    for (int i = 0; i < n; ++i) {
      q[7 + i] = d->qpos[q_offset_ + i];
      v[6 + i] = d->qvel[v_offset_ + i];
    }
  }

  int solver_fallbacks() const override { return 0; }

 private:
  /// Body poses and centres of mass at the current state (mj_step leaves
  /// them at the state before its integration).
  void update_kinematics() {
    mj_kinematics(model_.get(), data_.get());
    mj_comPos(model_.get(), data_.get());
  }

  /// A bad state means the integration diverged; MuJoCo would silently reset it.
  void check_warnings() const {
    for (const int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
      if (data_->warning[w].number > 0) {
        throw std::runtime_error("MuJoCo: the simulation diverged (bad " +
                                 std::string(w == mjWARN_BADQPOS   ? "qpos"
                                             : w == mjWARN_BADQVEL ? "qvel"
                                                                   : "qacc") +
                                 " at t = " + std::to_string(data_->time) + " s)");
      }
    }
  }

  /// The static world's impulses on the feet over the substep of h seconds,
  /// from the contacts mj_step just solved; returns a non-foot segment
  /// touching the ground (not an obstacle), -1 if none.
  int read_contacts(double h) {
    const mjModel* m = model_.get();
    const mjData* d = data_.get();
    sensor_.begin_substep();
    int touching = -1;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      // The geoms of body 0 are the static world (mujoco_model.hpp).
      const bool world_is_1 = m->geom_bodyid[con.geom1] == kWorldBody;
      if (!world_is_1 && m->geom_bodyid[con.geom2] != kWorldBody) continue;  // foot on foot
      const int part = world_is_1 ? con.geom1 : con.geom2;
      const int geom = world_is_1 ? con.geom2 : con.geom1;
      const int segment = m->geom_bodyid[geom] - 1;
      const int foot = foot_of_segment_[segment];
      if (foot < 0) {
        if (con.dist <= 0.0 && !obstacle_geom_[part]) touching = segment;
        continue;
      }
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      // The contact force acts on geom2 along the frame's rows (normal first),
      // and on geom1 opposite.
      const double sign = geom == con.geom2 ? 1.0 : -1.0;
      const Eigen::Vector3d f_W =
          sign * (f[0] * vec3(con.frame) + f[1] * vec3(con.frame + 3) + f[2] * vec3(con.frame + 6));
      sensor_.add(foot, vec3(con.pos), h * f_W, h * f[0]);
    }
    return touching;
  }

  static constexpr int kWorldBody = 0;

  const RobotDescription& robot_;
  const std::vector<int>& foot_of_segment_;
  bool free_base_;
  int q_offset_;  // qpos index of the first joint
  int v_offset_;  // qvel index of the first joint
  ContactSensor sensor_;
  MujocoModelPtr model_;
  std::vector<bool> obstacle_geom_;  // per geom: an obstacle box
  std::unique_ptr<mjData, DataDeleter> data_;
};

}  // namespace

std::unique_ptr<PhysicsBackend> make_mujoco_backend(const RobotDescription& robot, const SimConfig& config,
                                                    const World& world, const std::vector<int>& foot_of_segment,
                                                    int num_feet) {
  return std::make_unique<MujocoBackend>(robot, config, world, foot_of_segment, num_feet);
}

}  // namespace dcmstress::sim
