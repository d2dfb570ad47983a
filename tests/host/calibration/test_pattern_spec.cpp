#include <CppUTest/TestHarness.h>

#include "coopnav/calibration/pattern_spec.hpp"

using namespace coopnav::calibration;

TEST_GROUP(PatternSpec){};

TEST(PatternSpec, ParsesTheThesisLineGrid) {
  PatternSpec s;
  std::string error;
  CHECK(parse_pattern_spec("lines:9x9:0.02", s, error));
  CHECK(s.kind == PatternKind::kLineGrid);
  LONGS_EQUAL(9, s.cols);
  LONGS_EQUAL(9, s.rows);
  DOUBLES_EQUAL(0.02, s.spacing_m, 0.0);
  STRCMP_EQUAL("lines:9x9:0.02", to_string(s).c_str());
}

TEST(PatternSpec, ParsesAChessboardWithInnerCorners) {
  PatternSpec s;
  std::string error;
  CHECK(parse_pattern_spec("chessboard:9x6:0.025", s, error));
  CHECK(s.kind == PatternKind::kChessboard);
  LONGS_EQUAL(9, s.cols);
  LONGS_EQUAL(6, s.rows);
  DOUBLES_EQUAL(0.025, s.spacing_m, 0.0);
}

TEST(PatternSpec, RejectsMalformedTextWithAMessageThatShowsTheForm) {
  const char* bad[] = {"lines",          "lines:9x9",       "dots:9x9:0.02", "lines:9:0.02", "lines:9xA:0.02",
                       "lines:2x9:0.02", "lines:9x9:-0.02", "lines:9x9:0",   "lines:9x9:2cm"};
  for (const char* text : bad) {
    PatternSpec s;
    std::string error;
    CHECK_FALSE_TEXT(parse_pattern_spec(text, s, error), text);
    CHECK_TEXT(!error.empty(), text);
  }
  PatternSpec s;
  std::string error;
  parse_pattern_spec("dots:9x9:0.02", s, error);
  CHECK(error.find("lines:COLSxROWS:SPACING_M") != std::string::npos);
}

TEST(PatternSpec, PointsGoRowByRowWithXAlongARow) {
  PatternSpec s;
  s.cols = 4;
  s.rows = 3;
  s.spacing_m = 0.5;
  const auto p = pattern_points(s);
  LONGS_EQUAL(12, p.size());
  DOUBLES_EQUAL(0.5, p[1].x(), 0.0);
  DOUBLES_EQUAL(0.0, p[1].y(), 0.0);
  DOUBLES_EQUAL(0.0, p[4].x(), 0.0);
  DOUBLES_EQUAL(0.5, p[4].y(), 0.0);
  DOUBLES_EQUAL(1.5, p[11].x(), 0.0);
  DOUBLES_EQUAL(1.0, p[11].y(), 0.0);
}
