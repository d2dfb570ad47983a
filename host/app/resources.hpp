// coopnav/app resources.hpp — finds the files the commands bundle
// (tools/scenarios/NAME.yaml, config/NAME.yaml): as given, relative to the
// working directory, or in the source tree the executable was built in (up
// to six folders above it). Not real-time code; throws std::runtime_error
// naming what was looked for.
#pragma once

#include <cstdint>
#include <string>

namespace coopnav::app {

// `arg` if it is a file; else `<folder>/<arg>.yaml` here or above the executable.
std::string resolve_bundled(const std::string& arg, const std::string& folder, const std::string& what);

// A non-negative 32-bit integer for `option`, or a clear error.
std::uint32_t parse_u32(const std::string& s, const std::string& option);

}  // namespace coopnav::app
