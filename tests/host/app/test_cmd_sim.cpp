// `coopnav sim` as the built executable: the scenario file's `seed:` is the
// run's default seed, and --seed overrides it (both printed and in
// summary.json). A 0.3 m variant of the bundled straight5m keeps it short.
#include <CppUTest/TestHarness.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "temp_files.hpp"

namespace {

using coopnav::test::read_text;
using coopnav::test::TempDir;
using coopnav::test::write_text;

namespace fs = std::filesystem;

// straight5m.yaml with `seed: 1` -> `seed: <seed>` and a 0.3 m mission.
std::string write_scenario(const TempDir& dir, unsigned seed) {
  std::string t = read_text(std::string(COOPNAV_SCENARIO_DIR) + "/straight5m.yaml");
  auto replace_once = [&](const std::string& from, const std::string& to) {
    const std::size_t pos = t.find(from);
    if (pos == std::string::npos || t.find(from, pos + 1) != std::string::npos) {
      throw std::logic_error("straight5m.yaml: '" + from + "' not found exactly once");
    }
    t.replace(pos, from.size(), to);
  };
  replace_once("\nseed: 1\n", "\nseed: " + std::to_string(seed) + "\n");
  replace_once("  - straight_m: 5.0", "  - straight_m: 0.3");
  const std::string path = dir.path() + "/short.yaml";
  std::ofstream(path) << t;
  return path;
}

struct Run {
  int status = -1;
  std::string out, summary;
};

Run run_sim(const TempDir& dir, const std::string& args) {
  const std::string out = dir.path() + "/stdout.txt";
  const std::string cmd = std::string("'") + COOPNAV_EXE + "' sim " + args + " --quiet >'" + out + "' 2>&1";
  const int raw = std::system(cmd.c_str());
  Run r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.summary = read_text(dir.path() + "/out/summary.json");
  return r;
}

}  // namespace

TEST_GROUP(CmdSim){};

TEST(CmdSim, TheScenarioSeedIsTheDefault) {
  TempDir dir;
  const std::string scenario = write_scenario(dir, 7);
  const Run r = run_sim(dir, "'" + scenario + "' --out '" + dir.path() + "/out'");
  LONGS_EQUAL_TEXT(0, r.status, r.out.c_str());
  STRCMP_CONTAINS("(seed 7,", r.out.c_str());
  STRCMP_CONTAINS("\"seed\":7,", r.summary.c_str());
}

TEST(CmdSim, SeedOptionOverridesTheScenario) {
  TempDir dir;
  const std::string scenario = write_scenario(dir, 7);
  const Run r = run_sim(dir, "'" + scenario + "' --seed 3 --out '" + dir.path() + "/out'");
  LONGS_EQUAL_TEXT(0, r.status, r.out.c_str());
  STRCMP_CONTAINS("(seed 3,", r.out.c_str());
  STRCMP_CONTAINS("\"seed\":3,", r.summary.c_str());
}

// Bad arguments: one clear line naming the problem, exit status 2, nothing run.
TEST(CmdSim, AFolderAsScenarioIsNamedAsAFolder) {
  TempDir dir;
  const Run r = run_sim(dir, "'" + dir.path() + "' --out '" + dir.path() + "/out'");
  LONGS_EQUAL(2, r.status);
  STRCMP_CONTAINS("is a folder, not a scenario file", r.out.c_str());
}

TEST(CmdSim, ASeedBeyond32BitsSaysTheRange) {
  TempDir dir;
  const std::string scenario = write_scenario(dir, 7);
  const Run r = run_sim(dir, "'" + scenario + "' --seed 4294967296 --out '" + dir.path() + "/out'");
  LONGS_EQUAL(2, r.status);
  STRCMP_CONTAINS("--seed must be at most 4294967295, got '4294967296'", r.out.c_str());
  const Run n = run_sim(dir, "'" + scenario + "' --seed -3 --out '" + dir.path() + "/out'");
  LONGS_EQUAL(2, n.status);
  STRCMP_CONTAINS("--seed needs a non-negative integer, got '-3'", n.out.c_str());
}

// `coopnav` without a command: the whole usage on stderr, exit 2.
TEST(CmdSim, NoCommandPrintsTheWholeUsageOnStderr) {
  TempDir dir;
  const std::string out = dir.path() + "/o.txt", err = dir.path() + "/e.txt";
  const int raw = std::system((std::string("'") + COOPNAV_EXE + "' >'" + out + "' 2>'" + err + "'").c_str());
  LONGS_EQUAL(2, WIFEXITED(raw) ? WEXITSTATUS(raw) : -1);
  STRCMP_EQUAL("", read_text(out).c_str());
  STRCMP_CONTAINS("usage: coopnav <command>", read_text(err).c_str());
  STRCMP_CONTAINS("  sim ", read_text(err).c_str());
}

// `coopnav --version`: the project's version and the git commit it was built from.
TEST(CmdSim, VersionNamesTheVersionAndTheCommit) {
  TempDir dir;
  const std::string out = dir.path() + "/o.txt";
  const int raw = std::system((std::string("'") + COOPNAV_EXE + "' --version >'" + out + "' 2>&1").c_str());
  LONGS_EQUAL(0, WIFEXITED(raw) ? WEXITSTATUS(raw) : -1);
  const std::string text = read_text(out);
  STRCMP_CONTAINS("coopnav 0.1.0 (git ", text.c_str());
  CHECK_TEXT(text.size() > std::string("coopnav 0.1.0 (git )\n").size(), text.c_str());
  CHECK_TEXT(text.back() == '\n' && text[text.size() - 2] == ')', text.c_str());
}
