// bxcan.hpp — coopnav::CanPort on the STM32F103's bxCAN (RM0008 §24) at
// 1 Mbit/s on PA11 (RX) / PA12 (TX).
//
// Reception: hardware acceptance filters (32-bit mask mode, standard data
// frames only) into FIFO 0; its interrupt moves frames into a kRxRingSize
// SPSC ring that receive() pops (so the 3-deep hardware FIFO never overflows
// between two ticks). Transmission: the three hardware mailboxes (send() never
// waits; kQueueFull when all three are busy). Bus-off recovery is automatic
// (MCR.ABOM: the controller rejoins after 128 x 11 recessive bits); the status
// change interrupt counts bus-off and error-passive events.
//
// Memory: the 0.8 KiB receive ring is a zero-initialised static in .bss (kept
// out of the object so the object's vptr does not pull it into .data); no heap. send/receive/bus_state/
// counters: O(1), noexcept, real-time safe (main loop); set_filters: O(n),
// configuration time. One instance (the ISRs reach it through a pointer).
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/shared/can_port.hpp"

namespace coopnav::stm32f1 {

class Bxcan final : public CanPort {
 public:
  static constexpr std::size_t kRxRingSize = 32;
  static constexpr std::uint32_t kBitrate = 1'000'000;

  // Clocks, pins, bit timing, automatic bus-off management, interrupts; leaves
  // initialisation mode. Accepts everything until set_filters().
  void init() noexcept;

  CanStatus send(const CanFrame& frame, std::uint64_t timeout_ns) noexcept override;
  CanStatus receive(CanFrame& out, std::uint64_t timeout_ns) noexcept override;
  CanStatus set_filters(const CanFilter* filters, std::size_t count) noexcept override;
  CanBusState bus_state() const noexcept override;
  CanCounters counters() const noexcept override;

  // Interrupt entry points (called from the vector table handlers only).
  void on_rx_fifo0() noexcept;
  void on_status_change() noexcept;

 private:
  volatile std::uint32_t rx_frames_ = 0;
  volatile std::uint32_t rx_dropped_ = 0;
  volatile std::uint32_t bus_off_events_ = 0;
  volatile std::uint32_t error_passive_events_ = 0;
  volatile std::uint32_t last_esr_ = 0;
  std::uint32_t tx_frames_ = 0;
  std::uint32_t tx_dropped_ = 0;
};

}  // namespace coopnav::stm32f1
