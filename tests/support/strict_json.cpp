#include "strict_json.hpp"

#include <cstdlib>
#include <stdexcept>

namespace coopnav::test {

namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  JsonValue document() {
    JsonValue v = value();
    skip_space();
    if (i_ != s_.size()) fail("trailing text");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("invalid JSON at offset " + std::to_string(i_) + ": " + what);
  }
  void skip_space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void expect(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) fail("expected '" + std::string(word) + "'");
    i_ += word.size();
  }
  static bool digit(char c) { return c >= '0' && c <= '9'; }

  JsonValue value() {
    skip_space();
    JsonValue v;
    const char c = peek();
    if (c == '{') return object();
    if (c == '[') return array();
    if (c == '"') {
      v.kind = JsonValue::Kind::kString;
      v.text = string();
    } else if (c == 't') {
      expect("true");
      v.kind = JsonValue::Kind::kBool;
      v.boolean = true;
    } else if (c == 'f') {
      expect("false");
      v.kind = JsonValue::Kind::kBool;
    } else if (c == 'n') {
      expect("null");
    } else {
      v.kind = JsonValue::Kind::kNumber;
      v.number = number();
    }
    return v;
  }

  double number() {
    const std::size_t start = i_;
    if (peek() == '-') ++i_;
    if (peek() == '0') {
      ++i_;
    } else if (digit(peek())) {
      while (digit(peek())) ++i_;
    } else {
      fail("expected a value");
    }
    if (peek() == '.') {
      ++i_;
      if (!digit(peek())) fail("digit expected after '.'");
      while (digit(peek())) ++i_;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++i_;
      if (peek() == '+' || peek() == '-') ++i_;
      if (!digit(peek())) fail("digit expected in the exponent");
      while (digit(peek())) ++i_;
    }
    return std::strtod(std::string(s_.substr(start, i_ - start)).c_str(), nullptr);
  }

  std::string string() {
    ++i_;  // opening quote
    std::string out;
    while (true) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = peek();
      ++i_;
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          if (i_ + 4 > s_.size()) fail("short \\u escape");
          const unsigned long code = std::strtoul(std::string(s_.substr(i_, 4)).c_str(), nullptr, 16);
          i_ += 4;
          out += code < 0x80 ? static_cast<char>(code) : '?';  // tests only need ASCII
          break;
        }
        default: fail("bad escape");
      }
    }
  }

  JsonValue array() {
    ++i_;
    JsonValue v;
    v.kind = JsonValue::Kind::kArray;
    skip_space();
    if (peek() == ']') {
      ++i_;
      return v;
    }
    while (true) {
      v.items.push_back(value());
      skip_space();
      if (peek() == ']') {
        ++i_;
        return v;
      }
      if (peek() != ',') fail("expected ',' or ']'");
      ++i_;
    }
  }

  JsonValue object() {
    ++i_;
    JsonValue v;
    v.kind = JsonValue::Kind::kObject;
    skip_space();
    if (peek() == '}') {
      ++i_;
      return v;
    }
    while (true) {
      skip_space();
      if (peek() != '"') fail("expected a key");
      v.keys.push_back(string());
      skip_space();
      if (peek() != ':') fail("expected ':'");
      ++i_;
      v.items.push_back(value());
      skip_space();
      if (peek() == '}') {
        ++i_;
        return v;
      }
      if (peek() != ',') fail("expected ',' or '}'");
      ++i_;
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

}  // namespace

const JsonValue& JsonValue::at(std::string_view key) const {
  if (kind != Kind::kObject) throw std::runtime_error("JSON value is not an object");
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k] == key) return items[k];
  throw std::runtime_error("JSON object has no key '" + std::string(key) + "'");
}

JsonValue parse_json(std::string_view text) { return Parser(text).document(); }

}  // namespace coopnav::test
