// The top-level CLI: `dcmstress --help` lists every subcommand on one line,
// the details stay in `dcmstress COMMAND --help`, and a word that is not a
// command is named in the error (exit status 2).

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "dcmstress/test/cli_runner.hpp"

using Catch::Matchers::Contains;
using dcmstress::test::run_cli;

namespace {

const std::vector<std::string> kCommands{"plan", "step-adjust", "robot", "episode",
                                         "run",  "merge",       "check", "max-push"};

}  // namespace

TEST_CASE("dcmstress --help has one line per subcommand", "[cli][help]") {
  const auto r = run_cli("--help");
  REQUIRE(r.status == 0);
  const std::size_t start = r.out.find("Subcommands:\n");
  REQUIRE(start != std::string::npos);
  std::istringstream section(r.out.substr(start + 13));
  std::vector<std::string> lines;
  for (std::string line; std::getline(section, line) && !line.empty();) lines.push_back(line);
  REQUIRE(lines.size() == kCommands.size());
  for (std::size_t k = 0; k < lines.size(); ++k) {
    INFO(lines[k]);
    CHECK(lines[k].rfind("  " + kCommands[k] + " ", 0) == 0);
    CHECK(lines[k].size() <= 120);
  }
}

TEST_CASE("the details of a command are in its own --help", "[cli][help]") {
  const auto run = run_cli("run --help");
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Contains("--resume"));
  CHECK_THAT(run.out, Contains("Under MPI"));
  CHECK_THAT(run_cli("--help").out, !Contains("Under MPI"));
  const auto episode = run_cli("episode --help");
  CHECK_THAT(episode.out, Contains("-q,--quiet"));
}

TEST_CASE("an unknown subcommand is named, with the commands there are", "[cli][help]") {
  const auto r = run_cli("rnu campaigns/default.toml --out /nonexistent");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("'rnu' is not a command"));
  CHECK_THAT(r.err, Contains("run, merge, check, max-push"));
  CHECK(r.out.empty());
}
