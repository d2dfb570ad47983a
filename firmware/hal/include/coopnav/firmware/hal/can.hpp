// coopnav/firmware/hal/can.hpp — the CAN port of a board is the project's one
// CAN interface, coopnav::CanPort (shared/include/coopnav/shared/can_port.hpp):
// bxCAN on the STM32, SocketCAN or the in-process bus on the POSIX port, a
// fake in tests. The cores call only send()/receive() with a zero timeout from
// the tick, and set_filters() once at configuration.
#pragma once

#include "coopnav/shared/can_port.hpp"

namespace coopnav::firmware::hal {

using CanPort = ::coopnav::CanPort;

}  // namespace coopnav::firmware::hal
