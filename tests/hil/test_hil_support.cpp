// The HIL support library's parts that need no vcan: child processes with
// timeouts and output capture, and the candump log parser.
#include <CppUTest/TestHarness.h>

#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "can_utils.hpp"
#include "child_process.hpp"

using coopnav::hil::ChildProcess;
using coopnav::hil::parse_candump_log;
using namespace std::chrono_literals;

namespace {

bool process_is_dead(pid_t pid) {
  if (kill(pid, 0) != 0) return true;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_field, comm, state;
  return stat >> pid_field >> comm >> state && state == "Z";
}

bool process_is_dead_within(pid_t pid, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!process_is_dead(pid)) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    usleep(5'000);
  }
  return true;
}

}  // namespace

TEST_GROUP(ChildProcess){};

TEST(ChildProcess, ExitCodeAndOutputAreCaptured) {
  const auto r = coopnav::hil::run({"sh", "-c", "echo out; echo err >&2; exit 3"});
  CHECK_FALSE(r.timed_out);
  CHECK(r.status.exited);
  LONGS_EQUAL(3, r.status.exit_code);
  CHECK(r.output.find("out\n") != std::string::npos);
  CHECK(r.output.find("err\n") != std::string::npos);
}

TEST(ChildProcess, ProgramThatOverrunsItsTimeoutIsKilled) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = coopnav::hil::run({"sleep", "30"}, 200ms);
  CHECK(r.timed_out);
  CHECK_FALSE(r.status.success());
  CHECK(std::chrono::steady_clock::now() - start < 10s);
}

TEST(ChildProcess, DestructorKillsTheWholeProcessGroup) {
  pid_t grandchild = 0;
  {
    ChildProcess child({"sh", "-c", "sleep 30 & echo $!; wait"});
    CHECK(child.wait_for_output("\n", 10s));
    grandchild = static_cast<pid_t>(std::stol(child.output()));
  }
  // SIGKILL went to the group: the grandchild is gone, or dead and not yet
  // reaped by its new parent (state Z).
  CHECK(process_is_dead_within(grandchild, 5s));
}

TEST(ChildProcess, MissingProgramIsReportedAtStart) {
  CHECK_THROWS(std::runtime_error, ChildProcess({"coopnav-no-such-program"}));
}

TEST(ChildProcess, WaitForOutputSeesTextAsItIsPrinted) {
  ChildProcess child({"sh", "-c", "echo ready; sleep 30"});
  CHECK(child.wait_for_output("ready", 10s));
  CHECK_FALSE(child.wait(50ms).exited);
}

TEST_GROUP(CandumpLog){};

TEST(CandumpLog, DataExtendedRemoteAndErrorFramesAreParsed) {
  const auto frames = parse_candump_log(
      "(1700000000.000001) vcan0 123#DEADBEEF\n"
      "(1700000000.000002) vcan0 1ABCDE01#01\n"
      "(1700000000.000003) vcan0 602#R\n"
      "(1700000000.000004) vcan0 20000040#0000000000000000\n"
      "(1700000000.000005) vcan0 181#\n");
  LONGS_EQUAL(5, frames.size());
  DOUBLES_EQUAL(1700000000.000001, frames[0].t_s, 1e-7);
  DOUBLES_EQUAL(1700000000.000005, frames[4].t_s, 1e-7);
  UNSIGNED_LONGS_EQUAL(0x123, frames[0].id);
  LONGS_EQUAL(4, frames[0].data.size());
  UNSIGNED_LONGS_EQUAL(0xEF, frames[0].data[3]);
  CHECK(frames[1].extended);
  UNSIGNED_LONGS_EQUAL(0x1ABCDE01, frames[1].id);
  CHECK(frames[2].remote);
  CHECK(frames[3].error);
  UNSIGNED_LONGS_EQUAL(0x40, frames[3].id);
  LONGS_EQUAL(0, frames[4].data.size());
  STRCMP_EQUAL("vcan0", frames[0].interface.c_str());
}

TEST(CandumpLog, MalformedLinesAreSkipped) {
  const auto frames = parse_candump_log("garbage\n(1.0) vcan0 12G#00\n(1.0) vcan0 123#ABC\n(1.0) vcan0 7FF#00\n");
  LONGS_EQUAL(1, frames.size());
  UNSIGNED_LONGS_EQUAL(0x7FF, frames[0].id);
}
