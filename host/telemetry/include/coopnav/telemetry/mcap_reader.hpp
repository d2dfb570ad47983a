// coopnav/telemetry/mcap_reader.hpp — reads back what McapWriter writes
// (mcap_writer.hpp): the data section's records in file order, the chunks
// decompressed (zstd, or none) with their CRC checked. For `coopnav replay`.
//
// A file cut short (a writer killed with SIGKILL) is read up to the last
// whole record outside a chunk and the last whole chunk: `complete` is false
// and `stopped` says where; what was read is kept. A chunk whose CRC or
// decompression fails ends the reading there (`stopped`).
//
// Memory: the whole file, and every message's data (one std::string each).
// O(file size). Not real-time code. Throws std::runtime_error naming the
// file when it cannot be opened or is not MCAP (no magic).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace coopnav::telemetry {

struct McapChannelInfo {
  std::uint16_t id = 0;
  std::string topic;
  std::string message_encoding;
  std::string schema_name;  // "" when the channel has no schema
  std::string schema_encoding;
  std::string schema;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint64_t log_time_ns = 0;
  std::string data;
};

struct McapContents {
  std::string library;                    // the header's
  std::vector<McapChannelInfo> channels;  // in the order they were written
  std::vector<McapMessage> messages;      // in file order
  bool complete = false;                  // the footer and the closing magic were read
  std::string stopped;                    // why the reading ended early ("" when complete)

  const McapChannelInfo* channel(std::uint16_t id) const noexcept;
};

McapContents read_mcap(const std::string& path);

}  // namespace coopnav::telemetry
