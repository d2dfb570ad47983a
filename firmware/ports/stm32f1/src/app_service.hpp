// The application's side of the bootloader on the STM32F103: its identity
// (the AppIdentity record linked after the vector table, the length from the
// metadata page at 0x0800 F800) and the reset a ServiceEndpoint request asks
// for: ENTER_BOOTLOADER writes the RAM flag (top 16 bytes of RAM, outside
// both images' stacks) before SYSRESETREQ. docs/firmware.md, "Bootloader".
#pragma once

#include "coopnav/firmware/core/service_endpoint.hpp"

namespace coopnav::stm32f1 {

firmware::ServiceIdentity app_service_identity(const boot::AppIdentity& linked,
                                               firmware::ConfigPageState state) noexcept;
[[noreturn]] void reset_for(firmware::ServiceRequest request) noexcept;

}  // namespace coopnav::stm32f1
