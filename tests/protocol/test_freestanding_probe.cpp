// Runs the codec code that was compiled with the firmware's flags.
#include <CppUTest/TestHarness.h>

#include "coopnav/protocol.hpp"
#include "freestanding_probe.hpp"

TEST_GROUP(ProtocolFreestanding){};

TEST(ProtocolFreestanding, EveryMessageRoundTripsInTheNoExceptionsBuild) {
  LONGS_EQUAL(coopnav::proto::kMessageCount, coopnav::proto::test::freestanding_round_trips());
}
