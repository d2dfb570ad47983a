// Child processes for HIL tests (see child_process.hpp).
#include "child_process.hpp"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>

namespace coopnav::hil {
namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left < 0 ? 0 : static_cast<int>(left);
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv) {
  if (argv.empty()) throw std::runtime_error("ChildProcess: empty argv");
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  // posix_spawn (vfork-like): no copy of the parent's page tables, which
  // matters for an ASan parent (terabytes of shadow mappings) under emulation.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);  // its own group: signal() reaches its children too
  const int err = posix_spawnp(&pid_, args[0], &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[1]);
  if (err != 0) {
    ::close(fds[0]);
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  }
  out_fd_ = fds[0];
  fcntl(out_fd_, F_SETFL, O_NONBLOCK);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_.exited) {
    ::kill(-pid_, SIGKILL);
    reap(true);
  }
  if (out_fd_ >= 0) ::close(out_fd_);
}

void ChildProcess::signal(int sig) {
  if (pid_ > 0 && !status_.exited) ::kill(-pid_, sig);
}

void ChildProcess::drain(int timeout_ms) {
  if (out_fd_ < 0) return;
  pollfd pfd{out_fd_, POLLIN, 0};
  if (poll(&pfd, 1, timeout_ms) <= 0) return;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(out_fd_, buf, sizeof(buf));
    if (n > 0) {
      output_.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {  // every writer closed the pipe
      ::close(out_fd_);
      out_fd_ = -1;
    }
    return;
  }
}

bool ChildProcess::reap(bool block) {
  if (status_.exited) return true;
  int st = 0;
  const pid_t r = waitpid(pid_, &st, block ? 0 : WNOHANG);
  if (r != pid_) return false;
  status_.exited = true;
  if (WIFEXITED(st)) status_.exit_code = WEXITSTATUS(st);
  if (WIFSIGNALED(st)) status_.term_signal = WTERMSIG(st);
  return true;
}

ExitStatus ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!reap(false)) {
    const int left = remaining_ms(deadline);
    if (left == 0) return status_;
    drain(left < 20 ? left : 20);
    if (out_fd_ < 0) usleep(2000);
  }
  drain(0);
  while (out_fd_ >= 0 && remaining_ms(deadline) > 0) drain(20);  // output of grandchildren
  return status_;
}

ExitStatus ChildProcess::stop(std::chrono::milliseconds grace) {
  if (wait(grace).exited) return status_;
  signal(SIGTERM);
  if (wait(std::chrono::seconds(1)).exited) return status_;
  signal(SIGKILL);
  reap(true);
  drain(0);
  return status_;
}

const std::string& ChildProcess::output() {
  drain(0);
  return output_;
}

bool ChildProcess::wait_for_output(std::string_view needle, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (output_.find(needle) != std::string::npos) return true;
    if (out_fd_ < 0 || remaining_ms(deadline) == 0) return false;
    drain(remaining_ms(deadline) < 20 ? remaining_ms(deadline) : 20);
  }
}

RunResult run(std::vector<std::string> argv, std::chrono::milliseconds timeout) {
  ChildProcess child(std::move(argv));
  RunResult result;
  result.status = child.wait(timeout);
  if (!result.status.exited) {
    result.timed_out = true;
    result.status = child.stop(std::chrono::milliseconds(0));
  }
  result.output = child.output();
  return result;
}

}  // namespace coopnav::hil
