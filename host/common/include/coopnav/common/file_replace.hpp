// coopnav/common/file_replace.hpp — writing a whole file so that no reader
// ever sees half of it: the text goes to a temporary file beside the target,
// is flushed to disk, and is renamed over the target in one step. After a
// crash or SIGKILL the target is either the old file or the new one. Used
// for summary.json, trajectory.csv of the simulator, plots' companions and
// the configuration calibrate-floor edits.
//
// Not real-time code (system calls that block); allocates; throws
// std::runtime_error "cannot write PATH: REASON" and leaves no temporary file.
#pragma once

#include <string>
#include <string_view>

namespace coopnav {

// Writes `text` as the whole content of `path` (a symlink is replaced, not
// followed: resolve it first to update its target). An existing file keeps
// its mode (and, for root, its owner); a new one gets 0666 minus the umask,
// as a plain open() would give it.
void replace_file_contents(const std::string& path, std::string_view text);

}  // namespace coopnav
