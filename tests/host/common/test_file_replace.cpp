// replace_file_contents: the whole text or the old file, never half; the mode
// of an existing file kept, a new file's as open() gives it; no temporary
// file left behind, also when the write fails.
#include <CppUTest/TestHarness.h>

#include <sys/stat.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "coopnav/common/file_replace.hpp"
#include "temp_files.hpp"

using coopnav::replace_file_contents;
using coopnav::test::read_text;
using coopnav::test::TempDir;

namespace {

int entries(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

unsigned mode_of(const std::string& path) {
  struct stat st {};
  CHECK_EQUAL(0, ::stat(path.c_str(), &st));
  return st.st_mode & 07777;
}

}  // namespace

TEST_GROUP(FileReplace){};

TEST(FileReplace, WritesANewFileWithTheUmasksMode) {
  TempDir dir;
  const mode_t old_mask = ::umask(022);
  replace_file_contents(dir / "a.json", "{\"x\":1}\n");
  ::umask(old_mask);
  STRCMP_EQUAL("{\"x\":1}\n", read_text(dir / "a.json").c_str());
  LONGS_EQUAL(0644, mode_of(dir / "a.json"));
  LONGS_EQUAL(1, entries(dir.path()));
}

TEST(FileReplace, ReplacesAnExistingFileKeepingItsMode) {
  TempDir dir;
  replace_file_contents(dir / "a.csv", std::string(100000, 'x'));
  std::filesystem::permissions(dir / "a.csv", std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  replace_file_contents(dir / "a.csv", "short\n");
  STRCMP_EQUAL("short\n", read_text(dir / "a.csv").c_str());
  LONGS_EQUAL(0600, mode_of(dir / "a.csv"));
  LONGS_EQUAL(1, entries(dir.path()));
}

TEST(FileReplace, AFailureNamesThePathAndLeavesNothing) {
  TempDir dir;
  try {
    replace_file_contents(dir / "missing/folder/a.json", "x");
    FAIL("no error for a missing folder");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS("cannot write ", e.what());
    STRCMP_CONTAINS("missing/folder/a.json", e.what());
  }
  LONGS_EQUAL(0, entries(dir.path()));
}
