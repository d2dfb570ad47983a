// coopnav/telemetry/json_writer.hpp — a small streaming JSON writer (RFC 8259):
// objects, arrays, strings (escaped), numbers (non-finite written as null),
// booleans. Misuse (a value where a key is due, unbalanced end_*) throws
// std::logic_error.
//
// NOT real-time code: appends to a std::string (allocates). O(output size).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace coopnav::telemetry {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double v);
  JsonWriter& value(long long v);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& null();

  // The document; throws std::logic_error while an object or array is open.
  const std::string& str() const;

 private:
  enum class Scope { kObject, kArray };
  void before_value();
  void write_string(std::string_view s);

  std::string out_;
  std::vector<Scope> stack_;
  std::vector<bool> first_;  // per scope: no element written yet
  bool key_pending_ = false;
  bool done_ = false;
};

}  // namespace coopnav::telemetry
