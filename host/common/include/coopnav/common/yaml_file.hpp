// coopnav/common/yaml_file.hpp — the one way this project reads a YAML file
// (host configurations, scenarios, camera set-ups): bounded in size, one
// document, no key given twice in any mapping, every error naming the file
// and line. The typed reads of the keys are YamlReader's (yaml_reader.hpp).
//
// Start-up code: allocates, throws ConfigError; never call it from the
// real-time loop. read_yaml_file reads at most kMaxYamlFileBytes + 1 bytes
// from whatever the path is (a file, a pipe, /dev/zero); parse_yaml_document
// is O(n log n) in the number of keys.
#pragma once

#include <cstddef>
#include <string>

#include <yaml-cpp/yaml.h>

#include "coopnav/common/yaml_reader.hpp"

namespace coopnav {

// A configuration or scenario is a few kilobytes; anything over this is a mistake.
inline constexpr std::size_t kMaxYamlFileBytes = 1 << 20;

// The text of `path`. ConfigError "PATH: cannot read: REASON" when it cannot be
// opened or read, is a folder, or is longer than kMaxYamlFileBytes.
std::string read_yaml_file(const std::string& path);

// Parses `text` (named `source` in errors) as one YAML document. ConfigError
// "SOURCE:LINE: ..." for a syntax error, a second document, or a key given
// twice in one mapping (anywhere in the tree). An empty text gives a null node.
YAML::Node parse_yaml_document(const std::string& text, const std::string& source);

}  // namespace coopnav
