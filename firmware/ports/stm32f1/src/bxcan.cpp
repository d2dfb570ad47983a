// bxCAN driver; see bxcan.hpp. Register and bit names as in RM0008 §24.9.
#include "bxcan.hpp"

#include "clock.hpp"
#include "coopnav/shared/spsc_ring.hpp"
#include "registers.hpp"

namespace coopnav::stm32f1 {
namespace {

Bxcan* g_instance = nullptr;
// FIFO 0 interrupt → receive(): one producer (the ISR), one consumer (the loop).
SpscRing<CanFrame, Bxcan::kRxRingSize> g_rx;

// 1 Mbit/s from the 36 MHz APB1 clock: prescaler 2 → 18 MHz time quantum
// clock, 18 tq per bit = 1 (sync) + 13 (BS1) + 4 (BS2): sample point 77.8 %
// (CiA 301 recommends 75–87.5 %), SJW 1 tq. RM0008 §24.7.7.
constexpr std::uint32_t kBrp = 2;
constexpr std::uint32_t kBs1Tq = 13;
constexpr std::uint32_t kBs2Tq = 4;
constexpr std::uint32_t kSjwTq = 1;
static_assert(kApb1Hz / (kBrp * (1 + kBs1Tq + kBs2Tq)) == Bxcan::kBitrate, "CAN bit timing");

constexpr unsigned kPinCanRx = 11;  // PA11
constexpr unsigned kPinCanTx = 12;  // PA12
constexpr unsigned kFilterBanks = 14;

// Standard-id mask filter in the 32-bit layout (RM0008 Figure 232): STID at
// bits 31:21, IDE bit 2 and RTR bit 1 must match 0 (classic data frames).
std::uint32_t filter_word(std::uint32_t id) noexcept { return (id & 0x7FFu) << CAN_TIR_STID_SHIFT; }
constexpr std::uint32_t kMatchDataFrame = CAN_RIR_IDE | CAN_RIR_RTR;

}  // namespace

void Bxcan::init() noexcept {
  g_instance = this;
  Rcc& rcc = RCC();
  rcc.APB2ENR |= RCC_APB2ENR_IOPAEN | RCC_APB2ENR_AFIOEN;
  rcc.APB1ENR |= RCC_APB1ENR_CANEN;
  gpio_configure(GPIOA(), kPinCanRx, GPIO_INPUT_PULL);
  GPIOA().BSRR = 1u << kPinCanRx;  // pull-up
  gpio_configure(GPIOA(), kPinCanTx, GPIO_AF_PUSH_PULL_50MHZ);

  Can& can = CAN1();
  can.MCR = (can.MCR & ~CAN_MCR_SLEEP) | CAN_MCR_INRQ;
  while ((can.MSR & CAN_MSR_INAK) == 0) {
  }
  // Automatic bus-off management, automatic wake-up, transmit in request
  // order, automatic retransmission (NART = 0).
  can.MCR = CAN_MCR_INRQ | CAN_MCR_ABOM | CAN_MCR_AWUM | CAN_MCR_TXFP;
  can.BTR = ((kSjwTq - 1) << CAN_BTR_SJW_SHIFT) | ((kBs2Tq - 1) << CAN_BTR_TS2_SHIFT) |
            ((kBs1Tq - 1) << CAN_BTR_TS1_SHIFT) | (kBrp - 1);
  set_filters(nullptr, 0);
  can.IER = CAN_IER_FMPIE0 | CAN_IER_FOVIE0 | CAN_IER_BOFIE | CAN_IER_EPVIE | CAN_IER_ERRIE;
  nvic_enable(kIrqUsbLpCan1Rx0);
  nvic_enable(kIrqCan1Sce);
  can.MCR &= ~CAN_MCR_INRQ;
  while ((can.MSR & CAN_MSR_INAK) != 0) {
  }
}

CanStatus Bxcan::set_filters(const CanFilter* filters, std::size_t count) noexcept {
  if (count > kMaxFilters || count > kFilterBanks || (count > 0 && filters == nullptr)) {
    return CanStatus::kInvalidArgument;
  }
  Can& can = CAN1();
  can.FMR |= CAN_FMR_FINIT;
  can.FA1R = 0;
  can.FM1R = 0;                          // mask mode
  can.FS1R = (1u << kFilterBanks) - 1u;  // 32-bit scale
  can.FFA1R = 0;                         // all to FIFO 0
  if (count == 0) {
    can.sFilterRegister[0].FR1 = 0;  // accept every classic data frame
    can.sFilterRegister[0].FR2 = kMatchDataFrame;
    can.FA1R = 1u;
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      can.sFilterRegister[i].FR1 = filter_word(filters[i].id);
      can.sFilterRegister[i].FR2 = filter_word(filters[i].mask) | kMatchDataFrame;
    }
    can.FA1R = (1u << count) - 1u;
  }
  can.FMR &= ~CAN_FMR_FINIT;
  return CanStatus::kOk;
}

CanStatus Bxcan::send(const CanFrame& frame, std::uint64_t /*timeout_ns*/) noexcept {
  if (frame.dlc > CanFrame::kMaxDlc || frame.is_error()) return CanStatus::kInvalidArgument;
  Can& can = CAN1();
  if ((can.ESR & CAN_ESR_BOFF) != 0) return CanStatus::kBusOff;
  const std::uint32_t tsr = can.TSR;
  int box = -1;
  if ((tsr & CAN_TSR_TME0) != 0)
    box = 0;
  else if ((tsr & CAN_TSR_TME1) != 0)
    box = 1;
  else if ((tsr & CAN_TSR_TME2) != 0)
    box = 2;
  if (box < 0) {
    ++tx_dropped_;
    return CanStatus::kQueueFull;
  }
  CanTxMailbox& mailbox = can.sTxMailBox[box];
  std::uint32_t tir = frame.is_extended() ? ((frame.id & 0x1FFFFFFFu) << CAN_TIR_EXID_SHIFT) | CAN_TIR_IDE
                                          : (frame.id & 0x7FFu) << CAN_TIR_STID_SHIFT;
  if (frame.is_remote()) tir |= CAN_TIR_RTR;
  mailbox.TDTR = frame.dlc;
  mailbox.TDLR = std::uint32_t{frame.data[0]} | (std::uint32_t{frame.data[1]} << 8) |
                 (std::uint32_t{frame.data[2]} << 16) | (std::uint32_t{frame.data[3]} << 24);
  mailbox.TDHR = std::uint32_t{frame.data[4]} | (std::uint32_t{frame.data[5]} << 8) |
                 (std::uint32_t{frame.data[6]} << 16) | (std::uint32_t{frame.data[7]} << 24);
  mailbox.TIR = tir | CAN_TIR_TXRQ;
  ++tx_frames_;
  return CanStatus::kOk;
}

CanStatus Bxcan::receive(CanFrame& out, std::uint64_t /*timeout_ns*/) noexcept {
  return g_rx.pop(out) ? CanStatus::kOk : CanStatus::kTimeout;
}

void Bxcan::on_rx_fifo0() noexcept {
  Can& can = CAN1();
  while ((can.RF0R & CAN_RF0R_FMP0_MASK) != 0) {
    const CanRxFifo& fifo = can.sFIFOMailBox[0];
    CanFrame frame;
    const std::uint32_t rir = fifo.RIR;
    if ((rir & CAN_RIR_IDE) != 0) {
      frame.id = rir >> CAN_TIR_EXID_SHIFT;
      frame.flags |= CanFrame::kFlagExtended;
    } else {
      frame.id = rir >> CAN_TIR_STID_SHIFT;
    }
    if ((rir & CAN_RIR_RTR) != 0) frame.flags |= CanFrame::kFlagRemote;
    frame.dlc = static_cast<std::uint8_t>(fifo.RDTR & 0xFu);
    if (frame.dlc > CanFrame::kMaxDlc) frame.dlc = CanFrame::kMaxDlc;
    const std::uint32_t low = fifo.RDLR;
    const std::uint32_t high = fifo.RDHR;
    for (unsigned i = 0; i < 4; ++i) {
      frame.data[i] = static_cast<std::uint8_t>(low >> (8 * i));
      frame.data[4 + i] = static_cast<std::uint8_t>(high >> (8 * i));
    }
    can.RF0R = CAN_RF0R_RFOM0;                          // release the FIFO output mailbox
    if (g_rx.push(frame)) rx_frames_ = rx_frames_ + 1;  // a full ring counts its own drops
  }
  if ((can.RF0R & CAN_RF0R_FOVR0) != 0) {
    can.RF0R = CAN_RF0R_FOVR0;  // hardware overrun: count and clear
    rx_dropped_ = rx_dropped_ + 1;
  }
}

void Bxcan::on_status_change() noexcept {
  Can& can = CAN1();
  const std::uint32_t esr = can.ESR;
  const std::uint32_t rising = esr & ~last_esr_;
  if ((rising & CAN_ESR_BOFF) != 0) bus_off_events_ = bus_off_events_ + 1;
  if ((rising & CAN_ESR_EPVF) != 0) error_passive_events_ = error_passive_events_ + 1;
  last_esr_ = esr;
  can.MSR = CAN_MSR_ERRI;  // clear the error interrupt flag (rc_w1)
}

CanBusState Bxcan::bus_state() const noexcept {
  const std::uint32_t esr = CAN1().ESR;
  if ((esr & CAN_ESR_BOFF) != 0) return CanBusState::kBusOff;
  if ((esr & CAN_ESR_EPVF) != 0) return CanBusState::kErrorPassive;
  if ((esr & CAN_ESR_EWGF) != 0) return CanBusState::kErrorWarning;
  return CanBusState::kErrorActive;
}

CanCounters Bxcan::counters() const noexcept {
  CanCounters counters;
  counters.tx_frames = tx_frames_;
  counters.rx_frames = rx_frames_;
  counters.tx_dropped = tx_dropped_;
  counters.rx_dropped = rx_dropped_ + g_rx.dropped();
  counters.bus_off_events = bus_off_events_;
  counters.error_passive_events = error_passive_events_;
  counters.restarts = bus_off_events_;  // ABOM: every bus-off ends in an automatic restart
  return counters;
}

}  // namespace coopnav::stm32f1

extern "C" void USB_LP_CAN1_RX0_IRQHandler() {
  if (coopnav::stm32f1::g_instance != nullptr) coopnav::stm32f1::g_instance->on_rx_fifo0();
}

extern "C" void CAN1_SCE_IRQHandler() {
  if (coopnav::stm32f1::g_instance != nullptr) coopnav::stm32f1::g_instance->on_status_change();
}
