#include "recording.hpp"

#include <cstdio>
#include <string>

namespace coopnav::app {

void finish_recording(live::MissionRecorder& recorder, const std::string& path, const runner::RunReport& report,
                      std::int64_t t_ns) {
  if (report.outcome == loop::MissionOutcome::kCompleted) {
    recorder.log(t_ns, live::LogLevel::kInfo, "mission completed");
  } else {
    recorder.log(t_ns, live::LogLevel::kError, std::string("mission aborted: ") + loop::to_string(report.abort));
  }
  const live::RecorderReport r = recorder.finish();
  if (!r.error.empty()) {
    std::fprintf(stderr, "coopnav: the recording %s is incomplete: %s\n", path.c_str(), r.error.c_str());
    return;
  }
  std::printf("recorded: %s (%llu cycles, %llu messages in %u chunks, %.1f MB; %llu cycles dropped)\n", path.c_str(),
              static_cast<unsigned long long>(r.snapshots), static_cast<unsigned long long>(r.messages), r.chunks,
              static_cast<double>(r.bytes) * 1e-6, static_cast<unsigned long long>(r.snapshots_dropped));
}

}  // namespace coopnav::app
