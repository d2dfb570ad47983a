#include <CppUTest/TestHarness.h>

#include "coopnav/ir/repeat_scheduler.hpp"

using coopnav::ir::HumanoidCommand;
using coopnav::ir::RepeatScheduler;

namespace {
constexpr std::int64_t kPeriod = 500'000'000;
}

TEST_GROUP(RepeatScheduler) { RepeatScheduler s{kPeriod}; };

TEST(RepeatScheduler, NothingIsDueBeforeTheFirstRequest) { CHECK_FALSE(s.due(0).has_value()); }

TEST(RepeatScheduler, ANewCommandIsDueAtOnce) {
  s.request(HumanoidCommand::kWalkForward);
  CHECK(s.due(1) == HumanoidCommand::kWalkForward);
}

TEST(RepeatScheduler, AnUnchangedCommandWaitsForTheRepeatPeriod) {
  s.request(HumanoidCommand::kWalkForward);
  s.sent(1'000);
  s.request(HumanoidCommand::kWalkForward);  // the loop asks every cycle
  CHECK_FALSE(s.due(1'000 + kPeriod - 1).has_value());
  CHECK(s.due(1'000 + kPeriod) == HumanoidCommand::kWalkForward);
}

TEST(RepeatScheduler, AChangedCommandPreemptsTheRepeatWait) {
  s.request(HumanoidCommand::kWalkForward);
  s.sent(1'000);
  s.request(HumanoidCommand::kStop);
  CHECK(s.due(2'000) == HumanoidCommand::kStop);
}

TEST(RepeatScheduler, AFailedSendIsDueAgainImmediately) {
  s.request(HumanoidCommand::kTurnLeft);
  s.failed();
  CHECK(s.due(5) == HumanoidCommand::kTurnLeft);
  s.sent(5);
  CHECK_FALSE(s.due(6).has_value());
}
