// coopnav/telemetry/mcap_writer.hpp — an MCAP file writer (mcap.dev, format
// major version 0, profile ""): schemas and channels in the data section,
// messages in zstd-compressed chunks each followed by its message indexes,
// then the summary section (schemas, channels, statistics, chunk indexes), the
// summary offset section and the footer with the summary's CRC-32. Readers
// (@mcap/core, the `mcap` CLI, Foxglove) need the indexes and the summary to
// seek; tests/interop/test_mcap_interop.cpp has @mcap/core judge the files.
//
// What a crash leaves: a chunk is written whole (chunk record, then its
// message indexes) and handed to the kernel (fflush) when it closes, so a
// process killed with SIGKILL leaves the magic, the header, every schema and
// channel and every closed chunk. A streaming reader (@mcap/core's
// McapStreamReader) reads those up to the last complete record; lost are the
// messages of the open chunk (at most Options::chunk_bytes of them) and the
// summary, so an indexed reader refuses the file. docs/telemetry.md says the same.
//
// NOT real-time code: allocates (the chunk buffers grow to about chunk_bytes
// once and are then reused), writes a file. Call it from one non-loop thread.
// Cost: write() O(size of the message) amortised, plus a compression of
// O(chunk_bytes) when a chunk closes; memory about 2 x chunk_bytes + 16 bytes
// per message of the open chunk + 60 bytes per closed chunk (its index).
// Errors: the constructor throws std::runtime_error naming the file; after
// that a failed write (a full disk) puts the writer in the failed state: ok()
// is false, error() says why, and every later call does nothing.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace coopnav::telemetry {

class McapWriter {
 public:
  struct Options {
    std::size_t chunk_bytes = 1 << 20;  // a chunk closes once its messages reach this size
    int zstd_level = 3;                 // 1 (fast) .. 19
    std::string library = "coopnav";    // the header's library field
  };

  McapWriter(const std::string& path, const Options& options);
  explicit McapWriter(const std::string& path) : McapWriter(path, Options{}) {}
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;
  ~McapWriter();  // finish() when not yet called; errors are then only kept in error()

  // A schema (e.g. name "foxglove.PoseInFrame", encoding "jsonschema") and a
  // channel on it (message_encoding "json"). Ids count from 1 (schemas) and 0
  // (channels); 0 when the writer has failed or finished.
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata = {});

  // One message; times in nanoseconds (any epoch, the same for every message).
  // False when the writer has failed or finished, or the channel is unknown.
  bool write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::uint8_t> data);
  bool write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data) {
    return write(channel_id, log_time_ns, log_time_ns,
                 std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()));
  }

  // Closes the open chunk, writes the summary and the footer, closes the
  // file. Idempotent. False when anything failed (error() says what).
  bool finish();

  bool ok() const noexcept { return error_.empty(); }
  const std::string& error() const noexcept { return error_; }
  std::uint64_t messages() const noexcept { return message_count_; }
  std::uint32_t chunks() const noexcept { return static_cast<std::uint32_t>(chunk_indexes_.size()); }
  std::uint64_t bytes_written() const noexcept { return offset_; }
  std::uint64_t channel_messages(std::uint16_t channel_id) const;

 private:
  struct Schema {
    std::uint16_t id;
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t id, schema_id;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
  };
  struct ChunkIndex {
    std::uint64_t start_ns, end_ns, offset, length;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length, compressed_size, uncompressed_size;
  };

  void put(const std::vector<std::uint8_t>& bytes, bool data_section);
  void fail(const std::string& what);
  void close_chunk();

  std::string path_;
  Options options_;
  std::FILE* file_ = nullptr;
  std::string error_;
  bool finished_ = false;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;  // CRC-32 of the file from its first byte to the data end record

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0, first_ns_ = 0, last_ns_ = 0;

  // The open chunk: its uncompressed records and, per channel, (log time, offset) entries.
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::vector<std::uint8_t> compressed_;
  std::vector<ChunkIndex> chunk_indexes_;
};

}  // namespace coopnav::telemetry
