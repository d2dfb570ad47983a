// The refusal rule every YAML reader of the project shares
// (host/common yaml_file.hpp, yaml_reader.hpp): a bad file is refused with a
// ConfigError whose message starts with the file's name and, for anything
// found while parsing, its line ("SOURCE:LINE: ..."); no other exception
// escapes (a yaml-cpp exception, std::out_of_range, std::bad_alloc ... would be
// a bug). Harness code: allocates, throws.
#pragma once

#include <cstddef>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include "coopnav/common/yaml_reader.hpp"
#include "fuzz_support.hpp"

namespace coopnav::fuzz {

// Checks one ConfigError message against `source` and the text's line count.
inline void check_refusal(const std::string& message, const std::string& source, std::string_view text) {
  FUZZ_CHECK(message.rfind(source + ":", 0) == 0, "a refusal that does not name the file: " + message);
  const std::string_view rest = std::string_view(message).substr(source.size() + 1);
  if (!rest.empty() && rest[0] >= '0' && rest[0] <= '9') {
    std::size_t line = 0, i = 0;
    while (i < rest.size() && i < 9 && rest[i] >= '0' && rest[i] <= '9')
      line = line * 10 + static_cast<std::size_t>(rest[i++] - '0');
    std::size_t lines = 1;
    for (char c : text) lines += (c == '\n' || c == '\r') ? 1 : 0;
    FUZZ_CHECK(line >= 1 && line <= lines + 1,
               "line " + std::to_string(line) + " of a text of " + std::to_string(lines) + " lines: " + message);
    FUZZ_CHECK(i < rest.size() && rest[i] == ':', "no ':' after the line number: " + message);
  } else {
    FUZZ_CHECK(rest.rfind(" ", 0) == 0, "neither 'SOURCE:LINE:' nor 'SOURCE: ': " + message);
  }
  FUZZ_CHECK(message.size() < 4096, "a refusal of " + std::to_string(message.size()) + " characters");
}

// Runs `parse`; returns true when it accepted the text. A refusal must be a
// ConfigError that check_refusal accepts; anything else is a crash.
template <typename Parse>
bool accepted_or_refused(const std::string& text, const std::string& source, Parse&& parse) {
  try {
    parse();
    return true;
  } catch (const ConfigError& e) {
    check_refusal(e.what(), source, text);
    return false;
  } catch (const std::exception& e) {
    invariant_failed(__FILE__, __LINE__, "only ConfigError refuses a file",
                     std::string(typeid(e).name()) + ": " + e.what());
  }
}

}  // namespace coopnav::fuzz
