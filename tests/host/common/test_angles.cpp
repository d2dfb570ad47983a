#include <CppUTest/TestHarness.h>

#include "coopnav/common/angles.hpp"

using coopnav::kPi;
using coopnav::wrap_angle;

TEST_GROUP(WrapAngle){};

TEST(WrapAngle, LeavesAnglesInsideTheRangeAlone) { DOUBLES_EQUAL(0.5, wrap_angle(0.5), 1e-15); }

TEST(WrapAngle, FoldsMultiplesOfTwoPi) { DOUBLES_EQUAL(0.25, wrap_angle(0.25 + 6.0 * kPi), 1e-12); }

TEST(WrapAngle, MapsMinusPiToPlusPi) { DOUBLES_EQUAL(kPi, wrap_angle(-kPi), 1e-15); }

TEST(WrapAngle, WrapsJustPastPiToNegative) { DOUBLES_EQUAL(-kPi + 0.1, wrap_angle(kPi + 0.1), 1e-12); }
