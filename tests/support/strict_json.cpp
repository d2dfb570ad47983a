// The tests' JSON reader is the project's (telemetry/json_reader.hpp), its
// values copied into JsonValue, the shape the tests were written against.
#include "strict_json.hpp"

#include <stdexcept>
#include <string>

#include "coopnav/telemetry/json_reader.hpp"

namespace coopnav::test {

namespace {

using telemetry::json_in::Value;

JsonValue copy(const Value& v) {
  JsonValue out;
  switch (v.type) {
    case Value::Type::kNull: out.kind = JsonValue::Kind::kNull; break;
    case Value::Type::kBool:
      out.kind = JsonValue::Kind::kBool;
      out.boolean = v.boolean;
      break;
    case Value::Type::kNumber:
      out.kind = JsonValue::Kind::kNumber;
      out.number = v.number;
      break;
    case Value::Type::kString:
      out.kind = JsonValue::Kind::kString;
      out.text = v.text;
      break;
    case Value::Type::kArray:
      out.kind = JsonValue::Kind::kArray;
      for (const Value& item : v.items) out.items.push_back(copy(item));
      break;
    case Value::Type::kObject:
      out.kind = JsonValue::Kind::kObject;
      out.keys = v.keys;
      for (const Value& item : v.items) out.items.push_back(copy(item));
      break;
  }
  return out;
}

}  // namespace

const JsonValue& JsonValue::at(std::string_view key) const {
  if (kind != Kind::kObject) throw std::runtime_error("JSON: not an object (looking for '" + std::string(key) + "')");
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return items[i];
  throw std::runtime_error("JSON: no key '" + std::string(key) + "'");
}

JsonValue parse_json(std::string_view text) {
  std::string error;
  const auto v = telemetry::json_in::parse(text, &error);
  if (!v) throw std::runtime_error("invalid JSON: " + error);
  return copy(*v);
}

}  // namespace coopnav::test
