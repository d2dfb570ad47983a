// The bootloader's start-up decision and update protocol; see bootloader.hpp.
#include "coopnav/bootloader/bootloader.hpp"

#include <cstring>

#include "coopnav/protocol.hpp"
#include "coopnav/shared/crc32.hpp"

namespace coopnav::bootloader {
namespace {

using proto::BootOpcode;
using proto::BootStatus;

static_assert(static_cast<std::uint8_t>(proto::BootBoardType::kWheel) == boot::kBoardWheel);
static_assert(static_cast<std::uint8_t>(proto::BootBoardType::kPanTilt) == boot::kBoardPanTilt);

constexpr std::uint64_t kSendTimeoutNs = 20'000'000;  // a full TX queue: wait 20 ms per frame

constexpr std::uint8_t op(BootOpcode code) noexcept { return static_cast<std::uint8_t>(code); }
constexpr std::uint8_t st(BootStatus code) noexcept { return static_cast<std::uint8_t>(code); }

bool elapsed(std::uint32_t now_ms, std::uint32_t since_ms, std::uint32_t span_ms) noexcept {
  return static_cast<std::uint32_t>(now_ms - since_ms) >= span_ms;
}

}  // namespace

Bootloader::Bootloader(CanPort& can, Flash& flash, const BootloaderConfig& config) noexcept
    : can_(can), flash_(flash), config_(config) {}

void Bootloader::start(bool stay_requested, std::uint32_t now_ms) noexcept {
  start_ms_ = now_ms;
  app_ = check_application(flash_);
  stay_ = stay_requested || !app_.valid;
  action_ = BootAction::kStay;
  const CanFilter filters[] = {
      {proto::BootDiscover::kId, 0x7FFu},
      {proto::BootCommand::id_for_node(config_.node_id), 0x7FFu},
      {proto::BootData::id_for_node(config_.node_id), 0x7FFu},
      {proto::BootBlock::id_for_node(config_.node_id), 0x7FFu},
  };
  can_.set_filters(filters, sizeof(filters) / sizeof(filters[0]));
}

bool Bootloader::session_open(std::uint32_t now_ms) const noexcept {
  return session_ != 0 && !elapsed(now_ms, session_seen_ms_, config_.session_timeout_ms);
}

void Bootloader::poll(std::uint32_t now_ms) noexcept {
  CanFrame frame;
  for (std::size_t i = 0; i < kMaxFramesPerPoll; ++i) {
    if (can_.receive(frame, 0) != CanStatus::kOk) break;
    handle(frame, now_ms);
  }
  if (action_ == BootAction::kStay && !stay_ && app_.valid && elapsed(now_ms, start_ms_, config_.window_ms)) {
    action_ = BootAction::kBoot;
  }
}

void Bootloader::handle(const CanFrame& frame, std::uint32_t now_ms) noexcept {
  if (!frame.is_standard_data() || frame.is_remote() || frame.is_error()) return;
  ++frames_;
  if (frame.id == proto::BootDiscover::kId) {
    on_discover(frame, now_ms);
  } else if (frame.id == proto::BootCommand::id_for_node(config_.node_id)) {
    on_command(frame, now_ms);
  } else if (frame.id == proto::BootData::id_for_node(config_.node_id)) {
    on_data(frame, now_ms);
  } else if (frame.id == proto::BootBlock::id_for_node(config_.node_id)) {
    on_block(frame, now_ms);
  }
}

void Bootloader::on_discover(const CanFrame& frame, std::uint32_t now_ms) noexcept {
  proto::BootDiscover discover;
  if (decode(frame, discover) != proto::DecodeStatus::kOk) return;
  if (discover.hold != 0) stay_ = true;
  send_identity(now_ms);
}

void Bootloader::on_command(const CanFrame& frame, std::uint32_t now_ms) noexcept {
  proto::BootCommand cmd;
  std::uint8_t node = 0;
  if (decode(frame, cmd, node) != proto::DecodeStatus::kOk) return;
  stay_ = true;  // a host talks to this node: do not start the application under it
  const std::uint8_t code = op(cmd.opcode);
  const bool open = session_open(now_ms);
  const bool mine = open && cmd.session == session_;
  if (mine) session_seen_ms_ = now_ms;
  switch (cmd.opcode) {
    case BootOpcode::kIdentify: send_identity(now_ms); return;
    case BootOpcode::kEnterBootloader: respond(code, st(BootStatus::kOk), 0, 0); return;
    case BootOpcode::kOpen:
      if (open && !mine) return respond(code, st(BootStatus::kBusy), 0, session_);
      if (cmd.value == 0 || cmd.value > boot::kAppCapacity) {
        return respond(code, st(BootStatus::kBadLength), 0, boot::kAppCapacity);
      }
      if (cmd.param != 0 && cmd.param != config_.board_type) {
        return respond(code, st(BootStatus::kBadValue), config_.board_type, 0);
      }
      session_ = cmd.session;
      session_seen_ms_ = now_ms;
      image_length_ = cmd.value;
      erased_ = false;
      next_block_ = 0;
      reset_block();
      return respond(code, st(BootStatus::kOk), 0, boot::kBlockSize);
    default: break;
  }
  if (open && !mine) return respond(code, st(BootStatus::kBusy), 0, session_);
  switch (cmd.opcode) {
    case BootOpcode::kBoot:
      if (!app_.valid) return respond(code, st(BootStatus::kNoValidApp), 0, 0);
      respond(code, st(BootStatus::kOk), 0, app_.metadata.length);
      action_ = BootAction::kBoot;
      return;
    case BootOpcode::kReset:
      respond(code, st(BootStatus::kOk), 0, 0);
      action_ = BootAction::kReset;
      return;
    case BootOpcode::kReadBlock: return do_read_block(cmd.value);
    default: break;
  }
  if (!mine) return respond(code, st(BootStatus::kNoSession), 0, 0);
  switch (cmd.opcode) {
    case BootOpcode::kErase: {
      std::uint32_t erased = 0;
      const std::uint8_t status = do_erase(erased);
      return respond(code, status, 0, erased);
    }
    case BootOpcode::kVerify: return respond(code, do_verify(cmd.value), 0, cmd.value);
    case BootOpcode::kClose: session_ = 0; return respond(code, st(BootStatus::kOk), 0, 0);
    default: return respond(code, st(BootStatus::kNotSupported), 0, 0);
  }
}

void Bootloader::on_data(const CanFrame& frame, std::uint32_t now_ms) noexcept {
  proto::BootData data;
  std::uint8_t node = 0;
  if (decode(frame, data, node) != proto::DecodeStatus::kOk || !session_open(now_ms)) return;
  if (data.sequence == 0) reset_block();  // the first frame of a block (or of its retry)
  if (data.sequence != block_frames_ || block_frames_ >= boot::kFramesPerBlock) {
    block_broken_ = true;  // lost, repeated or reordered frame
    return;
  }
  std::uint8_t bytes[boot::kBytesPerFrame];
  boot::get_frame_bytes(data, bytes);
  std::memcpy(block_ + block_frames_ * boot::kBytesPerFrame, bytes, sizeof(bytes));
  ++block_frames_;
}

void Bootloader::on_block(const CanFrame& frame, std::uint32_t now_ms) noexcept {
  proto::BootBlock block;
  std::uint8_t node = 0;
  if (decode(frame, block, node) != proto::DecodeStatus::kOk) return;
  const std::uint8_t code = op(BootOpcode::kWriteBlock);
  if (!session_open(now_ms) || block.session_low != (session_ & 0xFFu)) {
    reset_block();
    return respond(code, st(session_open(now_ms) ? BootStatus::kBusy : BootStatus::kNoSession), block.block, 0);
  }
  session_seen_ms_ = now_ms;
  const std::uint8_t status = write_block(block.block, block.length, block.crc);
  reset_block();
  respond(code, status, block.block, next_block_);
}

std::uint32_t Bootloader::block_length(std::uint32_t block) const noexcept {
  const std::uint32_t start = block * boot::kBlockSize;
  if (start >= image_length_) return 0;
  const std::uint32_t rest = image_length_ - start;
  return rest < boot::kBlockSize ? rest : boot::kBlockSize;
}

std::uint8_t Bootloader::write_block(std::uint32_t block, std::uint32_t length, std::uint32_t crc) noexcept {
  if (!erased_) return st(BootStatus::kNotErased);
  const std::uint32_t expected = block_length(block);
  if (expected == 0 || length != expected) return st(BootStatus::kBadLength);
  const std::uint32_t frames = (length + boot::kBytesPerFrame - 1) / boot::kBytesPerFrame;
  if (block_broken_ || block_frames_ != frames) return st(BootStatus::kBadSequence);
  if (crc32(block_, length) != crc) return st(BootStatus::kBadCrc);
  const std::uint32_t offset = block * boot::kBlockSize;
  if (block + 1 == next_block_) {
    // A retry of the block just written (its ACK was lost): same bytes, same answer.
    std::uint32_t stored = 0;
    if (!flash_crc(flash_, offset, length, stored)) return st(BootStatus::kFlashError);
    return stored == crc ? st(BootStatus::kOk) : st(BootStatus::kBadBlock);
  }
  if (block != next_block_) return st(BootStatus::kBadBlock);
  // Half-word programming: an odd last byte is padded with 0xFF (erased).
  std::uint32_t program_length = length;
  if ((program_length & 1u) != 0) block_[program_length++] = 0xFF;
  if (flash_.program(offset, block_, program_length) != FlashStatus::kOk) return st(BootStatus::kFlashError);
  std::uint32_t stored = 0;
  if (!flash_crc(flash_, offset, length, stored) || stored != crc) return st(BootStatus::kFlashError);
  ++next_block_;
  return st(BootStatus::kOk);
}

std::uint8_t Bootloader::do_erase(std::uint32_t& erased) noexcept {
  // The metadata page first: from here on there is no valid application.
  const std::uint32_t page = flash_.page_size();
  app_ = AppCheck{};
  if (flash_.erase_page(boot::kMetadataOffset / page) != FlashStatus::kOk) return st(BootStatus::kFlashError);
  const std::uint32_t pages = (image_length_ + page - 1) / page;
  for (std::uint32_t i = 0; i < pages; ++i) {
    if (flash_.erase_page(i) != FlashStatus::kOk) return st(BootStatus::kFlashError);
  }
  erased = pages * page;
  erased_ = true;
  next_block_ = 0;
  return st(BootStatus::kOk);
}

std::uint8_t Bootloader::do_verify(std::uint32_t image_crc) noexcept {
  if (!erased_ || next_block_ * boot::kBlockSize < image_length_) return st(BootStatus::kBadBlock);
  std::uint32_t crc = 0;
  if (!flash_crc(flash_, 0, image_length_, crc)) return st(BootStatus::kFlashError);
  if (crc != image_crc) return st(BootStatus::kVerifyFailed);
  boot::MetadataRecord record;
  record.length = image_length_;
  record.image_crc = crc;
  // The identity record of the image itself (scanned from flash, 16 bytes at a time).
  bool found = false;
  for (std::uint32_t offset = 0; offset + sizeof(boot::AppIdentity) <= image_length_ && !found; offset += 4) {
    std::uint8_t bytes[sizeof(boot::AppIdentity)];
    if (flash_.read(offset, bytes, sizeof(bytes)) != FlashStatus::kOk) return st(BootStatus::kFlashError);
    found = boot::find_identity(bytes, sizeof(bytes), record.identity);
  }
  if (!found || record.identity.board_type != config_.board_type) return st(BootStatus::kVerifyFailed);
  record.record_crc = boot::metadata_crc(record);
  std::uint8_t bytes[sizeof(record)];
  std::memcpy(bytes, &record, sizeof(record));
  if (flash_.program(boot::kMetadataOffset, bytes, sizeof(bytes)) != FlashStatus::kOk) {
    return st(BootStatus::kFlashError);
  }
  app_ = check_application(flash_);
  erased_ = false;  // a second VERIFY or a new block needs a new ERASE
  return app_.valid ? st(BootStatus::kOk) : st(BootStatus::kFlashError);
}

void Bootloader::do_read_block(std::uint32_t block) noexcept {
  const std::uint8_t code = op(BootOpcode::kReadBlock);
  const std::uint32_t limit = erased_ ? next_block_ * boot::kBlockSize : (app_.valid ? app_.metadata.length : 0);
  const std::uint32_t offset = block * boot::kBlockSize;
  if (block > 0xFFFFu || offset >= limit) return respond(code, st(BootStatus::kBadBlock), 0, 0);
  const std::uint32_t rest = limit - offset;
  const std::uint32_t length = rest < boot::kBlockSize ? rest : boot::kBlockSize;
  // Whole frames: the last one's bytes past `length` are zero.
  std::uint8_t bytes[boot::kBlockSize] = {};
  if (flash_.read(offset, bytes, length) != FlashStatus::kOk) {
    return respond(code, st(BootStatus::kFlashError), static_cast<std::uint16_t>(block), 0);
  }
  const std::uint32_t frames = (length + boot::kBytesPerFrame - 1) / boot::kBytesPerFrame;
  for (std::uint32_t i = 0; i < frames; ++i) {
    std::uint8_t chunk[boot::kBytesPerFrame];
    std::memcpy(chunk, bytes + i * boot::kBytesPerFrame, sizeof(chunk));
    proto::BootReadData data;
    data.sequence = static_cast<std::uint8_t>(i);
    boot::set_frame_bytes(data, chunk);
    CanFrame frame;
    if (encode(data, config_.node_id, frame) == proto::EncodeStatus::kOk) send_frame(frame);
  }
  respond(code, st(BootStatus::kOk), static_cast<std::uint16_t>(block), crc32(bytes, length));
}

void Bootloader::send_identity(std::uint32_t now_ms) noexcept {
  proto::BootIdentity identity;
  identity.board_type = static_cast<proto::BootBoardType>(config_.board_type);
  identity.mode = proto::BootMode::kBootloader;
  identity.app_valid = app_.valid ? 1 : 0;
  identity.session_open = session_open(now_ms) ? 1 : 0;
  identity.config_state = static_cast<proto::BootConfigState>(config_.config_state);
  identity.error_flags = 0;
  identity.firmware_major = app_.valid ? app_.metadata.identity.firmware_major : 0;
  identity.firmware_minor = app_.valid ? app_.metadata.identity.firmware_minor : 0;
  identity.bootloader_version = boot::kBootloaderVersion;
  identity.app_length = app_.valid ? app_.metadata.length : 0;
  CanFrame frame;
  if (encode(identity, config_.node_id, frame) == proto::EncodeStatus::kOk) send_frame(frame);
  proto::BootIdentityExt ext;
  ext.git_hash = app_.valid ? app_.metadata.identity.git_hash : 0;
  ext.uptime_ms = static_cast<std::uint32_t>(now_ms - start_ms_);
  if (encode(ext, config_.node_id, frame) == proto::EncodeStatus::kOk) send_frame(frame);
}

void Bootloader::respond(std::uint8_t opcode, std::uint8_t status, std::uint16_t param, std::uint32_t value) noexcept {
  proto::BootResponse response;
  response.opcode = static_cast<BootOpcode>(opcode);
  response.status = static_cast<BootStatus>(status);
  response.param = param;
  response.value = value;
  CanFrame frame;
  if (encode(response, config_.node_id, frame) == proto::EncodeStatus::kOk) send_frame(frame);
}

void Bootloader::send_frame(const CanFrame& frame) noexcept { can_.send(frame, kSendTimeoutNs); }

void Bootloader::reset_block() noexcept {
  block_frames_ = 0;
  block_broken_ = false;
}

}  // namespace coopnav::bootloader
