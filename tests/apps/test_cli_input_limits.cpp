// Hostile inputs through the CLI: a TOML file nested 50,000 deep given to
// run, episode, max-push and robot check, and a URDF of 100,000 nested
// elements given to robot check, exit with status 2 and a located message
// (they crashed with SIGSEGV before), writing nothing.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "dcmstress/test/cli_runner.hpp"

using Catch::Matchers::Contains;
using dcmstress::test::read_file;
using dcmstress::test::run_cli;
using dcmstress::test::scratch_dir;
using dcmstress::test::shell_quote;
using dcmstress::test::write_file;

namespace {

std::string deep_key(int parts) {
  std::string key = "a";
  for (int k = 1; k < parts; ++k) key += ".a";
  return key;
}

// A copy of robots/toro with `file` replaced by `text`.
std::filesystem::path toro_with(const std::string& file, const std::string& text) {
  const auto folder = scratch_dir() / ("robot_" + file);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  for (const char* name : {"robot.toml", "toro.urdf"})
    std::filesystem::copy_file(std::filesystem::path("robots/toro") / name, folder / name);
  std::ofstream(folder / file) << text;
  return folder;
}

}  // namespace

TEST_CASE("a TOML file nested 4,000 or 50,000 deep is exit status 2 with its line, for every command") {
  // 50,000 parts on one line are refused for their length, 4,000 for their depth.
  const std::string wide = write_file("wide.toml", "seed = 1\n[" + deep_key(50000) + "]\n");
  const std::string deep = write_file("deep.toml", "seed = 1\n[" + deep_key(4000) + "]\n");
  const auto out = scratch_dir() / "deep_out";
  for (const std::string command : {"run", "max-push", "episode"}) {
    CAPTURE(command);
    const auto w = run_cli(command + " " + shell_quote(wide) + " --out " + shell_quote(out) + " -q");
    CHECK(w.status == 2);
    CHECK_THAT(w.err, Contains("wide.toml:2: the line has 100001 characters (allowed: at most 10000)"));
    const auto r = run_cli(command + " " + shell_quote(deep) + " --out " + shell_quote(out) + " -q");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains("deep.toml:2: nesting depth over 32"));
    CHECK(!std::filesystem::exists(out));
  }
  const auto robot = toro_with("robot.toml", read_file("robots/toro/robot.toml") + "[" + deep_key(4000) + "]\n");
  const auto r = run_cli("robot check " + shell_quote(robot));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("robot.toml:") && Contains("nesting depth over 32"));
}

TEST_CASE("a URDF of 100,000 nested elements is exit status 2 with its line in robot check") {
  std::string urdf = read_file("robots/toro/toro.urdf");
  std::string deep;
  for (int k = 0; k < 100000; ++k) deep += "<a>";
  for (int k = 0; k < 100000; ++k) deep += "</a>";
  urdf.insert(urdf.rfind("</robot>"), deep + "\n");
  const auto robot = toro_with("toro.urdf", urdf);
  const auto r = run_cli("robot check " + shell_quote(robot));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("toro.urdf:") && Contains("XML: elements nested 65 deep (allowed: at most 64)"));
}

TEST_CASE("a URDF syntax error in robot check names its line") {
  std::string urdf = read_file("robots/toro/toro.urdf");
  const std::string from = "<child link=\"l_foot\"/>";
  urdf.replace(urdf.find(from), from.size(), "<child link=\"l_foot\">");
  const auto robot = toro_with("toro.urdf", urdf);
  const auto r = run_cli("robot check " + shell_quote(robot));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("toro.urdf:") && Contains("XML: </joint> closes <child> opened on line"));
}
