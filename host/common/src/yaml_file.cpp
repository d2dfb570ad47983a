#include "coopnav/common/yaml_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

namespace coopnav {

namespace {

// Every mapping of the tree, depth first: no key twice. The key is named by
// its path from the root ("robot.baseline_m", "mission.legs[1].turn_deg"), as
// the typed readers name keys. Iterative: a deeply nested document cannot
// overflow the stack here. Each collection is visited once: an alias (*a) is
// the anchored node itself (same position in the text), so a document of
// aliases of aliases (2^n paths through n lines) costs O(n), not O(2^n).
void check_unique_keys_everywhere(const YAML::Node& root, const std::string& source) {
  struct Pending {
    YAML::Node node;
    std::string path;
  };
  std::vector<Pending> pending{{root, ""}};
  std::set<int> visited;  // text positions of the collections checked
  while (!pending.empty()) {
    const Pending p = pending.back();
    pending.pop_back();
    if ((p.node.IsMap() || p.node.IsSequence()) && !visited.insert(p.node.Mark().pos).second) continue;
    if (p.node.IsMap()) {
      std::set<std::string> seen;
      for (const auto& kv : p.node) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("(a non-scalar key)");
        const std::string shown = YamlReader::shorten(key);
        const std::string path = p.path.empty() ? shown : p.path + "." + shown;
        if (!seen.insert(key).second) {
          int first_line = 0;  // the first occurrence, for the message
          for (const auto& other : p.node) {
            if (other.first.IsScalar() && other.first.Scalar() == key) {
              first_line = other.first.Mark().line + 1;
              break;
            }
          }
          throw ConfigError(source + ":" + std::to_string(kv.first.Mark().line + 1) + ": key '" + path +
                            "': given twice (first on line " + std::to_string(first_line) + ")");
        }
        pending.push_back({kv.second, path});
      }
    } else if (p.node.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : p.node) pending.push_back({item, p.path + "[" + std::to_string(i++) + "]"});
    }
  }
}

// yaml-cpp 0.7 (Debian 12) never returns from some malformed texts: a ','
// where a block node is expected (a line "," at the top level, after a
// sequence item or a flow mapping) makes its parser create nodes forever,
// taking all memory (found by tests/fuzz). This pass parses the text with a
// handler that only counts events and stops the parser after more events
// than the text can hold (a real document has well under one per byte);
// then the text is loaded for real. Throws YAML::ParserException at the
// event's mark.
class EventBudget final : public YAML::EventHandler {
 public:
  explicit EventBudget(std::size_t text_bytes) noexcept : budget_(4 * text_bytes + 16) {}
  void OnDocumentStart(const YAML::Mark& m) override { spend(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { spend(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { spend(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { spend(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    spend(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    spend(m);
  }
  void OnMapEnd() override {}

 private:
  void spend(const YAML::Mark& m) {
    if (budget_ == 0) throw YAML::ParserException(m, "the parser makes no progress here (a stray ','?)");
    --budget_;
  }
  std::size_t budget_;
};

void check_parser_progress(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  EventBudget budget(text.size());
  while (parser.HandleNextDocument(budget)) {
  }
}

// The line (1-based) of the last "---" marker at or before `line`: where the
// second document of a text begins.
int document_marker_line(const std::string& text, int line) {
  if (line < 1) line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;  // a null node has no mark
  int marker = line;
  int current = 1;
  std::size_t begin = 0;
  while (begin <= text.size() && current <= line) {
    if (text.compare(begin, 3, "---") == 0) marker = current;
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;
    begin = end + 1;
    ++current;
  }
  return marker;
}

}  // namespace

std::string read_yaml_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path + ": cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read: " + std::strerror(errno));
  std::string text(kMaxYamlFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(path + ": cannot read: " + std::strerror(errno));
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got > kMaxYamlFileBytes) {
    throw ConfigError(path + ": cannot read: larger than " + std::to_string(kMaxYamlFileBytes >> 10) +
                      " KiB (a configuration or scenario is a few KiB)");
  }
  text.resize(got);
  return text;
}

YAML::Node parse_yaml_document(const std::string& text, const std::string& source) {
  if (text.size() > kMaxYamlFileBytes) {
    throw ConfigError(source + ": larger than " + std::to_string(kMaxYamlFileBytes >> 10) + " KiB");
  }
  std::vector<YAML::Node> docs;
  try {
    check_parser_progress(text);
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (docs.empty()) return YAML::Node();
  if (docs.size() > 1) {
    const int marker = document_marker_line(text, docs[1].Mark().line + 1);
    throw ConfigError(source + ":" + std::to_string(marker) +
                      ": a second YAML document ('---'): the file must hold one");
  }
  check_unique_keys_everywhere(docs.front(), source);
  return docs.front();
}

}  // namespace coopnav
