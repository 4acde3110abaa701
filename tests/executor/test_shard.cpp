// Shards: K/N parsing with located errors, membership, and the tasks a
// shard's run still has to do given what its journal holds.

#include <catch2/catch.hpp>

#include <vector>

#include "dcmstress/executor/shard.hpp"

using dcmstress::executor::parse_shard;
using dcmstress::executor::pending_tasks;
using dcmstress::executor::Shard;

TEST_CASE("K/N parses with 0 <= K < N; anything else names the option", "[shard]") {
  const Shard s = parse_shard("2/5", "--shard");
  CHECK(s.index == 2);
  CHECK(s.count == 5);
  CHECK(s.text() == "2/5");
  CHECK(s.contains(7));
  CHECK_FALSE(s.contains(8));
  for (const char* bad : {"5/5", "1/0", "-1/4", "1", "1/", "/4", "a/4", "1/4x", " 1/4"})
    CHECK_THROWS_WITH(parse_shard(bad, "--shard"), Catch::Matchers::StartsWith(std::string("--shard: '") + bad + "'"));
}

TEST_CASE("pending tasks: the shard's tasks not done, in index order", "[shard]") {
  const std::vector<bool> done{false, true, false, false, true, false, false, false, false, false};
  const auto pending = pending_tasks(10, Shard{1, 3}, [&done](std::size_t i) { return bool(done.at(i)); });
  CHECK(pending.report.total == 3);  // 1, 4, 7
  CHECK(pending.report.done == 2);
  CHECK(pending.todo == std::vector<std::size_t>{7});
  CHECK_FALSE(pending.report.complete());
  CHECK(pending_tasks(10, Shard{0, 1}, [](std::size_t) { return true; }).report.complete());
}
