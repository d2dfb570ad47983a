// tests/hil/support/vcan_interface.hpp — a vcan interface owned by a test:
// created with a unique name (as `ip link add dev cnv<pid>_<n> up type vcan`
// would, through rtnetlink: no process started) and deleted in the
// destructor, so it goes away when the test fails too. Interfaces left by
// a crashed test process (its pid is gone) are deleted when the next one is
// created. Test support code: throws
// std::runtime_error with the kernel's answer when the interface cannot be made.
#pragma once

#include <string>

namespace coopnav::hil {

class VcanInterface {
 public:
  VcanInterface();  // creates and brings up a new interface
  ~VcanInterface();
  VcanInterface(const VcanInterface&) = delete;
  VcanInterface& operator=(const VcanInterface&) = delete;

  const std::string& name() const { return name_; }
  const char* c_name() const { return name_.c_str(); }

  void set_up(bool up);  // ip link set <name> up|down
  void remove();         // ip link delete (the destructor then does nothing)
  void recreate();       // add + up again, same name
  bool exists() const;

 private:
  std::string name_;
  bool present_ = false;
};

// Deletes cnv<pid>_<n> interfaces whose process no longer exists; returns how many.
int remove_stale_vcan_interfaces();

}  // namespace coopnav::hil
