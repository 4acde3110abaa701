// The helpers of tests/support that no other test exercises fully: the CLI
// runner's status, output, timeout and signal paths, and the finite
// differences on functions with known derivatives.

#include <catch2/catch.hpp>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <string>

#include "dcmstress/test/cli_runner.hpp"
#include "dcmstress/test/finite_difference.hpp"

using namespace dcmstress::test;
using namespace std::chrono_literals;

TEST_CASE("run_shell captures the exit status, stdout and stderr", "[support]") {
  const CliResult r = run_shell("echo out; echo err >&2; exit 3");
  CHECK(r.status == 3);
  CHECK(r.out == "out\n");
  CHECK(r.err == "err\n");
  CHECK_FALSE(r.timed_out);
  CHECK(r.signal == 0);
}

TEST_CASE("run_shell reads both streams to the end, however long", "[support]") {
  const CliResult r = run_shell("head -c 300000 /dev/zero | tr '\\0' o; head -c 200000 /dev/zero | tr '\\0' e >&2");
  CHECK(r.status == 0);
  CHECK(r.out.size() == 300000);
  CHECK(r.err.size() == 200000);
}

TEST_CASE("a command past its timeout is killed", "[support]") {
  const auto start = std::chrono::steady_clock::now();
  const CliResult r = run_shell("sleep 20", 300ms);
  CHECK(r.timed_out);
  CHECK(r.status == -1);
  CHECK(r.signal == SIGKILL);
  CHECK(std::chrono::steady_clock::now() - start < 10s);
}

TEST_CASE("run_shell_interrupted signals the command once the condition holds", "[support]") {
  const std::string flag = (scratch_dir() / "flag").string();
  const CliResult r =
      run_shell_interrupted("echo started > " + shell_quote(flag) + "; exec sleep 20", has_lines(flag, 1), SIGINT, 10s);
  CHECK_FALSE(r.timed_out);
  CHECK(r.signal == SIGINT);
  CHECK(r.status == 128 + SIGINT);
  const CliResult done = run_shell_interrupted(
      "exit 4", [] { return false; }, SIGKILL);
  CHECK(done.status == 4);
}

TEST_CASE("shell_quote survives quotes and spaces; files round-trip", "[support]") {
  const std::string name = "it's a file.txt";
  const std::string path = write_file(name, "a\nb\n");
  CHECK(read_file(path) == "a\nb\n");
  CHECK(count_lines(path) == 2);
  CHECK(run_shell("cat " + shell_quote(path)).out == "a\nb\n");
  CHECK(read_file(scratch_dir() / "missing") == "");
}

TEST_CASE("run_cli runs the built dcmstress", "[support]") {
  const CliResult r = run_cli("--help");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("dcmstress"));
}

TEST_CASE("central differences of known derivatives", "[support]") {
  CHECK(central_difference([](double s) { return std::sin(0.3 + s); }, 1e-6) == Approx(std::cos(0.3)).margin(1e-9));
  const Eigen::Vector2d d = central_difference([](double s) { return Eigen::Vector2d(s * s + s, 2.0 * s); }, 1e-4);
  CHECK(d.isApprox(Eigen::Vector2d(1.0, 2.0), 1e-9));
  const auto pose = [](double s) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(s, 0.0, 0.0);
    X.linear() = Eigen::AngleAxisd(3.0 * s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return X;
  };
  const dcmstress::model::Vector6d twist = central_difference(pose, 1e-6);
  CHECK((twist - (dcmstress::model::Vector6d() << 1, 0, 0, 0, 0, 3).finished()).cwiseAbs().maxCoeff() < 1e-8);
  CHECK(max_abs_difference(Eigen::Matrix2d::Identity(), Eigen::Matrix2d::Zero()) == 1.0);
  CHECK(std::isinf(max_abs_difference(Eigen::Matrix2d::Identity(), Eigen::Matrix3d::Identity())));
}
