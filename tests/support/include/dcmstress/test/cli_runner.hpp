#pragma once
/// @file
/// Test support: runs the built dcmstress binary with arguments, or any shell
/// command line, capturing its exit status, stdout and stderr, with a
/// timeout; optionally sends it a signal once a condition holds (Ctrl-C or
/// kill in the middle of a run). Also a per-process scratch folder and small
/// file helpers for the CLI tests.
///
/// Header-only. Link dcmstress::test_cli: it defines DCMSTRESS_EXE (the path
/// of the built binary, for dcmstress_exe and run_cli) and makes the test
/// depend on the dcmstress target. Command lines run under /bin/bash -c, which
/// execs a simple command, so a signal sent by run_shell_interrupted reaches
/// the command itself; on timeout its whole process group is killed.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <system_error>

namespace dcmstress::test {

/// What a command did.
struct CliResult {
  /// Exit status; 128 + N when signal N ended it (as a shell reports it);
  /// -1 when it could not be started or was killed on timeout.
  int status = -1;
  std::string out;         ///< all it wrote to stdout
  std::string err;         ///< all it wrote to stderr
  bool timed_out = false;  ///< killed (SIGKILL to its process group) when the timeout ran out
  int signal = 0;          ///< the signal that ended it, 0 when it exited
};

/// How long a command may run by default before it is killed.
inline constexpr std::chrono::milliseconds kDefaultTimeout = std::chrono::minutes(5);

/// A scratch folder of this test process, removed when it exits.
inline const std::filesystem::path& scratch_dir() {
  struct Scratch {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("dcmstress-cli-" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(path); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Scratch scratch;
  return scratch.path;
}

/// Writes text to the file `name` in the scratch folder; returns its path.
inline std::string write_file(const std::string& name, const std::string& text) {
  const auto path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// The whole content of a file ("" when it cannot be read).
inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The number of newline characters in a file (0 when it cannot be read).
inline std::size_t count_lines(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

/// A condition for run_shell_interrupted: the file holds at least n lines.
inline std::function<bool()> has_lines(const std::filesystem::path& file, std::size_t n) {
  return [file, n] { return count_lines(file) >= n; };
}

/// The text single-quoted for the shell (embedded quotes escaped).
inline std::string shell_quote(const std::filesystem::path& text) {
  std::string quoted(1, '\'');
  for (const char c : text.string()) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  quoted += '\'';
  return quoted;
}

namespace detail {

/// Runs command_line under /bin/bash -c with stdin from /dev/null; when
/// `ready` is set, polls it every 20 ms and sends `signal` to the command the
/// first time it holds.
inline CliResult run(const std::string& command_line, std::chrono::milliseconds timeout,
                     const std::function<bool()>* ready, int signal) {
  using Clock = std::chrono::steady_clock;
  CliResult result;
  int out_pipe[2];
  int err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) return result;
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    return result;
  }
  const char* const argv[] = {"/bin/bash", "-c", command_line.c_str(), nullptr};
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    ::setpgid(0, 0);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::dup2(out_pipe[1], STDOUT_FILENO);
    ::dup2(err_pipe[1], STDERR_FILENO);
    ::execv(argv[0], const_cast<char* const*>(argv));
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (pid < 0) {
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    return result;
  }
  ::setpgid(pid, pid);  // as the child does, whichever runs first

  const Clock::time_point deadline = Clock::now() + timeout;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* const sinks[2] = {&result.out, &result.err};
  bool exited = false;
  bool signalled = false;
  int raw = 0;
  char buffer[4096];
  while (!exited || fds[0].fd >= 0 || fds[1].fd >= 0) {
    const Clock::time_point now = Clock::now();
    if (now >= deadline) {
      ::kill(-pid, SIGKILL);
      result.timed_out = true;
      break;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
    ::poll(fds, 2, static_cast<int>(std::clamp<long long>(left, 1, 20)));
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || fds[k].revents == 0) continue;
      const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[k]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
        ::close(fds[k].fd);
        fds[k].fd = -1;
      }
    }
    if (!exited && ::waitpid(pid, &raw, WNOHANG) == pid) exited = true;
    if (!exited && ready != nullptr && !signalled && (*ready)()) {
      ::kill(pid, signal);
      signalled = true;
    }
  }
  for (const pollfd& fd : fds) {
    if (fd.fd >= 0) ::close(fd.fd);
  }
  if (!exited) {
    while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
    }
  }
  if (WIFSIGNALED(raw)) result.signal = WTERMSIG(raw);
  if (!result.timed_out) {
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : (WIFSIGNALED(raw) ? 128 + WTERMSIG(raw) : -1);
  }
  return result;
}

}  // namespace detail

/// Runs a shell command line, capturing its exit status, stdout and stderr.
inline CliResult run_shell(const std::string& command_line, std::chrono::milliseconds timeout = kDefaultTimeout) {
  return detail::run(command_line, timeout, nullptr, 0);
}

/// Runs a shell command line and sends it `signal` (SIGINT, SIGKILL, ...) as
/// soon as `ready` holds (polled every 20 ms; e.g. has_lines(journal, n));
/// if the command ends first, nothing is sent. Returns what it did.
inline CliResult run_shell_interrupted(const std::string& command_line, const std::function<bool()>& ready, int signal,
                                       std::chrono::milliseconds timeout = kDefaultTimeout) {
  return detail::run(command_line, timeout, &ready, signal);
}

#ifdef DCMSTRESS_EXE
/// The built dcmstress binary.
inline std::filesystem::path dcmstress_exe() { return DCMSTRESS_EXE; }

/// `dcmstress ARGS` as a shell command line (ARGS one shell-quoted string),
/// for run_shell_interrupted or a wrapper such as mpirun.
inline std::string cli_command(const std::string& args) { return shell_quote(dcmstress_exe()) + " " + args; }

/// Runs `dcmstress ARGS` (ARGS one shell-quoted string).
inline CliResult run_cli(const std::string& args, std::chrono::milliseconds timeout = kDefaultTimeout) {
  return run_shell(cli_command(args), timeout);
}
#endif

}  // namespace dcmstress::test
