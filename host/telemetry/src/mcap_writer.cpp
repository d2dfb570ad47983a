// MCAP file writer; see mcap_writer.hpp. Field order and widths are those of
// the MCAP specification's records (all integers little endian; a string is a
// uint32 length and its bytes; a map is a uint32 byte length and its pairs).
#include "coopnav/telemetry/mcap_writer.hpp"

#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "coopnav/shared/crc32.hpp"

namespace coopnav::telemetry {

namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Little-endian record content.
class Bytes {
 public:
  Bytes& u8(std::uint8_t v) {
    b_.push_back(v);
    return *this;
  }
  Bytes& u16(std::uint16_t v) { return le(v, 2); }
  Bytes& u32(std::uint32_t v) { return le(v, 4); }
  Bytes& u64(std::uint64_t v) { return le(v, 8); }
  Bytes& raw(const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    b_.insert(b_.end(), p, p + n);
    return *this;
  }
  Bytes& str(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    return raw(s.data(), s.size());
  }
  Bytes& string_map(const std::map<std::string, std::string>& m) {
    Bytes pairs;
    for (const auto& [k, v] : m) pairs.str(k).str(v);
    u32(static_cast<std::uint32_t>(pairs.size()));
    return raw(pairs.data(), pairs.size());
  }
  Bytes& id_offset_map(const std::map<std::uint16_t, std::uint64_t>& m) {
    u32(static_cast<std::uint32_t>(m.size() * 10));
    for (const auto& [k, v] : m) u16(k).u64(v);
    return *this;
  }
  const std::uint8_t* data() const noexcept { return b_.data(); }
  std::size_t size() const noexcept { return b_.size(); }

  // <opcode><uint64 content length><content>
  static std::vector<std::uint8_t> record(std::uint8_t opcode, const Bytes& content) {
    Bytes r;
    r.u8(opcode).u64(content.size()).raw(content.data(), content.size());
    return std::move(r.b_);
  }

 private:
  Bytes& le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    return *this;
  }
  std::vector<std::uint8_t> b_;
};

void append(std::vector<std::uint8_t>& to, const std::vector<std::uint8_t>& bytes) {
  to.insert(to.end(), bytes.begin(), bytes.end());
}

}  // namespace

McapWriter::McapWriter(const std::string& path, const Options& options) : path_(path), options_(options) {
  if (options_.chunk_bytes == 0) throw std::runtime_error(path + ": the MCAP chunk size must be positive");
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  std::vector<std::uint8_t> start(std::begin(kMagic), std::end(kMagic));
  append(start, Bytes::record(kHeader, Bytes().str("").str(options_.library)));
  put(start, true);
  if (!ok()) {
    const std::string why = error_;
    std::fclose(file_);
    file_ = nullptr;
    throw std::runtime_error(why);
  }
}

McapWriter::~McapWriter() {
  if (!finished_) finish();
  if (file_ != nullptr) std::fclose(file_);
}

void McapWriter::fail(const std::string& what) {
  if (error_.empty()) error_ = path_ + ": " + what;
}

void McapWriter::put(const std::vector<std::uint8_t>& bytes, bool data_section) {
  if (!ok() || file_ == nullptr) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    fail(std::string("write failed: ") + std::strerror(errno));
    return;
  }
  if (data_section) data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding, std::string_view data) {
  if (!ok() || finished_ || schemas_.size() >= 0xFFFF) return 0;
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_.push_back({id, std::string(name), std::string(encoding), std::string(data)});
  Bytes c;
  c.u16(id).str(name).str(encoding).u32(static_cast<std::uint32_t>(data.size())).raw(data.data(), data.size());
  put(Bytes::record(kSchema, c), true);
  return ok() ? id : 0;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (!ok() || finished_ || channels_.size() >= 0xFFFF || schema_id > schemas_.size()) return 0;
  const auto id = static_cast<std::uint16_t>(channels_.size());
  channels_.push_back({id, schema_id, std::string(topic), std::string(message_encoding), metadata});
  channel_counts_[id] = 0;
  Bytes c;
  c.u16(id).u16(schema_id).str(topic).str(message_encoding).string_map(metadata);
  put(Bytes::record(kChannel, c), true);
  return ok() ? id : 0;
}

bool McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                       std::span<const std::uint8_t> data) {
  if (!ok() || finished_ || channel_id >= channels_.size()) return false;
  if (chunk_.empty()) chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  Bytes c;
  c.u16(channel_id).u32(static_cast<std::uint32_t>(channel_counts_[channel_id] + 1)).u64(log_time_ns);
  c.u64(publish_time_ns).raw(data.data(), data.size());
  append(chunk_, Bytes::record(kMessage, c));
  first_ns_ = message_count_ == 0 ? log_time_ns : std::min(first_ns_, log_time_ns);
  last_ns_ = message_count_ == 0 ? log_time_ns : std::max(last_ns_, log_time_ns);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_bytes) close_chunk();
  return ok();
}

void McapWriter::close_chunk() {
  if (chunk_.empty() || !ok()) return;
  compressed_.resize(ZSTD_compressBound(chunk_.size()));
  const std::size_t n = ZSTD_compress(compressed_.data(), compressed_.size(), chunk_.data(), chunk_.size(),
                                      std::clamp(options_.zstd_level, 1, ZSTD_maxCLevel()));
  if (ZSTD_isError(n) != 0) {
    fail(std::string("zstd: ") + ZSTD_getErrorName(n));
    return;
  }
  ChunkIndex index{};
  index.start_ns = chunk_start_ns_;
  index.end_ns = chunk_end_ns_;
  index.offset = offset_;
  index.compressed_size = n;
  index.uncompressed_size = chunk_.size();
  Bytes c;
  c.u64(chunk_start_ns_).u64(chunk_end_ns_).u64(chunk_.size()).u32(crc32(chunk_.data(), chunk_.size()));
  c.str("zstd").u64(n).raw(compressed_.data(), n);
  const std::vector<std::uint8_t> chunk_record = Bytes::record(kChunk, c);
  index.length = chunk_record.size();
  std::vector<std::uint8_t> indexes;
  for (const auto& [channel, entries] : chunk_index_) {
    index.message_index_offsets[channel] = offset_ + chunk_record.size() + indexes.size();
    Bytes m;
    m.u16(channel).u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, at] : entries) m.u64(t).u64(at);
    append(indexes, Bytes::record(kMessageIndex, m));
  }
  index.message_index_length = indexes.size();
  put(chunk_record, true);
  put(indexes, true);
  if (ok() && std::fflush(file_) != 0) fail(std::string("write failed: ") + std::strerror(errno));
  if (!ok()) return;
  chunk_indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
}

bool McapWriter::finish() {
  if (finished_) return ok();
  close_chunk();
  finished_ = true;
  if (!ok()) return false;
  put(Bytes::record(kDataEnd, Bytes().u32(data_crc_)), false);
  const std::uint64_t summary_start = offset_;

  // The summary section, group by group, and where each group starts.
  std::vector<std::uint8_t> summary;
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](std::uint8_t opcode, auto&& emit) {
    const std::size_t begin = summary.size();
    emit();
    if (summary.size() > begin) groups.push_back({opcode, summary_start + begin, summary.size() - begin});
  };
  group(kSchema, [&] {
    for (const Schema& s : schemas_) {
      Bytes c;
      c.u16(s.id).str(s.name).str(s.encoding).u32(static_cast<std::uint32_t>(s.data.size()));
      c.raw(s.data.data(), s.data.size());
      append(summary, Bytes::record(kSchema, c));
    }
  });
  group(kChannel, [&] {
    for (const Channel& ch : channels_) {
      Bytes c;
      c.u16(ch.id).u16(ch.schema_id).str(ch.topic).str(ch.encoding).string_map(ch.metadata);
      append(summary, Bytes::record(kChannel, c));
    }
  });
  group(kStatistics, [&] {
    Bytes c;
    c.u64(message_count_).u16(static_cast<std::uint16_t>(schemas_.size()));
    c.u32(static_cast<std::uint32_t>(channels_.size())).u32(0).u32(0);
    c.u32(static_cast<std::uint32_t>(chunk_indexes_.size())).u64(first_ns_).u64(last_ns_);
    c.id_offset_map(channel_counts_);
    append(summary, Bytes::record(kStatistics, c));
  });
  group(kChunkIndex, [&] {
    for (const ChunkIndex& ci : chunk_indexes_) {
      Bytes c;
      c.u64(ci.start_ns).u64(ci.end_ns).u64(ci.offset).u64(ci.length).id_offset_map(ci.message_index_offsets);
      c.u64(ci.message_index_length).str("zstd").u64(ci.compressed_size).u64(ci.uncompressed_size);
      append(summary, Bytes::record(kChunkIndex, c));
    }
  });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    append(summary, Bytes::record(kSummaryOffset, Bytes().u8(g.opcode).u64(g.start).u64(g.length)));
  }
  // The footer; its CRC covers the summary, the summary offsets and the
  // footer's own fields before the CRC.
  std::vector<std::uint8_t> footer =
      Bytes::record(kFooter, Bytes().u64(summary_start).u64(summary_offset_start).u32(0));
  const std::uint32_t crc = crc32(footer.data(), footer.size() - 4, crc32(summary.data(), summary.size()));
  for (int i = 0; i < 4; ++i)
    footer[footer.size() - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  append(summary, footer);
  summary.insert(summary.end(), std::begin(kMagic), std::end(kMagic));
  put(summary, false);
  if (file_ != nullptr) {
    if (std::fclose(file_) != 0) fail(std::string("close failed: ") + std::strerror(errno));
    file_ = nullptr;
  }
  return ok();
}

std::uint64_t McapWriter::channel_messages(std::uint16_t channel_id) const {
  const auto it = channel_counts_.find(channel_id);
  return it == channel_counts_.end() ? 0 : it->second;
}

}  // namespace coopnav::telemetry
