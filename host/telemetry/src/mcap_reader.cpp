// Reads what McapWriter writes; see mcap_reader.hpp.
#include "coopnav/telemetry/mcap_reader.hpp"

#include <zstd.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string_view>

#include "coopnav/shared/crc32.hpp"

namespace coopnav::telemetry {

namespace {

constexpr std::string_view kMagic("\x89MCAP0\r\n", 8);
enum : std::uint8_t { kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06 };

// Little-endian fields of one record's content; any read past its end marks it bad.
class Fields {
 public:
  Fields(const std::uint8_t* p, std::size_t n) : p_(p), n_(n) {}
  bool ok() const noexcept { return ok_; }
  std::uint64_t uint(int bytes) {
    if (!take(static_cast<std::size_t>(bytes))) return 0;
    std::uint64_t v = 0;
    for (int k = 0; k < bytes; ++k)
      v |= std::uint64_t{p_[i_ - static_cast<std::size_t>(bytes) + static_cast<std::size_t>(k)]} << (8 * k);
    return v;
  }
  std::string str() { return raw(uint(4)); }
  std::string raw(std::uint64_t n) {
    if (!take(n)) return {};
    return std::string(reinterpret_cast<const char*>(p_ + i_ - n), n);
  }
  std::string rest() { return raw(n_ - i_); }
  const std::uint8_t* here() const noexcept { return p_ + i_; }
  bool skip(std::uint64_t n) { return take(n); }

 private:
  bool take(std::uint64_t n) {
    if (!ok_ || n > n_ - i_) {
      ok_ = false;
      return false;
    }
    i_ += n;
    return true;
  }
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t i_ = 0;
  bool ok_ = true;
};

struct Reader {
  McapContents& out;
  std::map<std::uint16_t, McapChannelInfo> schemas;  // schema id -> name, encoding, data (in a McapChannelInfo)
  std::map<std::uint16_t, std::size_t> channel_index;

  // One record's content; false when it is malformed.
  bool record(std::uint8_t op, const std::uint8_t* p, std::size_t n) {
    Fields f(p, n);
    switch (op) {
      case kHeader: {
        f.str();  // profile
        out.library = f.str();
        return f.ok();
      }
      case kSchema: {
        const auto id = static_cast<std::uint16_t>(f.uint(2));
        McapChannelInfo s;
        s.schema_name = f.str();
        s.schema_encoding = f.str();
        s.schema = f.str();
        if (!f.ok()) return false;
        schemas[id] = s;
        return true;
      }
      case kChannel: {
        McapChannelInfo c;
        c.id = static_cast<std::uint16_t>(f.uint(2));
        const auto schema_id = static_cast<std::uint16_t>(f.uint(2));
        c.topic = f.str();
        c.message_encoding = f.str();
        if (!f.ok()) return false;
        if (const auto it = schemas.find(schema_id); it != schemas.end()) {
          c.schema_name = it->second.schema_name;
          c.schema_encoding = it->second.schema_encoding;
          c.schema = it->second.schema;
        }
        if (channel_index.count(c.id) == 0) {
          channel_index[c.id] = out.channels.size();
          out.channels.push_back(std::move(c));
        }
        return true;
      }
      case kMessage: {
        McapMessage m;
        m.channel_id = static_cast<std::uint16_t>(f.uint(2));
        f.uint(4);  // sequence
        m.log_time_ns = f.uint(8);
        f.uint(8);  // publish time
        m.data = f.rest();
        if (!f.ok()) return false;
        out.messages.push_back(std::move(m));
        return true;
      }
      case kChunk: return chunk(f);
      default: return true;  // indexes, statistics, summary records: not needed here
    }
  }

  bool chunk(Fields& f) {
    f.uint(8);
    f.uint(8);
    const std::uint64_t size = f.uint(8);
    const auto crc = static_cast<std::uint32_t>(f.uint(4));
    const std::string compression = f.str();
    const std::uint64_t n = f.uint(8);
    const std::uint8_t* data = f.here();
    if (!f.skip(n) || size > (std::uint64_t{1} << 32)) {
      out.stopped = "a malformed chunk";
      return false;
    }
    std::string plain;
    if (compression == "zstd") {
      plain.resize(size);
      const std::size_t got = ZSTD_decompress(plain.data(), plain.size(), data, n);
      if (ZSTD_isError(got) != 0 || got != size) {
        out.stopped = "a chunk that does not decompress";
        return false;
      }
    } else if (compression.empty()) {
      plain.assign(reinterpret_cast<const char*>(data), n);
    } else {
      out.stopped = "a chunk compressed with '" + compression + "'";
      return false;
    }
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(plain.data());
    if (crc != 0 && crc32(bytes, plain.size()) != crc) {
      out.stopped = "a chunk whose CRC does not match";
      return false;
    }
    std::size_t i = 0;
    while (i + 9 <= plain.size()) {
      Fields h(bytes + i, 9);
      const auto op = static_cast<std::uint8_t>(h.uint(1));
      const std::uint64_t len = h.uint(8);
      if (len > plain.size() - i - 9 || !record(op, bytes + i + 9, len)) {
        out.stopped = "a malformed record in a chunk";
        return false;
      }
      i += 9 + len;
    }
    return true;
  }
};

}  // namespace

const McapChannelInfo* McapContents::channel(std::uint16_t id) const noexcept {
  for (const McapChannelInfo& c : channels)
    if (c.id == id) return &c;
  return nullptr;
}

McapContents read_mcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.size() < kMagic.size() || std::string_view(file).substr(0, kMagic.size()) != kMagic)
    throw std::runtime_error(path + ": not an MCAP file (no magic)");
  McapContents out;
  Reader r{out, {}, {}};
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(file.data());
  std::size_t i = kMagic.size();
  for (;;) {
    if (i + 9 > file.size()) {
      out.stopped = "the file ends inside a record (cut short)";
      break;
    }
    Fields h(bytes + i, 9);
    const auto op = static_cast<std::uint8_t>(h.uint(1));
    const std::uint64_t len = h.uint(8);
    if (len > file.size() - i - 9) {
      out.stopped = "the file ends inside a record (cut short)";
      break;
    }
    if (!r.record(op, bytes + i + 9, len)) {
      if (out.stopped.empty()) out.stopped = "a malformed record";
      break;
    }
    i += 9 + len;
    if (op == kFooter) {
      out.complete = file.size() - i == kMagic.size() && std::string_view(file).substr(i) == kMagic;
      if (!out.complete) out.stopped = "no closing magic after the footer";
      break;
    }
  }
  return out;
}

}  // namespace coopnav::telemetry
