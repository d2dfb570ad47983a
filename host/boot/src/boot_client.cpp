// The host side of the bootloader protocol; see boot_client.hpp.
#include "coopnav/boot/boot_client.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "coopnav/protocol.hpp"
#include "coopnav/shared/crc32.hpp"

namespace coopnav::boot {
namespace {

using Clock = std::chrono::steady_clock;
using proto::BootOpcode;
using proto::BootStatus;

constexpr std::uint8_t op(BootOpcode code) noexcept { return static_cast<std::uint8_t>(code); }
constexpr std::uint8_t st(BootStatus code) noexcept { return static_cast<std::uint8_t>(code); }

std::uint64_t remaining_ns(Clock::time_point deadline) {
  const auto left = deadline - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Identity frames fill one record per node.
bool absorb_identity(const CanFrame& frame, std::map<std::uint8_t, NodeIdentity>& nodes) {
  std::uint8_t node = 0;
  proto::BootIdentity identity;
  if (decode(frame, identity, node) == proto::DecodeStatus::kOk) {
    NodeIdentity& n = nodes[node];
    n.node = node;
    n.board_type = static_cast<std::uint8_t>(identity.board_type);
    n.in_bootloader = identity.mode == proto::BootMode::kBootloader;
    n.app_valid = identity.app_valid != 0;
    n.session_open = identity.session_open != 0;
    n.config_state = static_cast<std::uint8_t>(identity.config_state);
    n.error_flags = identity.error_flags;
    n.firmware_major = identity.firmware_major;
    n.firmware_minor = identity.firmware_minor;
    n.bootloader_version = identity.bootloader_version;
    n.app_length = identity.app_length;
    return true;
  }
  proto::BootIdentityExt ext;
  if (decode(frame, ext, node) == proto::DecodeStatus::kOk) {
    NodeIdentity& n = nodes[node];
    n.node = node;
    n.git_hash = ext.git_hash;
    n.uptime_s = static_cast<double>(ext.uptime_ms) * 1e-3;
    n.has_ext = true;
    return true;
  }
  return false;
}

}  // namespace

const char* status_name(std::uint8_t status) noexcept {
  const auto s = static_cast<BootStatus>(status);
  return is_valid(s) ? proto::to_string(s) : "?";
}

BootClient::BootClient(CanPort& port, std::uint16_t session) : port_(port), session_(session == 0 ? 1 : session) {
  // Only what the boards answer on the bootloader protocol: responses (0x6C*),
  // identities (0x6D*, 0x6E*), read-back data (0x6F*).
  const CanFilter filters[] = {{0x6C0u, 0x7C0u}};
  port_.set_filters(filters, 1);
}

void BootClient::send(const CanFrame& frame) {
  const int copies = send_copies ? send_copies(frame) : 1;
  for (int copy = 0; copy < copies; ++copy) send_one(frame);
}

void BootClient::send_one(const CanFrame& frame) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    const CanStatus status = port_.send(frame, 20'000'000);
    if (status == CanStatus::kOk) return;
    if (status != CanStatus::kQueueFull && status != CanStatus::kTimeout) {
      throw std::runtime_error("CAN send failed (status " + std::to_string(static_cast<int>(status)) + ")");
    }
  }
  throw std::runtime_error("CAN send: the transmit queue stayed full for 1 s");
}

bool BootClient::receive(CanFrame& frame, Clock::time_point deadline) {
  for (;;) {
    const CanStatus status = port_.receive(frame, remaining_ns(deadline));
    if (status == CanStatus::kOk) {
      if (!frame.is_error()) return true;
      continue;
    }
    if (Clock::now() >= deadline) return false;
  }
}

std::vector<NodeIdentity> BootClient::discover(std::chrono::milliseconds window, bool hold) {
  std::map<std::uint8_t, NodeIdentity> nodes;
  proto::BootDiscover discover;
  discover.hold = hold ? 1 : 0;
  CanFrame request;
  encode(discover, request);
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline = start + window;
  const Clock::time_point second = start + window / 3;  // the second request, for a frame lost on a busy bus
  bool sent_second = false;
  send(request);
  CanFrame frame;
  while (Clock::now() < deadline) {
    const Clock::time_point until = sent_second ? deadline : std::min(deadline, second);
    if (receive(frame, until)) absorb_identity(frame, nodes);
    if (!sent_second && Clock::now() >= second) {
      send(request);
      sent_second = true;
    }
  }
  std::vector<NodeIdentity> out;
  for (const auto& [node, identity] : nodes) out.push_back(identity);
  return out;
}

std::optional<NodeIdentity> BootClient::identify(std::uint8_t node, std::chrono::milliseconds timeout) {
  std::map<std::uint8_t, NodeIdentity> nodes;
  proto::BootCommand cmd;
  cmd.opcode = BootOpcode::kIdentify;
  cmd.session = session_;
  CanFrame request;
  if (encode(cmd, node, request) != proto::EncodeStatus::kOk) throw std::runtime_error("no BOOT_CMD for that node");
  for (int attempt = 0; attempt < 3; ++attempt) {
    send(request);
    const Clock::time_point deadline = Clock::now() + timeout / 3;
    CanFrame frame;
    while (receive(frame, deadline)) {
      absorb_identity(frame, nodes);
      const auto it = nodes.find(node);
      if (it != nodes.end() && it->second.has_ext && it->second.bootloader_version != 0) return it->second;
    }
  }
  const auto it = nodes.find(node);
  if (it != nodes.end()) return it->second;
  return std::nullopt;
}

std::optional<Response> BootClient::wait_response(std::uint8_t node, std::uint8_t opcode, Clock::time_point deadline) {
  CanFrame frame;
  while (receive(frame, deadline)) {
    proto::BootResponse response;
    std::uint8_t from = 0;
    if (decode(frame, response, from) != proto::DecodeStatus::kOk || from != node) continue;
    if (static_cast<std::uint8_t>(response.opcode) != opcode) continue;
    return Response{opcode, static_cast<std::uint8_t>(response.status), response.param, response.value};
  }
  return std::nullopt;
}

std::optional<Response> BootClient::command(std::uint8_t node, std::uint8_t opcode, std::uint8_t param,
                                            std::uint32_t value, std::chrono::milliseconds timeout, int attempts) {
  proto::BootCommand cmd;
  cmd.opcode = static_cast<BootOpcode>(opcode);
  cmd.session = session_;
  cmd.param = param;
  cmd.value = value;
  CanFrame request;
  if (encode(cmd, node, request) != proto::EncodeStatus::kOk) {
    throw std::runtime_error("node " + std::to_string(node) + " has no BOOT_CMD id (nodes 1 to 3)");
  }
  for (int attempt = 0; attempt < attempts; ++attempt) {
    send(request);
    if (auto response = wait_response(node, opcode, Clock::now() + timeout)) return response;
  }
  return std::nullopt;
}

void BootClient::enter_bootloader(std::uint8_t node) {
  const auto entered = command(node, op(BootOpcode::kEnterBootloader), 0, 0, timeouts.response, 4);
  if (!entered || entered->status != st(BootStatus::kOk)) {
    throw std::runtime_error("node " + std::to_string(node) + " did not accept ENTER_BOOTLOADER");
  }
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < deadline) {
    if (const auto identity = identify(node, std::chrono::milliseconds(600)); identity && identity->in_bootloader)
      return;
  }
  throw std::runtime_error("node " + std::to_string(node) + " did not come back in its bootloader within 10 s");
}

void BootClient::send_block(std::uint8_t node, const AppImage& image, std::uint32_t block) {
  const std::uint32_t offset = block * kBlockSize;
  const std::uint32_t length =
      std::min<std::uint32_t>(kBlockSize, static_cast<std::uint32_t>(image.bytes.size()) - offset);
  const std::uint32_t frames = (length + kBytesPerFrame - 1) / kBytesPerFrame;
  for (std::uint32_t i = 0; i < frames; ++i) {
    std::uint8_t bytes[kBytesPerFrame];
    for (std::uint32_t k = 0; k < kBytesPerFrame; ++k) {
      const std::uint32_t at = i * kBytesPerFrame + k;
      bytes[k] = at < length ? image.bytes[offset + at] : 0;
    }
    proto::BootData data;
    data.sequence = static_cast<std::uint8_t>(i);
    boot::set_frame_bytes(data, bytes);
    CanFrame frame;
    encode(data, node, frame);
    send(frame);
  }
  proto::BootBlock close;
  close.block = static_cast<std::uint16_t>(block);
  close.length = static_cast<std::uint8_t>(length);
  close.session_low = static_cast<std::uint8_t>(session_ & 0xFFu);
  close.crc = crc32(image.bytes.data() + offset, length);
  CanFrame frame;
  encode(close, node, frame);
  send(frame);
}

FlashStats BootClient::flash(std::uint8_t node, const AppImage& image, bool boot, const Progress& progress,
                             int block_attempts) {
  using std::chrono::milliseconds;
  const Clock::time_point start = Clock::now();
  FlashStats stats;
  const std::string who = "node " + std::to_string(node);
  auto identity = identify(node, milliseconds(900));
  if (!identity) throw std::runtime_error(who + " does not answer");
  if (!identity->in_bootloader) {
    enter_bootloader(node);
  }
  const auto size = static_cast<std::uint32_t>(image.bytes.size());
  const auto opened = command(node, op(BootOpcode::kOpen), image.identity.board_type, size, timeouts.response);
  if (!opened) throw std::runtime_error(who + ": no answer to OPEN");
  if (opened->status == st(BootStatus::kBusy)) {
    throw std::runtime_error(who + " is busy: another host holds a session on it (token " +
                             std::to_string(opened->value) + ")");
  }
  if (opened->status != st(BootStatus::kOk)) {
    throw std::runtime_error(who + " refused OPEN: " + status_name(opened->status));
  }
  const Clock::time_point erase_start = Clock::now();
  const auto erased = command(node, op(BootOpcode::kErase), 0, 0, timeouts.erase, 1);
  if (!erased || erased->status != st(BootStatus::kOk)) {
    throw std::runtime_error(who + ": erase failed: " + (erased ? status_name(erased->status) : "no answer"));
  }
  stats.erase_s = seconds_since(erase_start);
  const Clock::time_point transfer_start = Clock::now();
  const std::uint32_t blocks = (size + kBlockSize - 1) / kBlockSize;
  for (std::uint32_t block = 0; block < blocks; ++block) {
    bool written = false;
    std::string last = "no answer";
    for (int attempt = 0; attempt < block_attempts && !written; ++attempt) {
      if (attempt > 0) ++stats.block_retries;
      send_block(node, image, block);
      stats.data_frames +=
          (std::min<std::uint32_t>(kBlockSize, size - block * kBlockSize) + kBytesPerFrame - 1) / kBytesPerFrame;
      const Clock::time_point deadline = Clock::now() + timeouts.block;
      while (auto response = wait_response(node, op(BootOpcode::kWriteBlock), deadline)) {
        if (response->param != block) continue;  // a late answer to an earlier try
        if (response->status == st(BootStatus::kOk)) {
          written = true;
        } else {
          last = status_name(response->status);
          if (response->status == st(BootStatus::kBusy) || response->status == st(BootStatus::kNoSession) ||
              response->status == st(BootStatus::kFlashError)) {
            throw std::runtime_error(who + ": block " + std::to_string(block) + " refused: " + last);
          }
        }
        break;
      }
    }
    if (!written) {
      throw std::runtime_error(who + ": block " + std::to_string(block) + " failed " + std::to_string(block_attempts) +
                               " times (last: " + last + ")");
    }
    ++stats.blocks;
    if (progress) progress(std::min(size, (block + 1) * kBlockSize), size);
  }
  stats.transfer_s = seconds_since(transfer_start);
  const std::uint32_t crc = crc32(image.bytes.data(), image.bytes.size());
  const auto verified = command(node, op(BootOpcode::kVerify), 0, crc, milliseconds(3000));
  if (!verified || verified->status != st(BootStatus::kOk)) {
    throw std::runtime_error(who + ": verify failed: " + (verified ? status_name(verified->status) : "no answer"));
  }
  if (boot) {
    const auto booted = command(node, op(BootOpcode::kBoot), 0, 0, timeouts.response);
    if (!booted || booted->status != st(BootStatus::kOk)) {
      throw std::runtime_error(who + ": boot refused: " + (booted ? status_name(booted->status) : "no answer"));
    }
  } else {
    command(node, op(BootOpcode::kClose), 0, 0, milliseconds(300));
  }
  stats.total_s = seconds_since(start);
  return stats;
}

std::vector<std::uint8_t> BootClient::read_block(std::uint8_t node, std::uint32_t block) {
  proto::BootCommand cmd;
  cmd.opcode = BootOpcode::kReadBlock;
  cmd.session = session_;
  cmd.value = block;
  CanFrame request;
  encode(cmd, node, request);
  send(request);
  std::vector<std::uint8_t> bytes;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(1500);
  CanFrame frame;
  std::uint32_t expected = 0;
  while (receive(frame, deadline)) {
    std::uint8_t from = 0;
    proto::BootReadData data;
    if (decode(frame, data, from) == proto::DecodeStatus::kOk && from == node) {
      if (data.sequence != expected) throw std::runtime_error("read back: frame " + std::to_string(expected) + " lost");
      ++expected;
      std::uint8_t b[kBytesPerFrame];
      boot::get_frame_bytes(data, b);
      bytes.insert(bytes.end(), b, b + kBytesPerFrame);
      continue;
    }
    proto::BootResponse response;
    if (decode(frame, response, from) == proto::DecodeStatus::kOk && from == node &&
        response.opcode == BootOpcode::kReadBlock) {
      if (response.status != BootStatus::kOk) {
        throw std::runtime_error(std::string("read back refused: ") + proto::to_string(response.status));
      }
      // The CRC in the answer covers the block's real length.
      for (std::size_t length = bytes.size(); length + kBytesPerFrame > bytes.size() && length > 0; --length) {
        if (crc32(bytes.data(), length) == response.value) {
          bytes.resize(length);
          return bytes;
        }
      }
      throw std::runtime_error("read back: CRC mismatch");
    }
  }
  throw std::runtime_error("read back: no answer");
}

}  // namespace coopnav::boot
