// VcanInterface: unique names, removal when the test fails, clean-up of
// interfaces left behind by crashed test processes.
#include <CppUTest/TestHarness.h>

#include <net/if.h>

#include <stdexcept>
#include <string>

#include "child_process.hpp"
#include "vcan_interface.hpp"

using coopnav::hil::VcanInterface;

TEST_GROUP(VcanInterfaceHil){};

TEST(VcanInterfaceHil, TwoInterfacesGetDifferentNamesAndAreUp) {
  VcanInterface a;
  VcanInterface b;
  CHECK(a.name() != b.name());
  CHECK(a.exists());
  const auto r = coopnav::hil::run({"ip", "-o", "link", "show", "dev", a.name()});
  CHECK(r.output.find("UP") != std::string::npos);
}

TEST(VcanInterfaceHil, InterfaceIsRemovedWhenTheTestFailsInsideItsScope) {
  // CppUTest ends a failing test by throwing, so this is what a FAIL() does.
  std::string name;
  try {
    VcanInterface vcan;
    name = vcan.name();
    throw std::runtime_error("a failing check");
  } catch (const std::runtime_error&) {
  }
  CHECK_FALSE(name.empty());
  UNSIGNED_LONGS_EQUAL(0, if_nametoindex(name.c_str()));
}

TEST(VcanInterfaceHil, InterfacesOfDeadProcessesAreRemovedByTheNextOne) {
  // A pid that has just exited, and an interface named as if it had made it.
  coopnav::hil::ChildProcess gone({"true"});
  const pid_t dead = gone.pid();
  CHECK(gone.wait(std::chrono::seconds(10)).exited);
  const std::string stale = "cnv" + std::to_string(dead) + "_0";
  CHECK(coopnav::hil::run({"ip", "link", "add", "dev", stale, "type", "vcan"}).status.success());
  CHECK(if_nametoindex(stale.c_str()) != 0);
  VcanInterface fresh;
  UNSIGNED_LONGS_EQUAL(0, if_nametoindex(stale.c_str()));
}
