#include "cli/generator_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "btcheck/diagnostics/diagnostics.hpp"

extern char** environ;

namespace btcheck::cli {
namespace {

// Closes a descriptor once.
class Descriptor {
 public:
  explicit Descriptor(int fd = -1) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() { reset(); }
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

[[noreturn]] void fail(const GeneratorProcessOptions& options, const check::LoopRound& round,
                       const std::string& what) {
  throw InputError({"--generator", 0, 0},
                   fmt::format("the generator `{}` {} (round {}, {} step `{}`)", options.command,
                               what, round.round, check::to_string(round.phase), round.step),
                   "the generator reads the prompt on stdin and writes its answer on stdout");
}

// The environment of the child: ours, and the round.
std::vector<std::string> child_environment(const check::LoopRound& round) {
  std::vector<std::string> out;
  for (char** e = environ; *e != nullptr; ++e)
    if (std::strncmp(*e, "BTCHECK_LOOP_", 13) != 0) out.emplace_back(*e);
  out.push_back(fmt::format("BTCHECK_LOOP_ROUND={}", round.round));
  out.push_back(fmt::format("BTCHECK_LOOP_PHASE={}", check::to_string(round.phase)));
  out.push_back(fmt::format("BTCHECK_LOOP_STEP={}", round.step));
  out.push_back(fmt::format("BTCHECK_LOOP_ATTEMPT={}", round.attempt));
  return out;
}

// Starts `/bin/sh -c command` with stdin and stdout connected to the two sockets' far ends.
pid_t spawn(const GeneratorProcessOptions& options, const check::LoopRound& round, int child_in,
            int child_out) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, child_in, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, child_out, STDOUT_FILENO);
  std::vector<std::string> environment = child_environment(round);
  std::vector<char*> envp;
  for (std::string& e : environment)
    envp.push_back(e.data());
  envp.push_back(nullptr);
  std::string shell = "/bin/sh", flag = "-c", command = options.command;
  char* argv[] = {shell.data(), flag.data(), command.data(), nullptr};
  pid_t pid = -1;
  const int error = posix_spawn(&pid, "/bin/sh", &actions, nullptr, argv, envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) fail(options, round, fmt::format("could not start: {}", std::strerror(error)));
  return pid;
}

void socket_pair(int fds[2], const GeneratorProcessOptions& options,
                 const check::LoopRound& round) {
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    fail(options, round, fmt::format("could not be connected: {}", std::strerror(errno)));
}

}  // namespace

std::string run_generator(const GeneratorProcessOptions& options, const check::LoopRound& round) {
  int in[2], out[2];
  socket_pair(in, options, round);
  Descriptor to_child(in[0]), child_in(in[1]);
  socket_pair(out, options, round);
  Descriptor from_child(out[0]), child_out(out[1]);
  const pid_t pid = spawn(options, round, child_in.get(), child_out.get());
  child_in.reset();
  child_out.reset();
  ::fcntl(to_child.get(), F_SETFL, O_NONBLOCK);
  ::fcntl(from_child.get(), F_SETFL, O_NONBLOCK);

  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options.timeout_seconds);
  std::string answer;
  std::size_t written = 0;
  std::string problem;
  char buffer[65536];
  while (from_child.get() >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      problem = fmt::format("gave no answer within {} s", options.timeout_seconds);
      break;
    }
    pollfd fds[2] = {{from_child.get(), POLLIN, 0}, {to_child.get(), POLLOUT, 0}};
    const int ready = ::poll(fds, to_child.get() >= 0 ? 2 : 1, static_cast<int>(left.count()));
    if (ready < 0 && errno != EINTR) {
      problem = fmt::format("could not be read: {}", std::strerror(errno));
      break;
    }
    if (to_child.get() >= 0 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::send(to_child.get(), round.prompt.data() + written,
                               round.prompt.size() - written, MSG_NOSIGNAL);
      if (n > 0) written += static_cast<std::size_t>(n);
      // All sent, or the child stopped reading (it may answer without reading everything).
      if (written == round.prompt.size() || (n < 0 && errno != EAGAIN)) to_child.reset();
    }
    if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
      const ssize_t n = ::read(from_child.get(), buffer, sizeof buffer);
      if (n == 0) from_child.reset();
      if (n > 0) answer.append(buffer, static_cast<std::size_t>(n));
      if (answer.size() > options.max_answer_bytes) {
        problem = fmt::format("wrote more than {} bytes", options.max_answer_bytes);
        break;
      }
    }
  }
  // Its stdout is closed; it still must exit before the deadline.
  int status = 0;
  while (problem.empty()) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      problem = fmt::format("did not exit within {} s", options.timeout_seconds);
      break;
    }
    ::usleep(1000);
  }
  if (!problem.empty()) {
    ::kill(pid, SIGKILL);
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (!problem.empty()) fail(options, round, problem);
  if (WIFSIGNALED(status))
    fail(options, round, fmt::format("was killed by signal {}", WTERMSIG(status)));
  if (WEXITSTATUS(status) != 0)
    fail(options, round, fmt::format("exited with status {}", WEXITSTATUS(status)));
  return answer;
}

}  // namespace btcheck::cli
