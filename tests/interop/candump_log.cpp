#include "candump_log.hpp"

#include <cstdio>
#include <sstream>

namespace coopnav::interop {

std::string candump_line(const CanFrame& frame, std::uint64_t timestamp_us, const std::string& interface) {
  char head[64];
  std::snprintf(head, sizeof head, "(%010llu.%06llu) ", static_cast<unsigned long long>(timestamp_us / 1000000u),
                static_cast<unsigned long long>(timestamp_us % 1000000u));
  char id[16];
  if (frame.is_extended()) {
    std::snprintf(id, sizeof id, "%08X#", static_cast<unsigned>(frame.id));
  } else {
    std::snprintf(id, sizeof id, "%03X#", static_cast<unsigned>(frame.id));
  }
  std::string line = std::string(head) + interface + " " + id;
  for (unsigned i = 0; i < frame.dlc && i < CanFrame::kMaxDlc; ++i) {
    char byte[4];
    std::snprintf(byte, sizeof byte, "%02X", static_cast<unsigned>(frame.data[i]));
    line += byte;
  }
  return line;
}

std::optional<CanFrame> parse_log2long_line(const std::string& line) {
  std::istringstream in(line);
  std::string timestamp;
  std::string interface;
  std::string id_text;
  std::string dlc_text;
  if (!(in >> timestamp >> interface >> id_text >> dlc_text)) return std::nullopt;
  if (dlc_text.size() < 3 || dlc_text.front() != '[' || dlc_text.back() != ']') return std::nullopt;
  CanFrame frame{};
  frame.id = static_cast<std::uint32_t>(std::stoul(id_text, nullptr, 16));
  if (id_text.size() == 8) frame.flags = CanFrame::kFlagExtended;
  const unsigned long dlc = std::stoul(dlc_text.substr(1, dlc_text.size() - 2));
  if (dlc > CanFrame::kMaxDlc) return std::nullopt;
  frame.dlc = static_cast<std::uint8_t>(dlc);
  for (unsigned i = 0; i < frame.dlc; ++i) {
    std::string byte;
    if (!(in >> byte) || byte.size() != 2) return std::nullopt;
    frame.data[i] = static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16));
  }
  return frame;
}

}  // namespace coopnav::interop
