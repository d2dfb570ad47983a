// coopnav/telemetry/json_reader.hpp — the project's one strict JSON reader
// (RFC 8259): what clients send the live server, what `coopnav replay` reads
// back, and in the tests summary.json and what the third-party judges print
// (tests/support strict_json.hpp adapts it). It rejects what the RFC rejects
// (NaN, Infinity, trailing commas, leading zeros, unescaped control
// characters, text after the value); bounded depth (kMaxDepth), input
// bounded by the caller.
// Numbers are doubles. Strings decode \uXXXX escapes to UTF-8 and refuse a
// surrogate without its pair. Not real-time code: allocates.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace coopnav::telemetry::json_in {

inline constexpr int kMaxDepth = 64;

struct Value {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject } type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  // An array's elements; an object's values, keys[k] naming items[k], in
  // the text's order. (Two vectors: a std::pair<std::string, Value> member
  // would need Value complete here.)
  std::vector<Value> items;
  std::vector<std::string> keys;

  const Value* find(std::string_view key) const noexcept {
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (keys[k] == key) return &items[k];
    return nullptr;
  }
  bool is_object() const noexcept { return type == Type::kObject; }
  bool is_array() const noexcept { return type == Type::kArray; }
  bool is_string() const noexcept { return type == Type::kString; }
  bool is_number() const noexcept { return type == Type::kNumber; }
};

// The whole text as one value, or nullopt (with `error` saying where and why).
std::optional<Value> parse(std::string_view text, std::string* error = nullptr);

}  // namespace coopnav::telemetry::json_in
