// The one JSON reader (telemetry/json_reader.hpp): what RFC 8259 accepts is
// read back exactly, what it rejects is refused with a reason and a byte.
#include <CppUTest/TestHarness.h>

#include <string>

#include "coopnav/telemetry/json_reader.hpp"

using coopnav::telemetry::json_in::kMaxDepth;
using coopnav::telemetry::json_in::parse;
using coopnav::telemetry::json_in::Value;

TEST_GROUP(JsonReader){};

TEST(JsonReader, ReadsEveryKindOfValueInOrder) {
  const auto v = parse(R"( {"a": [1, -2.5e3, 0.125], "b": {"t": true, "f": false, "n": null},
                           "s": "x\"\\\/\b\f\n\r\t\u00e9\ud83d\ude00"} )");
  CHECK(v.has_value());
  CHECK(v->is_object());
  LONGS_EQUAL(3, v->keys.size());
  LONGS_EQUAL(3, v->items.size());
  STRCMP_EQUAL("a", v->keys[0].c_str());
  const Value* a = v->find("a");
  CHECK(a != nullptr && a->is_array());
  DOUBLES_EQUAL(-2500.0, a->items[1].number, 0.0);
  DOUBLES_EQUAL(0.125, a->items[2].number, 0.0);
  const Value* b = v->find("b");
  CHECK(b->find("t")->boolean);
  CHECK_FALSE(b->find("f")->boolean);
  CHECK(b->find("n")->type == Value::Type::kNull);
  STRCMP_EQUAL("x\"\\/\b\f\n\r\t\xc3\xa9\xf0\x9f\x98\x80", v->find("s")->text.c_str());
  CHECK(v->find("missing") == nullptr);
}

TEST(JsonReader, RefusesWhatTheRfcRefusesSayingWhere) {
  for (const char* bad : {"NaN",       "Infinity", "-Infinity", "[1,]",     "{\"a\":1,}", "01",          "1.",
                          ".5",        "+1",       "1e",        "\"a\tb\"", "\"\\x\"",    "\"\\ud800\"", "[1] 2",
                          "{\"a\" 1}", "{a: 1}",   "'a'",       "",         "tru",        "\"open",      "[1, 2"}) {
    std::string error;
    CHECK_FALSE_TEXT(parse(bad, &error).has_value(), bad);
    CHECK_TEXT(error.find(" at byte ") != std::string::npos, (std::string(bad) + " -> " + error).c_str());
  }
}

TEST(JsonReader, NestingIsBounded) {
  const std::string ok = std::string(kMaxDepth, '[') + std::string(kMaxDepth, ']');
  CHECK(parse(ok).has_value());
  const std::string deep = std::string(kMaxDepth + 2, '[') + std::string(kMaxDepth + 2, ']');
  std::string error;
  CHECK_FALSE(parse(deep, &error).has_value());
  CHECK(error.find("nested too deep") != std::string::npos);
}
