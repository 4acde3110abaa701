#include "dcmstress/model/stance.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include <Eigen/QR>

#include "dcmstress/input_error.hpp"
#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/configuration.hpp"
#include "dcmstress/model/data.hpp"
#include "dcmstress/model/kinematics.hpp"

namespace dcmstress::model {
namespace {

constexpr int kHomotopySteps = 10;
constexpr int kNewtonIterations = 50;
constexpr double kTolerance = 1e-12;  // residual norm (m, rad)

// Joint indices on the path from the root to the body of `frame`.
std::vector<int> supporting_joints(const Model& model, FrameId frame) {
  std::vector<int> joints;
  for (BodyId i = model.frames()[frame].body; i != 0; i = model.bodies()[i].parent) {
    joints.push_back(static_cast<int>(i) - 1);
  }
  return joints;
}

// Residual of the stance conditions: both sole poses (position error in W,
// rotation vector of R_W_sole) and the CoM x.
Eigen::VectorXd residual(const Model& model, Data& data, const StanceSpec& spec) {
  Eigen::VectorXd r(13);
  const auto sole_error = [&](FrameId frame, double y, Eigen::Index row) {
    const Eigen::Isometry3d X_W_sole = frame_pose(model, data, frame);
    const Eigen::AngleAxisd rotation(X_W_sole.linear());
    r.segment<3>(row) = X_W_sole.translation() - Eigen::Vector3d(0.0, y, 0.0);
    r.segment<3>(row + 3) = rotation.angle() * rotation.axis();
  };
  sole_error(spec.left_sole, 0.5 * spec.step_width, 0);
  sole_error(spec.right_sole, -0.5 * spec.step_width, 6);
  r[12] = data.p_W_com.x();
  return r;
}

}  // namespace

Eigen::VectorXd nominal_stance(const Model& model, const StanceSpec& spec) {
  std::vector<int> free_joints = supporting_joints(model, spec.left_sole);
  const std::vector<int> right = supporting_joints(model, spec.right_sole);
  const auto on_leg = [](const std::vector<int>& leg, int joint) {
    return std::find(leg.begin(), leg.end(), joint) != leg.end();
  };
  if (!on_leg(free_joints, spec.left_knee) || !on_leg(right, spec.right_knee)) {
    throw InputError("nominal stance: the knee joints '" + model.joint_names()[spec.left_knee] + "', '" +
                     model.joint_names()[spec.right_knee] + "' are not on the legs of their sole frames");
  }
  free_joints.insert(free_joints.end(), right.begin(), right.end());
  std::sort(free_joints.begin(), free_joints.end());
  free_joints.erase(std::unique(free_joints.begin(), free_joints.end()), free_joints.end());  // joints both legs share
  std::erase_if(free_joints, [&](int j) { return j == spec.left_knee || j == spec.right_knee; });

  Data data(model);
  Eigen::VectorXd q = neutral_configuration(model);
  for (const auto& [joint, position] : spec.posture) {
    if (on_leg(free_joints, joint) || joint == spec.left_knee || joint == spec.right_knee) {
      throw InputError("nominal stance: posture joint '" + model.joint_names()[static_cast<std::size_t>(joint)] +
                       "' is on a leg; the stance solves the legs (set the knees with the knee bend)");
    }
    q[7 + joint] = position;
  }
  forward_kinematics(model, data, q);
  const Eigen::Vector3d p_W_mid = 0.5 * (frame_pose(model, data, spec.left_sole).translation() +
                                         frame_pose(model, data, spec.right_sole).translation());
  q.head<3>() = -p_W_mid;

  const auto n_unknowns = static_cast<Eigen::Index>(3 + free_joints.size());
  Eigen::MatrixXd J_left(6, model.nv());
  Eigen::MatrixXd J_right(6, model.nv());
  Eigen::MatrixXd J_com(3, model.nv());
  Eigen::MatrixXd A(13, n_unknowns);
  Eigen::VectorXd r;
  for (int step = 1; step <= kHomotopySteps; ++step) {
    const double knee = spec.knee_bend * step / kHomotopySteps;
    q[7 + spec.left_knee] = knee;
    q[7 + spec.right_knee] = knee;
    for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
      forward_kinematics(model, data, q);
      center_of_mass(model, data);
      r = residual(model, data, spec);
      if (r.norm() < kTolerance) {
        break;
      }
      frame_jacobian(model, data, spec.left_sole, J_left);
      frame_jacobian(model, data, spec.right_sole, J_right);
      com_jacobian(model, data, J_com);
      const auto column = [&](Eigen::Index v_index, Eigen::Index a_column) {
        A.block<6, 1>(0, a_column) = J_left.col(v_index);
        A.block<6, 1>(6, a_column) = J_right.col(v_index);
        A(12, a_column) = J_com(0, v_index);
      };
      for (Eigen::Index k = 0; k < 3; ++k) {
        column(k, k);
      }
      for (std::size_t k = 0; k < free_joints.size(); ++k) {
        column(6 + free_joints[k], static_cast<Eigen::Index>(3 + k));
      }
      const Eigen::VectorXd dx = A.completeOrthogonalDecomposition().solve(-r);
      q.head<3>() += dx.head<3>();
      for (std::size_t k = 0; k < free_joints.size(); ++k) {
        q[7 + free_joints[k]] += dx[static_cast<Eigen::Index>(3 + k)];
      }
    }
  }
  if (!(r.norm() < 1e-9)) {
    std::ostringstream msg;
    msg << "nominal stance: no configuration puts both soles flat on the ground " << spec.step_width
        << " m apart with the knees at " << spec.knee_bend << " rad (residual " << r.norm() << ")";
    throw InputError(msg.str());
  }
  return q;
}

}  // namespace dcmstress::model
