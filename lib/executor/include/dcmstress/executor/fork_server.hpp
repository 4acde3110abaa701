#pragma once
/// @file
/// Child processes that carry a computation's state forward by fork(): a
/// ForkServer is a child that builds a state once and answers requests
/// against it; run_in_fork() runs one function in a child of the calling
/// process and returns its answer. A fork copies the whole memory of the
/// forking thread's process, so the child continues exactly as the parent
/// would have (the state is never serialised), and the parent's copy is
/// left as it was. Requests and answers are strings; what they mean is the
/// caller's.
///
/// Rules that keep forking from a multithreaded process safe: the child
/// runs only the calling thread's code, so it must take no lock another
/// thread of the parent may hold (the caller's duty; glibc resets malloc's
/// and stdio's own locks in the child); children close every inherited file
/// descriptor but their own channel, die with the thread that forked them
/// (so a killed parent leaves no orphans), keep the signal mask of that
/// thread, and end with _exit (no atexit handlers, no flush of buffers
/// copied from the parent).

#include <sys/types.h>

#include <functional>
#include <string>
#include <string_view>

namespace dcmstress::executor {

/// Runs `body` in a child forked from the calling thread and returns its
/// answer; the caller's memory is unchanged by it.
/// @throws std::runtime_error with the message of the exception `body`
///   threw, or saying how the child died.
std::string run_in_fork(const std::function<std::string()>& body);

class ForkServer {
 public:
  /// Answers one request (in the child).
  using Serve = std::function<std::string(std::string_view request)>;

  /// Forks the server: the child calls `make_serve` once, then answers each
  /// request with the function it returned, in order, until the server is
  /// destroyed. Whatever either throws is raised by call().
  explicit ForkServer(const std::function<Serve()>& make_serve);

  /// Ends the child (it sees the end of its requests) and waits for it.
  ~ForkServer();
  ForkServer(const ForkServer&) = delete;
  ForkServer& operator=(const ForkServer&) = delete;

  /// The child's answer to `request`.
  /// @throws std::runtime_error with the message of what the child threw
  ///   (the server still answers the next request), or if it died (then
  ///   every later call throws too).
  std::string call(std::string_view request);

 private:
  pid_t child_ = -1;
  int channel_ = -1;  ///< the parent's end of a socket pair to the child
  bool dead_ = false;
};

}  // namespace dcmstress::executor
