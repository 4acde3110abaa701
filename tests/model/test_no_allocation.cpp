// The per-tick calls of lib/model allocate nothing. This executable compiles
// the lib/model sources itself with EIGEN_RUNTIME_NO_MALLOC and assertions on
// (tests/model/CMakeLists.txt), so any Eigen heap allocation aborts, and it
// links the allocation counter of tests/support, which counts every
// operator new and malloc (not under AddressSanitizer, which owns the
// allocator; there Eigen's guard alone checks).

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dcmstress/model/center_of_mass.hpp"
#include "dcmstress/model/configuration.hpp"
#include "dcmstress/model/dynamics.hpp"
#include "dcmstress/model/kinematics.hpp"
#include "dcmstress/model/update.hpp"
#include "dcmstress/test/allocation_counter.hpp"
#include "dcmstress/test/random_state.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress::model;
namespace test = dcmstress::test;

TEST_CASE("a control tick of the model allocates nothing") {
  const Model model = test::load_toro_model();
  Data data(model);
  std::mt19937 rng(10);
  const Eigen::VectorXd q = test::random_configuration(model, rng);
  const Eigen::VectorXd v = test::random_velocity(model, rng);
  Eigen::VectorXd q_next(model.nq());
  Eigen::MatrixXd J_sole(6, model.nv());
  Eigen::MatrixXd J_com(3, model.nv());
  const FrameId l_sole = *model.find_frame("l_sole");
  const FrameId torso = *model.find_frame("torso");
  double sink = 0.0;

  const test::AllocationScope allocations;
  Eigen::internal::set_is_malloc_allowed(false);
  update(model, data, q, v);
  frame_jacobian(model, data, l_sole, J_sole);
  com_jacobian(model, data, J_com);
  sink += frame_pose(model, data, torso).translation().z();
  sink += frame_velocity(model, data, l_sole).norm();
  sink += com_velocity(model, data).norm();
  sink += centroidal_momentum(model, data).norm();
  sink += potential_energy(model, data);
  mass_matrix(model, data);
  nonlinear_effects(model, data);
  sink += frame_acceleration(model, data, l_sole).norm();
  inverse_dynamics(model, data, v);
  integrate(model, q, v, 1e-3, q_next);
  Eigen::internal::set_is_malloc_allowed(true);
  const long during = allocations.count();

  CHECK(during == 0);
  CHECK(std::isfinite(sink));
  CHECK(data.M(0, 0) == Approx(model.total_mass()));
}

TEST_CASE("the allocation guards are live in this executable") {
  const test::AllocationScope allocations;
  int* volatile probe = new int(3);
  CHECK(allocations.count() == (test::kAllocationCounting ? 1 : 0));
  delete probe;
#ifndef EIGEN_RUNTIME_NO_MALLOC
  FAIL("EIGEN_RUNTIME_NO_MALLOC is not defined");
#endif
#ifdef NDEBUG
  FAIL("assertions are off, so Eigen's malloc guard would not fire");
#endif
}
