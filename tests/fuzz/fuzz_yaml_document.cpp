// Fuzz target: the one YAML document reader of the project
// (host/common yaml_file.hpp: parse_yaml_document), under every host
// configuration, scenario and camera set-up, on arbitrary text.
//
// Invariants:
//  - accepted or refused with a ConfigError "SOURCE:LINE: ..." whose line lies
//    inside the text (fuzz_yaml.hpp); no other exception;
//  - an accepted document has no mapping that gives a key twice anywhere in
//    the tree (checked here again, independently, on the node tree);
//  - the same text gets the same verdict twice.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "coopnav/common/yaml_file.hpp"
#include "fuzz_yaml.hpp"

using namespace coopnav;

namespace {

// Each collection once (an alias is its anchored node: the same text position).
void check_unique(const YAML::Node& node, int depth, std::set<int>& visited) {
  if (depth > 200) return;  // deeper trees are checked by the parser alone
  if ((node.IsMap() || node.IsSequence()) && !visited.insert(node.Mark().pos).second) return;
  if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : node) {
      if (kv.first.IsScalar()) {
        FUZZ_CHECK(keys.insert(kv.first.Scalar()).second,
                   "an accepted document gives the key '" + kv.first.Scalar() + "' twice");
      }
      check_unique(kv.second, depth + 1, visited);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) check_unique(item, depth + 1, visited);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.yaml";
  YAML::Node root;
  const bool ok = fuzz::accepted_or_refused(text, source, [&] { root = parse_yaml_document(text, source); });
  std::set<int> visited;
  if (ok) check_unique(root, 0, visited);
  // The same text again: the same verdict.
  bool again = true;
  try {
    parse_yaml_document(text, source);
  } catch (const ConfigError&) {
    again = false;
  }
  FUZZ_CHECK(ok == again, "two parses of the same text differ");
  return 0;
}
