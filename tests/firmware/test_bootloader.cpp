// The bootloader core against the host client over a direct link: start-up
// decision, the update, sequence/CRC/NACK handling, a second host refused,
// and never-bricks (a power cut at every block boundary and mid-block).
#include <CppUTest/TestHarness.h>

#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>

#include "boot_test_support.hpp"
#include "coopnav/boot/app_image.hpp"
#include "coopnav/boot/boot_client.hpp"
#include "coopnav/protocol.hpp"

using namespace coopnav;
using namespace coopnav::test;
using std::chrono::milliseconds;

namespace {

constexpr std::uint8_t kNode = 1;
constexpr std::size_t kImageSize = 16u * 1024u;  // the wheel image is ~15.8 KiB

struct Rig {
  RamFlash ram;
  BoardSide board_side;
  bootloader::Bootloader* board = nullptr;
  std::unique_ptr<bootloader::Bootloader> owned;
  std::unique_ptr<CutFlash> cut;
  HostSide host{board_side, board};

  // A reset: a new bootloader on the same flash (optionally losing power after `budget` bytes).
  void power_on(bool stay = false, std::uint64_t budget = ~std::uint64_t{0}) {
    board_side.queue.clear();
    cut = std::make_unique<CutFlash>(ram, budget);
    bootloader::BootloaderConfig config;
    config.node_id = kNode;
    config.board_type = boot::kBoardWheel;
    config.window_ms = 50;
    owned = std::make_unique<bootloader::Bootloader>(board_side, *cut, config);
    board = owned.get();
    board->start(stay, now_ms());
  }

  boot::BootClient client(std::uint16_t session = 0x4242) {
    boot::BootClient c(host, session);
    c.timeouts.response = milliseconds(5);
    c.timeouts.block = milliseconds(5);
    c.timeouts.erase = milliseconds(50);
    return c;
  }
};

boot::AppImage image_of(std::uint8_t type, std::uint8_t major, std::uint8_t minor, std::uint32_t seed,
                        std::size_t size = kImageSize) {
  return boot::parse_image(make_test_image(type, major, minor, size, seed), "test");
}

bool image_in_flash(const RamFlash& flash, const boot::AppImage& image) {
  return std::equal(image.bytes.begin(), image.bytes.end(), flash.bytes.begin());
}

}  // namespace

TEST_GROUP(Bootloader){};

TEST(Bootloader, BlankFlashStaysInTheBootloaderAndReportsNoApplication) {
  Rig rig;
  rig.power_on();
  CHECK_FALSE(rig.board->app_valid());
  CHECK_TRUE(rig.board->staying());
  rig.board->poll(now_ms() + 10'000);
  CHECK(rig.board->action() == bootloader::BootAction::kStay);
  auto client = rig.client();
  const auto identity = client.identify(kNode, milliseconds(30));
  CHECK_TRUE(identity.has_value());
  CHECK_TRUE(identity->in_bootloader);
  CHECK_FALSE(identity->app_valid);
  LONGS_EQUAL(boot::kBoardWheel, identity->board_type);
  LONGS_EQUAL(boot::kBootloaderVersion, identity->bootloader_version);
}

TEST(Bootloader, FullUpdateMakesTheApplicationValidAndBootsAfterTheWindow) {
  Rig rig;
  rig.power_on();
  auto client = rig.client();
  const auto image = image_of(boot::kBoardWheel, 2, 7, 11);
  STRCMP_EQUAL("", boot::check_image(image, boot::kBoardWheel).c_str());
  const boot::FlashStats stats = client.flash(kNode, image, false, nullptr);
  LONGS_EQUAL((kImageSize + boot::kBlockSize - 1) / boot::kBlockSize, stats.blocks);
  LONGS_EQUAL(0, stats.block_retries);
  CHECK_TRUE(rig.board->app_valid());
  CHECK_TRUE(image_in_flash(rig.ram, image));
  // Read back agrees with the image.
  const auto block3 = client.read_block(kNode, 3);
  LONGS_EQUAL(boot::kBlockSize, block3.size());
  CHECK_TRUE(std::equal(block3.begin(), block3.end(), image.bytes.begin() + 3 * boot::kBlockSize));
  // After a reset with no host the application starts once the window passed, not before.
  rig.power_on();
  CHECK_TRUE(rig.board->app_valid());
  rig.board->poll(now_ms());
  CHECK(rig.board->action() == bootloader::BootAction::kStay);
  rig.board->poll(now_ms() + 60);
  CHECK(rig.board->action() == bootloader::BootAction::kBoot);
  const auto identity = rig.client().identify(kNode, milliseconds(30));
  LONGS_EQUAL(2, identity->firmware_major);
  LONGS_EQUAL(7, identity->firmware_minor);
  LONGS_EQUAL(kImageSize, identity->app_length);
  LONGS_EQUAL(0x1234'5678u + 11, identity->git_hash);
}

TEST(Bootloader, RamFlagOrAHostInTheWindowKeepsItInTheBootloader) {
  Rig rig;
  rig.power_on();
  rig.client().flash(kNode, image_of(boot::kBoardWheel, 1, 0, 3), false, nullptr);
  rig.power_on(true);  // the application asked for the bootloader
  rig.board->poll(now_ms() + 1000);
  CHECK(rig.board->action() == bootloader::BootAction::kStay);
  rig.power_on(false);
  auto client = rig.client();
  client.discover(milliseconds(3), true);  // BOOT_DISCOVER with Hold
  rig.board->poll(now_ms() + 1000);
  CHECK(rig.board->action() == bootloader::BootAction::kStay);
  const auto booted = client.command(kNode, static_cast<std::uint8_t>(proto::BootOpcode::kBoot), 0, 0, milliseconds(5));
  LONGS_EQUAL(static_cast<int>(proto::BootStatus::kOk), booted->status);
  CHECK(rig.board->action() == bootloader::BootAction::kBoot);
}

TEST(Bootloader, LostRepeatedAndCorruptFramesAreNackedAndRetried) {
  Rig rig;
  rig.power_on();
  auto client = rig.client();
  std::mt19937 rng(7);
  int dropped = 0, repeated = 0, lost_answers = 0;
  client.send_copies = [&](const CanFrame& frame) {
    if (frame.id != proto::BootData::kIds[0] && frame.id != proto::BootBlock::kIds[0]) return 1;
    const auto roll = rng() % 100;
    if (roll < 2) return ++dropped, 0;
    if (roll < 4) return ++repeated, 2;
    return 1;
  };
  rig.board_side.drop_answer = [&](const CanFrame& frame) {
    if (frame.id == proto::BootResponse::kIds[0] && rng() % 100 < 3) return ++lost_answers, true;
    return false;
  };
  const auto image = image_of(boot::kBoardWheel, 3, 1, 5);
  const boot::FlashStats stats = client.flash(kNode, image, false, nullptr, 50);
  std::printf("\n  dropped %d frames, repeated %d, lost %d answers: %u block retries\n", dropped, repeated,
              lost_answers, static_cast<unsigned>(stats.block_retries));
  CHECK(dropped + repeated > 10);
  CHECK(stats.block_retries > 0);
  CHECK_TRUE(rig.board->app_valid());
  CHECK_TRUE(image_in_flash(rig.ram, image));
}

TEST(Bootloader, BlockWithABadCrcIsNotWritten) {
  Rig rig;
  rig.power_on();
  auto client = rig.client();
  const auto image = image_of(boot::kBoardWheel, 1, 0, 9, 2 * boot::kBlockSize);
  using proto::BootOpcode;
  client.command(kNode, static_cast<std::uint8_t>(BootOpcode::kOpen), boot::kBoardWheel, 448, milliseconds(5));
  client.command(kNode, static_cast<std::uint8_t>(BootOpcode::kErase), 0, 0, milliseconds(5));
  for (std::uint8_t i = 0; i < boot::kFramesPerBlock; ++i) {
    proto::BootData data;
    data.sequence = i;
    data.byte0 = 0xAB;
    CanFrame frame;
    encode(data, kNode, frame);
    rig.host.send(frame, 0);
  }
  proto::BootBlock block;
  block.block = 0;
  block.length = boot::kBlockSize;
  block.session_low = 0x42;
  block.crc = 0xDEADBEEF;
  CanFrame frame;
  encode(block, kNode, frame);
  rig.host.send(frame, 0);
  proto::BootResponse response;
  std::uint8_t node = 0;
  CHECK(decode(rig.board_side.queue.back(), response, node) == proto::DecodeStatus::kOk);
  CHECK(response.status == proto::BootStatus::kBadCrc);
  LONGS_EQUAL(0, rig.board->blocks_written());
  LONGS_EQUAL(0xFF, rig.ram.bytes[0]);
}

TEST(Bootloader, SecondHostIsRefusedWhileTheFirstHoldsTheSession) {
  Rig rig;
  rig.power_on();
  auto first = rig.client(0x1111);
  auto second = rig.client(0x2222);
  const auto open = static_cast<std::uint8_t>(proto::BootOpcode::kOpen);
  const auto a = first.command(kNode, open, boot::kBoardWheel, 1000, milliseconds(5));
  LONGS_EQUAL(static_cast<int>(proto::BootStatus::kOk), a->status);
  const auto b = second.command(kNode, open, boot::kBoardWheel, 1000, milliseconds(5));
  LONGS_EQUAL(static_cast<int>(proto::BootStatus::kBusy), b->status);
  LONGS_EQUAL(0x1111, b->value);
  const auto erase = second.command(kNode, static_cast<std::uint8_t>(proto::BootOpcode::kErase), 0, 0, milliseconds(5));
  LONGS_EQUAL(static_cast<int>(proto::BootStatus::kBusy), erase->status);
  LONGS_EQUAL(0, rig.ram.erases);
  try {
    second.flash(kNode, image_of(boot::kBoardWheel, 1, 0, 2), false, nullptr);
    FAIL("the second host's update must be refused");
  } catch (const std::runtime_error& error) {
    CHECK(std::string(error.what()).find("busy") != std::string::npos);
  }
}

TEST(Bootloader, OpenRefusesATooLargeImageAndAnotherBoardType) {
  Rig rig;
  rig.power_on();
  auto client = rig.client();
  const auto open = static_cast<std::uint8_t>(proto::BootOpcode::kOpen);
  LONGS_EQUAL(static_cast<int>(proto::BootStatus::kBadLength),
              client.command(kNode, open, boot::kBoardWheel, boot::kAppCapacity + 1, milliseconds(5))->status);
  LONGS_EQUAL(static_cast<int>(proto::BootStatus::kBadValue),
              client.command(kNode, open, boot::kBoardPanTilt, 1000, milliseconds(5))->status);
  LONGS_EQUAL(0, rig.ram.erases);
}

// Never bricks: an update of v2 over a valid v1 loses power after N bytes of
// erase/program, for N at every page boundary and mid-page of the erase,
// every block boundary and mid-block of the writes, and inside the metadata
// record. After each cut the board comes back in the bootloader with no
// valid application (a cut before the first erased byte leaves v1 whole and
// valid), and the next update succeeds.
TEST(Bootloader, NeverBricksWhenPowerIsCutAtAnyBlockBoundaryOrMidBlock) {
  const auto v1 = image_of(boot::kBoardWheel, 1, 0, 21);
  const auto v2 = image_of(boot::kBoardWheel, 2, 0, 22);
  const std::uint64_t page = boot::kFlashPageSize;
  const std::uint64_t erase_bytes = page * (1 + (kImageSize + page - 1) / page);
  const std::uint64_t blocks = (kImageSize + boot::kBlockSize - 1) / boot::kBlockSize;
  std::vector<std::uint64_t> cuts;
  for (std::uint64_t p = 0; p < erase_bytes / page; ++p) {
    cuts.push_back(p * page);
    cuts.push_back(p * page + page / 2);
  }
  for (std::uint64_t b = 0; b < blocks; ++b) {
    cuts.push_back(erase_bytes + b * boot::kBlockSize);
    const std::uint64_t length = std::min<std::uint64_t>(boot::kBlockSize, kImageSize - b * boot::kBlockSize);
    cuts.push_back(erase_bytes + b * boot::kBlockSize + length / 2);
  }
  const std::uint64_t meta = erase_bytes + kImageSize;  // the metadata record after the last block
  cuts.push_back(meta);
  cuts.push_back(meta + 16);
  cuts.push_back(meta + sizeof(boot::MetadataRecord) - 2);
  int tried = 0;
  for (const std::uint64_t budget : cuts) {
    Rig rig;
    rig.power_on();
    rig.client(0x1000).flash(kNode, v1, false, nullptr);
    CHECK_TRUE(rig.board->app_valid());
    rig.power_on(false, budget);
    bool failed = false;
    try {
      rig.client(0x2000).flash(kNode, v2, false, nullptr);
    } catch (const std::runtime_error&) {
      failed = true;
    }
    CHECK_TEXT(failed && rig.cut->cut(), ("no cut at byte " + std::to_string(budget)).c_str());
    rig.power_on();  // power back
    if (budget == 0) {
      // Cut before the first byte was erased: the old application is intact and still valid.
      CHECK_TRUE(rig.board->app_valid());
      CHECK_TRUE(image_in_flash(rig.ram, v1));
    } else {
      CHECK_TEXT(!rig.board->app_valid(), ("valid application after a cut at byte " + std::to_string(budget)).c_str());
      rig.board->poll(now_ms() + 10'000);
      CHECK(rig.board->action() == bootloader::BootAction::kStay);
      const auto identity = rig.client(0x3000).identify(kNode, milliseconds(30));
      CHECK_TRUE(identity && identity->in_bootloader && !identity->app_valid);
    }
    rig.client(0x4000).flash(kNode, v2, false, nullptr);
    CHECK_TRUE(rig.board->app_valid());
    CHECK_TRUE(image_in_flash(rig.ram, v2));
    ++tried;
  }
  std::printf("\n  never-bricks: %d cut points tried (erase %llu B, %llu blocks, metadata)\n", tried,
              static_cast<unsigned long long>(erase_bytes), static_cast<unsigned long long>(blocks));
  LONGS_EQUAL(static_cast<long>(cuts.size()), tried);
}
