// Forked children: a server keeps its state between requests and leaves the
// parent's memory alone; nested forks branch from the server's state; what a
// child throws, or how it dies, reaches the parent; a child holds no file
// descriptor but its own channel; servers on several threads end cleanly.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "dcmstress/executor/fork_server.hpp"

using namespace dcmstress::executor;

TEST_CASE("run_in_fork returns the child's answer and leaves the parent's memory unchanged") {
  int counter = 1;
  const std::string answer = run_in_fork([&] {
    counter += 41;
    return std::to_string(counter);
  });
  CHECK(answer == "42");
  CHECK(counter == 1);
}

TEST_CASE("run_in_fork raises what the child threw and how it died") {
  CHECK_THROWS_WITH(run_in_fork([]() -> std::string { throw std::runtime_error("no such link 'head'"); }),
                    "no such link 'head'");
  CHECK_THROWS_WITH(run_in_fork([]() -> std::string {
                      std::raise(SIGKILL);
                      return "";
                    }),
                    Catch::Contains("killed by signal 9"));
  CHECK_THROWS_WITH(run_in_fork([]() -> std::string { _exit(3); }), Catch::Contains("exited with status 3"));
}

TEST_CASE("a fork server keeps its state; each branch starts from it and changes nothing for the next") {
  int parent_state = 0;
  ForkServer server([&] {
    parent_state = 100;  // the child's copy only
    return [&](std::string_view request) -> std::string {
      if (request.starts_with("advance ")) {
        parent_state += std::stoi(std::string(request.substr(8)));
        return std::to_string(parent_state);
      }
      return run_in_fork([&] {
        parent_state += 1000;
        return std::to_string(parent_state);
      });
    };
  });
  CHECK(server.call("advance 5") == "105");
  CHECK(server.call("branch") == "1105");
  CHECK(server.call("branch") == "1105");
  CHECK(server.call("advance 2") == "107");
  CHECK(server.call("branch") == "1107");
  CHECK(parent_state == 0);
}

TEST_CASE("a fork server raises a request's exception and answers the next one") {
  ForkServer server([] {
    return [](std::string_view request) -> std::string {
      if (request == "bad") throw std::invalid_argument("bad request");
      return std::string(request);
    };
  });
  CHECK_THROWS_WITH(server.call("bad"), "bad request");
  CHECK(server.call("good") == "good");
}

TEST_CASE("a fork server whose setup throws raises it at every call") {
  ForkServer server([]() -> ForkServer::Serve { throw std::runtime_error("robot folder missing"); });
  CHECK_THROWS_WITH(server.call("x"), "robot folder missing");
  CHECK_THROWS_WITH(server.call("y"), "robot folder missing");
}

TEST_CASE("a dead fork server says how it died, at this call and every later one") {
  ForkServer server([] {
    return [](std::string_view request) -> std::string {
      if (request == "die") std::raise(SIGKILL);
      return "alive";
    };
  });
  CHECK(server.call("x") == "alive");
  CHECK_THROWS_WITH(server.call("die"), Catch::Contains("killed by signal 9"));
  CHECK_THROWS_WITH(server.call("x"), Catch::Contains("has died"));
}

TEST_CASE("a forked child holds only the standard streams and its channel") {
  const std::string fds = run_in_fork([] {
    std::string listed;
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
      listed += entry.path().filename().string() + " ";
    }
    return listed;
  });
  // 0, 1, 2, the channel, and the descriptor the listing itself opened.
  std::size_t count = 0;
  for (const char c : fds) count += c == ' ';
  CHECK(count == 5);
}

TEST_CASE("fork servers on two threads, created and destroyed many times, all end") {
  std::vector<std::thread> threads;
  std::vector<int> answered(2, 0);
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([t, &answered] {
      for (int k = 0; k < 25; ++k) {
        ForkServer server([t] { return [t](std::string_view r) { return std::to_string(t) + std::string(r); }; });
        if (server.call("x") == std::to_string(t) + "x") ++answered[t];
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  CHECK(answered == std::vector<int>{25, 25});
}
