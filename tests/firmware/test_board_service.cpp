// The application's BOOT_* service on the wheel board core: identity,
// ENTER_BOOTLOADER as a request, configuration get/set/save and the start-up
// fallback to the defaults when the configuration page is corrupt.
#include <CppUTest/TestHarness.h>

#include <cstring>

#include "board_test_support.hpp"
#include "coopnav/firmware/core/config_access.hpp"
#include "coopnav/firmware/core/service_endpoint.hpp"
#include "coopnav/firmware/core/wheel_board.hpp"
#include "coopnav/firmware/fake/fake_can_port.hpp"
#include "coopnav/firmware/fake/fake_hal.hpp"
#include "coopnav/protocol.hpp"

using namespace coopnav;
using namespace coopnav::firmware;
namespace t = coopnav::firmware::test;

namespace {

std::uint32_t bits_of(float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

}  // namespace

TEST_GROUP(BoardService) {
  fake::FakeCanPort can;
  fake::FakeMotorDriver motor;
  fake::FakeEncoderCounter encoder;
  fake::FakeWatchdog watchdog;
  fake::FakeConfigStore store;
  WheelBoard board{WheelBoardHal{can, motor, encoder, watchdog}};
  WheelConfigAccess access{store, WheelConfig{}};
  ServiceIdentity identity{boot::kBoardWheel,       2, 5, boot::kBootloaderVersion, 0xCAFE'F00Du, 16384,
                           ConfigPageState::kStored};
  ServiceEndpoint service{can, proto::kNodeWheelL, identity, &access};

  void setup() override {
    CHECK(board.configure(WheelConfig{}, false) == WheelConfigStatus::kOk);
    board.attach_service(&service);
    t::drain_sent(can);
  }
  // One BOOT_CMD through the board's tick; returns the BOOT_RESPONSE.
  proto::BootResponse command(proto::BootOpcode opcode, std::uint8_t param = 0, std::uint32_t value = 0) {
    proto::BootCommand cmd;
    cmd.opcode = opcode;
    cmd.session = 7;
    cmd.param = param;
    cmd.value = value;
    CanFrame frame;
    CHECK(encode(cmd, proto::kNodeWheelL, frame) == proto::EncodeStatus::kOk);
    CHECK(can.inject(frame));
    board.tick();
    CanFrame sent;
    while (can.pop_sent(sent)) {
      proto::BootResponse response;
      std::uint8_t node = 0;
      if (decode(sent, response, node) == proto::DecodeStatus::kOk) return response;
    }
    FAIL("no BOOT_RESPONSE");
    return {};
  }
};

TEST(BoardService, DiscoverIsAnsweredWithTheIdentityWhileRunning) {
  proto::BootDiscover discover;
  CanFrame frame;
  encode(discover, frame);
  CHECK(can.inject(frame));
  board.tick();
  CanFrame sent;
  bool identity_seen = false, ext_seen = false;
  while (can.pop_sent(sent)) {
    proto::BootIdentity id;
    proto::BootIdentityExt ext;
    std::uint8_t node = 0;
    if (decode(sent, id, node) == proto::DecodeStatus::kOk) {
      identity_seen = true;
      CHECK(id.mode == proto::BootMode::kApplication);
      CHECK(id.board_type == proto::BootBoardType::kWheel);
      LONGS_EQUAL(2, id.firmware_major);
      LONGS_EQUAL(5, id.firmware_minor);
      CHECK(id.config_state == proto::BootConfigState::kStored);
    }
    if (decode(sent, ext, node) == proto::DecodeStatus::kOk) {
      ext_seen = true;
      LONGS_EQUAL(0xCAFE'F00Du, ext.git_hash);
    }
  }
  CHECK_TRUE(identity_seen && ext_seen);
  LONGS_EQUAL(0, board.rx_counters().bad_total());
}

TEST(BoardService, EnterBootloaderBecomesARequestForThePort) {
  CHECK(service.request() == ServiceRequest::kNone);
  CHECK(command(proto::BootOpcode::kEnterBootloader).status == proto::BootStatus::kOk);
  CHECK(service.request() == ServiceRequest::kEnterBootloader);
}

TEST(BoardService, UpdatesAreTheBootloadersBusiness) {
  CHECK(command(proto::BootOpcode::kErase).status == proto::BootStatus::kNotSupported);
}

TEST(BoardService, SetSaveAndLoadAParameter) {
  CHECK(command(proto::BootOpcode::kConfigSet, boot::kKeyWheelKp, bits_of(0.2F)).status == proto::BootStatus::kOk);
  const proto::BootResponse got = command(proto::BootOpcode::kConfigGet, boot::kKeyWheelKp);
  LONGS_EQUAL(bits_of(0.2F), got.value);
  CHECK(command(proto::BootOpcode::kConfigSave).status == proto::BootStatus::kOk);
  ConfigPageState state = ConfigPageState::kDefaults;
  const WheelConfig loaded = load_or_defaults<WheelConfig>(store, state);
  CHECK(state == ConfigPageState::kStored);
  CHECK_EQUAL(0.2F, loaded.kp_duty_per_rad_s);
}

TEST(BoardService, RefusesUnknownKeysAndInvalidValues) {
  CHECK(command(proto::BootOpcode::kConfigGet, 99).status == proto::BootStatus::kUnknownKey);
  CHECK(command(proto::BootOpcode::kConfigSet, boot::kKeyWheelDutyLimit, bits_of(1.5F)).status ==
        proto::BootStatus::kBadValue);
  CHECK(command(proto::BootOpcode::kConfigSet, boot::kKeyWheelNodeId, bits_of(3.0F)).status ==
        proto::BootStatus::kBadValue);
  LONGS_EQUAL(bits_of(1.0F), command(proto::BootOpcode::kConfigGet, boot::kKeyWheelDutyLimit).value);
}

TEST(BoardService, CorruptPageFallsBackToTheDefaultsAndSaysSo) {
  WheelConfig stored;
  stored.kp_duty_per_rad_s = 0.3F;
  CHECK(save_config(store, kWheelConfigMagic, stored) == hal::ConfigStoreStatus::kOk);
  store.corrupt(sizeof(ConfigRecordHeader) + 4);  // a payload byte: the CRC no longer matches
  ConfigPageState state = ConfigPageState::kStored;
  const WheelConfig loaded = load_or_defaults<WheelConfig>(store, state);
  CHECK(state == ConfigPageState::kCorruptDefaults);
  CHECK_EQUAL(WheelConfig{}.kp_duty_per_rad_s, loaded.kp_duty_per_rad_s);
  store.erase();
  load_or_defaults<WheelConfig>(store, state);
  CHECK(state == ConfigPageState::kDefaults);
}
