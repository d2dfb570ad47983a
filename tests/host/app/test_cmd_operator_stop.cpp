// Ctrl-C (SIGINT) during `coopnav sim` and `coopnav slam`, the built
// executable as a real process: the run ends "stopped by the operator",
// exit status 1, and the outputs of what ran are written and parse (they
// were lost: exit 130, nothing written, an empty folder for slam).
#include <CppUTest/TestHarness.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

#include "temp_files.hpp"

namespace {

using coopnav::test::read_text;
using coopnav::test::TempDir;
using coopnav::test::write_text;

namespace fs = std::filesystem;

struct Stopped {
  int status = -1;     // exit status, -1 when killed by a signal
  std::string output;  // stdout and stderr
};

// Starts `coopnav ARGS...` with stdout and stderr into a pipe, reads until
// `ready` has appeared (the run has started), sends SIGINT, reads to the end.
Stopped run_and_interrupt(const std::vector<std::string>& args, const std::string& ready) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<std::string> all{COOPNAV_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int e = posix_spawn(&pid, COOPNAV_EXE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (e != 0) throw std::runtime_error("posix_spawn failed");
  Stopped r;
  bool sent = false;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    r.output.append(buf, static_cast<std::size_t>(n));
    if (!sent && r.output.find(ready) != std::string::npos) {
      kill(pid, SIGINT);
      sent = true;
    }
  }
  close(fds[0]);
  int raw = 0;
  waitpid(pid, &raw, 0);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  if (!sent) r.output += "\n(the ready line never appeared: no SIGINT sent)";
  return r;
}

int count_lines(const std::string& text) {
  int n = 0;
  for (const char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

}  // namespace

TEST_GROUP(OperatorStop){};

TEST(OperatorStop, CtrlCDuringSimWritesTheAbortedMission) {
  TempDir dir;
  const std::string out = dir.path() + "/out";
  const Stopped r = run_and_interrupt({"sim", "straight5m", "--out", out, "--quiet"}, "-> " + out);
  LONGS_EQUAL_TEXT(1, r.status, r.output.c_str());
  STRCMP_CONTAINS("mission ABORTED", r.output.c_str());
  STRCMP_CONTAINS("stopped by the operator", r.output.c_str());
  const std::string summary = read_text(out + "/summary.json");
  STRCMP_CONTAINS("\"mission_completed\":false", summary.c_str());
  STRCMP_CONTAINS("stopped by the operator", summary.c_str());
  // The trajectory holds the cycles that ran: a header and at least one row.
  CHECK_TEXT(count_lines(read_text(out + "/trajectory.csv")) >= 2, read_text(out + "/trajectory.csv").c_str());
  CHECK_TRUE(fs::exists(out + "/top_view.png"));
}

TEST(OperatorStop, CtrlCDuringSlamWritesTheIterationsDone) {
  TempDir dir;
  const std::string out = dir.path() + "/out";
  const Stopped r = run_and_interrupt({"slam", "thesis-3.5", "--out", out, "--camera", "texture"}, "slam: ");
  LONGS_EQUAL_TEXT(1, r.status, r.output.c_str());
  STRCMP_CONTAINS("stopped by the operator after", r.output.c_str());
  const std::string summary = read_text(out + "/summary.json");
  STRCMP_CONTAINS("\"stopped_by_operator\":true", summary.c_str());
  STRCMP_CONTAINS("\"iterations_planned\":254", summary.c_str());
  CHECK_TRUE(fs::exists(out + "/trajectory.csv"));
  CHECK_TRUE(fs::exists(out + "/path_world.png"));
}
