// tests/hil/support/child_process.hpp — start a program as a child process
// (its own process group), capture its stdout+stderr, wait with a timeout,
// and kill it (the whole group) when the owner goes out of scope, so a
// failing test leaves no process behind. Test support code: allocates and
// throws std::runtime_error on set-up failures.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace coopnav::hil {

struct ExitStatus {
  bool exited = false;  // false: still running (timed out)
  int exit_code = -1;   // when exited normally
  int term_signal = 0;  // when killed by a signal
  bool success() const { return exited && term_signal == 0 && exit_code == 0; }
};

class ChildProcess {
 public:
  // Starts argv[0] (looked up in PATH) with argv (posix_spawnp). Throws
  // std::runtime_error when the program cannot be started.
  explicit ChildProcess(std::vector<std::string> argv);
  ~ChildProcess();  // SIGKILL to the process group if still running, then reaps
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Sends `sig` to the child's process group.
  void signal(int sig);
  // Waits up to `timeout` for the child to exit, collecting its output.
  ExitStatus wait(std::chrono::milliseconds timeout);
  // wait(); if still running, SIGTERM, then SIGKILL after 1 s.
  ExitStatus stop(std::chrono::milliseconds grace);
  // Everything captured so far (reads what is available without blocking).
  const std::string& output();
  // Waits until the output contains `needle`; false on timeout or exit.
  bool wait_for_output(std::string_view needle, std::chrono::milliseconds timeout);

 private:
  void drain(int timeout_ms);  // reads the pipe, waiting at most timeout_ms for data
  bool reap(bool block);

  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string output_;
  ExitStatus status_{};
};

// Runs a program to completion (killing it after `timeout`); returns its exit
// status and combined output.
struct RunResult {
  ExitStatus status;
  bool timed_out = false;  // killed after `timeout`
  std::string output;
};
RunResult run(std::vector<std::string> argv, std::chrono::milliseconds timeout = std::chrono::seconds(20));

}  // namespace coopnav::hil
