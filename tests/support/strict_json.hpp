// strict_json.hpp — the tests' JSON (RFC 8259) reader (summary.json, what
// the third-party judges print; library coopnav_test_support): the
// project's own reader (coopnav/telemetry/json_reader.hpp) in the shape the
// tests use. It rejects what the RFC rejects (NaN, Infinity, trailing
// commas, leading zeros, unescaped control characters, trailing text) by
// throwing std::runtime_error with the offset. Allocates.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace coopnav::test {

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<JsonValue> items;   // array elements, or object values
  std::vector<std::string> keys;  // object keys (same order as items)

  // Object member by key; throws std::runtime_error when absent or not an object.
  const JsonValue& at(std::string_view key) const;
};

JsonValue parse_json(std::string_view text);

}  // namespace coopnav::test
