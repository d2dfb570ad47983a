// coopnav/live/operator_page.hpp — the operator page the live server serves
// at `/` (host/live/src/operator_page.html, embedded at build time): plain
// HTML/JS speaking foxglove.websocket.v1 to the same port, both camera images,
// the top view, the state and a STOP button (a client publish on
// /operator/stop). docs/live.md.
#pragma once

#include <string_view>

namespace coopnav::live {

std::string_view operator_page() noexcept;

}  // namespace coopnav::live
