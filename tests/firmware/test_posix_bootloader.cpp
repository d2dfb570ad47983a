// The POSIX bootloader port end to end on the in-process bus: the reset loop
// (file flash, configuration page), the update by the host client, boot into
// the native wheel core, the application answering discovery, ENTER_BOOTLOADER
// back into the bootloader, and a second update.
#include <CppUTest/TestHarness.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "boot_test_support.hpp"
#include "coopnav/boot/boot_client.hpp"
#include "coopnav/bootloader/posix/posix_bootloader.hpp"
#include "coopnav/can/inprocess_bus.hpp"
#include "temp_files.hpp"

using namespace coopnav;
using namespace std::chrono_literals;

TEST_GROUP(PosixBootloader){};

TEST(PosixBootloader, UpdateBootDiscoverReenterAndUpdateAgain) {
  test::TempDir dir;
  can::InProcessBus bus;
  can::InProcessNode* board_port = bus.add_node();
  can::InProcessNode* host_port = bus.add_node();
  bootloader::posix::PosixBootOptions options;
  options.flash_path = dir.path() + "/flash.bin";
  options.config_path = dir.path() + "/config.bin";
  options.window_ms = 200;
  options.watchdog_ms = 5000;
  std::atomic<bool> stop{false};
  std::thread board([&] { bootloader::posix::run_posix_bootloader(options, *board_port, stop); });
  try {
    boot::BootClient client(*host_port, 77);
    std::this_thread::sleep_for(100ms);
    auto nodes = client.discover(300ms);
    LONGS_EQUAL(1, nodes.size());
    CHECK_TRUE(nodes[0].in_bootloader);
    CHECK_FALSE(nodes[0].app_valid);
    const auto v1 = boot::parse_image(test::make_test_image(boot::kBoardWheel, 1, 4, 16384, 5), "v1");
    client.flash(1, v1, true, nullptr);
    std::this_thread::sleep_for(300ms);
    nodes = client.discover(300ms);
    LONGS_EQUAL(1, nodes.size());
    CHECK_FALSE(nodes[0].in_bootloader);
    LONGS_EQUAL(1, nodes[0].firmware_major);
    LONGS_EQUAL(4, nodes[0].firmware_minor);
    // The running application is updated: it enters the bootloader on request.
    const auto v2 = boot::parse_image(test::make_test_image(boot::kBoardWheel, 2, 0, 8000, 6), "v2");
    client.flash(1, v2, true, nullptr);
    std::this_thread::sleep_for(300ms);
    nodes = client.discover(300ms);
    LONGS_EQUAL(1, nodes.size());
    CHECK_FALSE(nodes[0].in_bootloader);
    LONGS_EQUAL(2, nodes[0].firmware_major);
  } catch (...) {
    stop.store(true);
    board.join();
    throw;
  }
  stop.store(true);
  board.join();
}
