// A small JSON reader for the interop tests (reads what decode_candump.cjs prints).
// Test code only: allocates freely, throws std::runtime_error on malformed input.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace coopnav::interop {

struct Json {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Json> array;
  std::vector<std::pair<std::string, Json>> object;  // in document order

  // Member `key` of an object, or nullptr. O(members).
  const Json* find(std::string_view key) const;
  // Member `key`; throws std::runtime_error naming the key when it is missing.
  const Json& at(std::string_view key) const;
};

// Parses a whole JSON document (RFC 8259; \u escapes outside ASCII become '?').
Json parse_json(std::string_view text);

}  // namespace coopnav::interop
