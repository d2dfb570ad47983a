#include <CppUTest/TestHarness.h>

#include "coopnav/ir/ir_codes.hpp"

using namespace coopnav::ir;

TEST_GROUP(IrCodes){};

// The Robosapien codes the humanoid understands (from its remote).
TEST(IrCodes, TableCarriesTheRobosapienCodes) {
  LONGS_EQUAL(0x80, info(HumanoidCommand::kTurnRight).code);
  LONGS_EQUAL(0x86, info(HumanoidCommand::kWalkForward).code);
  LONGS_EQUAL(0x87, info(HumanoidCommand::kWalkBackward).code);
  LONGS_EQUAL(0x88, info(HumanoidCommand::kTurnLeft).code);
  LONGS_EQUAL(0x8E, info(HumanoidCommand::kStop).code);
}

TEST(IrCodes, FindsCommandsByTheirIrTransNames) {
  const IrCommandInfo* i = find_irtrans("robosapien", "walk_forward");
  CHECK(i != nullptr);
  CHECK(i->command == HumanoidCommand::kWalkForward);
  CHECK(find_irtrans("robosapien", "dance") == nullptr);
  CHECK(find_irtrans("tv", "stop") == nullptr);
  CHECK_TRUE(knows_remote("robosapien"));
  CHECK_FALSE(knows_remote("tv"));
}
