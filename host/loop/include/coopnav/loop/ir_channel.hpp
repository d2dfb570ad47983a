// coopnav/loop/ir_channel.hpp — what the loop needs of the IR link: hand over
// the humanoid command of this cycle, and know whether the IRTrans server is
// reachable. IrLinkChannel adapts the real client (coopnav::ir::IrLink).
//
// Both calls are noexcept, allocation free and non-blocking (a ring push, an
// atomic load): real-time safe.
#pragma once

#include "coopnav/ir/ir_codes.hpp"
#include "coopnav/ir/ir_link.hpp"

namespace coopnav::loop {

class IrChannel {
 public:
  virtual bool request(ir::HumanoidCommand command) noexcept = 0;
  virtual bool connected() const noexcept = 0;

 protected:
  IrChannel() = default;
  ~IrChannel() = default;
  IrChannel(const IrChannel&) = default;
  IrChannel& operator=(const IrChannel&) = default;
};

class IrLinkChannel final : public IrChannel {
 public:
  explicit IrLinkChannel(ir::IrLink& link) noexcept : link_(link) {}
  bool request(ir::HumanoidCommand command) noexcept override { return link_.request(command); }
  bool connected() const noexcept override { return link_.status().connected; }

 private:
  ir::IrLink& link_;
};

}  // namespace coopnav::loop
