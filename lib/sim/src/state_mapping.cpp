#include "state_mapping.hpp"

#include <cassert>

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include "bullet_convert.hpp"

namespace dcmstress::sim {

void write_state(const RobotDescription& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& v, btMultiBody& body) {
  const int n = static_cast<int>(robot.joint_names.size());
  assert(q.size() == 7 + n && v.size() == 6 + n);
  const Eigen::Isometry3d& X_base_com = robot.segments.front().X_segment_com;
  const Eigen::Quaterniond q_W_base = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
  const Eigen::Quaterniond q_W_com = q_W_base * Eigen::Quaterniond(X_base_com.linear());
  const Eigen::Vector3d p_base_com_W = q_W_base * X_base_com.translation();
  const Eigen::Vector3d w_W = v.segment<3>(3);

  body.setBasePos(to_bt(Eigen::Vector3d(q.head<3>() + p_base_com_W)));
  body.setWorldToBaseRot(to_bt(q_W_com.normalized().conjugate()));
  body.setBaseVel(to_bt(Eigen::Vector3d(v.head<3>() + w_W.cross(p_base_com_W))));
  body.setBaseOmega(to_bt(w_W));
  for (int i = 0; i < n; ++i) {
    body.setJointPos(i, q[7 + i]);
    body.setJointVel(i, v[6 + i]);
  }
}

void read_state(const RobotDescription& robot, const btMultiBody& body, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const int n = static_cast<int>(robot.joint_names.size());
  q.resize(7 + n);
  v.resize(6 + n);
  const Eigen::Isometry3d& X_base_com = robot.segments.front().X_segment_com;
  const Eigen::Quaterniond q_W_com = to_eigen(body.getWorldToBaseRot().inverse());
  const Eigen::Quaterniond q_W_base = q_W_com * Eigen::Quaterniond(X_base_com.linear()).conjugate();
  const Eigen::Vector3d p_base_com_W = q_W_base * X_base_com.translation();
  const Eigen::Vector3d w_W = to_eigen(body.getBaseOmega());

  q.head<3>() = to_eigen(body.getBasePos()) - p_base_com_W;
  q.segment<4>(3) = q_W_base.coeffs();  // (x, y, z, w)
  v.head<3>() = to_eigen(body.getBaseVel()) - w_W.cross(p_base_com_W);
  v.segment<3>(3) = w_W;
  for (int i = 0; i < n; ++i) {
    q[7 + i] = body.getJointPos(i);
    v[6 + i] = body.getJointVel(i);
  }
}

void read_com_frames(const btMultiBody& body, std::vector<Eigen::Isometry3d>& X_W_com) {
  const int num_links = body.getNumLinks();
  X_W_com.resize(num_links + 1);
  X_W_com[0] = Eigen::Isometry3d::Identity();
  X_W_com[0].linear() = to_eigen(body.getWorldToBaseRot().inverse()).normalized().toRotationMatrix();
  X_W_com[0].translation() = to_eigen(body.getBasePos());
  for (int i = 0; i < num_links; ++i) X_W_com[i + 1] = to_eigen(body.getLink(i).m_cachedWorldTransform);
}

void read_com_velocities(const btMultiBody& body, const std::vector<Eigen::Isometry3d>& X_W_com,
                         std::vector<Eigen::Vector3d>& v_W_com) {
  const int num_bodies = body.getNumLinks() + 1;
  btAlignedObjectArray<btVector3> omega_local;
  btAlignedObjectArray<btVector3> v_local;
  omega_local.resize(num_bodies);
  v_local.resize(num_bodies);
  body.compTreeLinkVelocities(&omega_local[0], &v_local[0]);
  v_W_com.resize(num_bodies);
  for (int i = 0; i < num_bodies; ++i) v_W_com[i] = X_W_com[i].linear() * to_eigen(v_local[i]);
}

}  // namespace dcmstress::sim
