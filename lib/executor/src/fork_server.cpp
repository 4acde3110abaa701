#include "dcmstress/executor/fork_server.hpp"

#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <cstring>
#include <exception>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace dcmstress::executor {
namespace {

/// A message on a channel: a kind, then the length and the bytes of a text.
struct Frame {
  char kind = 0;  ///< kRequest, kAnswer or kFailure
  std::string text;
};

constexpr char kRequest = 'q';
constexpr char kAnswer = 'a';
constexpr char kFailure = 'x';  ///< the text is what the child threw

/// The exit status of a child whose setup or channel failed.
constexpr int kChildFailed = 70;

/// False if the channel is closed or broken (never raises SIGPIPE).
bool send_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t sent = send(fd, data, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    data += sent;
    size -= static_cast<std::size_t>(sent);
  }
  return true;
}

/// False at the end of the channel or on an error.
bool receive_all(int fd, char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t got = recv(fd, data, size, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    data += got;
    size -= static_cast<std::size_t>(got);
  }
  return true;
}

bool send_frame(int fd, char kind, std::string_view text) {
  const std::uint64_t length = text.size();
  char header[1 + sizeof length];
  header[0] = kind;
  std::memcpy(header + 1, &length, sizeof length);
  return send_all(fd, header, sizeof header) && send_all(fd, text.data(), text.size());
}

std::optional<Frame> receive_frame(int fd) {
  char header[1 + sizeof(std::uint64_t)];
  if (!receive_all(fd, header, sizeof header)) return std::nullopt;
  std::uint64_t length = 0;
  std::memcpy(&length, header + 1, sizeof length);
  Frame frame{header[0], std::string(length, '\0')};
  if (!receive_all(fd, frame.text.data(), frame.text.size())) return std::nullopt;
  return frame;
}

/// "exited with status 3", "was killed by signal 9 (Killed)".
std::string describe_exit(int status) {
  if (WIFSIGNALED(status))
    return "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

int wait_for(pid_t child) {
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

/// The answer of the frame, or its failure as an exception.
std::string answer_of(const Frame& frame) {
  if (frame.kind == kFailure) throw std::runtime_error(frame.text);
  if (frame.kind != kAnswer) throw std::runtime_error("forked child: a reply of unknown kind");
  return frame.text;
}

/// What `body` returned, or what it threw, as a frame.
template <class Body>
std::pair<char, std::string> attempt(const Body& body) {
  try {
    return {kAnswer, body()};
  } catch (const std::exception& e) {
    return {kFailure, e.what()};
  } catch (...) {
    return {kFailure, "unknown exception"};
  }
}

/// Forks; the child runs `body` on its end of a new channel and never
/// returns. Returns the child and the parent's end.
std::pair<pid_t, int> fork_child(const std::function<void(int channel)>& body) {
  int ends[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw std::runtime_error(std::string("socketpair: ") + std::strerror(errno));
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {
    const int error = errno;
    close(ends[0]);
    close(ends[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(error));
  }
  if (child == 0) {
    // Dies with the forking thread; checks it did not die before this line.
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(kChildFailed);
    const int channel = ends[1];
    if (channel > 3) close_range(3, static_cast<unsigned>(channel) - 1, 0);
    close_range(static_cast<unsigned>(channel) + 1, ~0U, 0);
    try {
      body(channel);
    } catch (...) {
      _exit(kChildFailed);
    }
    _exit(0);
  }
  close(ends[1]);
  return {child, ends[0]};
}

}  // namespace

std::string run_in_fork(const std::function<std::string()>& body) {
  const auto [child, channel] = fork_child([&body](int c) {
    const auto [kind, text] = attempt(body);
    send_frame(c, kind, text);
  });
  const std::optional<Frame> frame = receive_frame(channel);
  close(channel);
  const int status = wait_for(child);
  if (!frame) throw std::runtime_error("forked child " + describe_exit(status) + " before it answered");
  return answer_of(*frame);
}

ForkServer::ForkServer(const std::function<Serve()>& make_serve) {
  std::tie(child_, channel_) = fork_child([&make_serve](int c) {
    Serve serve;
    const auto [made, failure] = attempt([&] {
      serve = make_serve();
      return std::string();
    });
    while (const std::optional<Frame> request = receive_frame(c)) {
      const auto [kind, text] =
          made == kAnswer ? attempt([&] { return serve(request->text); }) : std::pair(kFailure, failure);
      if (!send_frame(c, kind, text)) return;
    }
  });
}

ForkServer::~ForkServer() {
  close(channel_);
  if (!dead_) wait_for(child_);
}

std::string ForkServer::call(std::string_view request) {
  if (dead_) throw std::runtime_error("fork server: its child has died");
  std::optional<Frame> reply;
  if (send_frame(channel_, kRequest, request)) reply = receive_frame(channel_);
  if (!reply) {
    dead_ = true;
    throw std::runtime_error("fork server: its child " + describe_exit(wait_for(child_)));
  }
  return answer_of(*reply);
}

}  // namespace dcmstress::executor
