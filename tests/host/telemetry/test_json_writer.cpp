#include <CppUTest/TestHarness.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "coopnav/telemetry/json_writer.hpp"

using coopnav::telemetry::JsonWriter;

TEST_GROUP(JsonWriter){};

TEST(JsonWriter, WritesNestedObjectsAndArrays) {
  JsonWriter j;
  j.begin_object()
      .key("a")
      .value(1)
      .key("b")
      .begin_array()
      .value(true)
      .value("x")
      .null()
      .end_array()
      .key("c")
      .begin_object()
      .end_object()
      .end_object();
  STRCMP_EQUAL(R"({"a":1,"b":[true,"x",null],"c":{}})", j.str().c_str());
}

TEST(JsonWriter, NumbersRoundTripAndNonFiniteBecomeNull) {
  JsonWriter j;
  j.begin_array().value(0.1).value(std::numeric_limits<double>::infinity()).value(std::nan("")).end_array();
  STRCMP_EQUAL("[0.10000000000000001,null,null]", j.str().c_str());
}

TEST(JsonWriter, EscapesStrings) {
  JsonWriter j;
  j.begin_array().value("q\"b\\n\nt\t\x01").end_array();
  STRCMP_EQUAL(R"(["q\"b\\n\nt\t\u0001"])", j.str().c_str());
}

TEST(JsonWriter, RejectsMisuse) {
  JsonWriter a;
  a.begin_object();
  CHECK_THROWS(std::logic_error, a.value(1));  // value without key
  CHECK_THROWS(std::logic_error, a.end_array());
  CHECK_THROWS(std::logic_error, a.str());  // unclosed
  JsonWriter b;
  b.begin_array();
  CHECK_THROWS(std::logic_error, b.key("k"));
}
