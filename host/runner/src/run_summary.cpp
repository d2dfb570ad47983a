#include "coopnav/runner/run_summary.hpp"

#include <limits>

#include "coopnav/common/angles.hpp"
#include "coopnav/common/file_replace.hpp"
#include "coopnav/telemetry/json_writer.hpp"
#include "coopnav/telemetry/slam_map_figures.hpp"

namespace coopnav::runner {

namespace {

long long integer(std::uint64_t v) {
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<long long>::max());
  return static_cast<long long>(v > kMax ? kMax : v);
}

const char* outcome_name(loop::MissionOutcome o) noexcept {
  switch (o) {
    case loop::MissionOutcome::kRunning: return "running";
    case loop::MissionOutcome::kCompleted: return "completed";
    case loop::MissionOutcome::kAborted: return "aborted";
  }
  return "";
}

void write_camera(telemetry::JsonWriter& j, const char* name, const CameraReport& c) {
  j.key(name).begin_object();
  j.key("frames_published").value(integer(c.capture.frames_published));
  j.key("frames_overwritten").value(integer(c.frames_overwritten));
  j.key("read_failures").value(integer(c.capture.read_failures));
  j.key("convert_errors").value(integer(c.capture.convert_errors));
  j.key("last_error").value(camera::to_string(c.capture.last_error));
  j.end_object();
}

void write_rt(telemetry::JsonWriter& j, const RunReport& r) {
  j.key("rt");
  if (!r.rt_applied) {
    j.null();
    return;
  }
  j.begin_object();
  j.key("sched_fifo").value(rt::to_string(r.rt.sched_fifo));
  j.key("affinity").value(rt::to_string(r.rt.affinity));
  j.key("lock_memory").value(rt::to_string(r.rt.lock_memory));
  j.key("tune_malloc").value(rt::to_string(r.rt.tune_malloc));
  j.key("prefault_stack").value(rt::to_string(r.rt.prefault_stack));
  j.key("prefault_heap").value(rt::to_string(r.rt.prefault_heap));
  j.end_object();
}

}  // namespace

std::string summary_json(const SummaryInputs& in) {
  const RunReport& r = in.report;
  const telemetry::LoopTiming& t = r.timing;
  telemetry::JsonWriter j;
  j.begin_object();
  j.key("command").value(in.command);
  j.key("config").value(in.config);
  if (in.truth != nullptr) {
    j.key("scenario").value(in.truth->scenario);
    j.key("seed").value(static_cast<long long>(in.truth->seed));
  }
  j.key("outcome").value(outcome_name(r.outcome));
  j.key("mission_completed").value(r.outcome == loop::MissionOutcome::kCompleted);
  j.key("abort_reason").value(r.outcome == loop::MissionOutcome::kAborted ? loop::to_string(r.abort) : "");
  j.key("duration_s").value(r.duration_s);
  const coopnav::Pose2D R = in.host.slam().pose();
  j.key("robot_final_estimate").begin_object();
  j.key("x_m").value(R.x_m).key("y_m").value(R.y_m).key("yaw_deg").value(rad_to_deg(wrap_angle(R.yaw_rad)));
  j.end_object();
  j.key("landmarks").value(in.host.slam().landmark_count());
  j.key("trajectory_rows").value(integer(in.trajectory_rows));
  // The path figures: of the true robot in the simulator, of the estimate on the robot.
  const telemetry::PathFigures& path = in.truth != nullptr ? in.truth->path : r.path;
  j.key("robot_rotation_total_deg").value(path.robot_rotation_total_deg);
  j.key("robot_distance_m").value(path.robot_distance_m);
  j.key("robot_reversing_distance_m").value(path.robot_reversing_distance_m);
  j.key("manoeuvre_time_s").value(path.manoeuvre_time_s);
  j.key("humanoid_wait_time_s").value(path.humanoid_wait_time_s);
  if (const telemetry::MissionSummary* s = in.truth; s != nullptr) {
    j.key("humanoid_max_lateral_deviation_m").value(s->humanoid_max_lateral_deviation_m);
    j.key("humanoid_final_position_error_m").value(s->humanoid_final_position_error_m);
    j.key("humanoid_final_heading_error_deg").value(s->humanoid_final_heading_error_deg);
    j.key("humanoid_open_loop_drift_hint_m").value(s->humanoid_open_loop_drift_hint_m);
    const telemetry::HumanoidPoseErrors& e = s->humanoid_pose_error;
    j.key("humanoid_pose_error_samples").value(integer(e.samples));
    j.key("humanoid_pose_error_raw_median_m").value(e.raw_median_m);
    j.key("humanoid_pose_error_raw_max_m").value(e.raw_max_m);
    j.key("humanoid_pose_error_filtered_median_m").value(e.filtered_median_m);
    j.key("humanoid_pose_error_filtered_max_m").value(e.filtered_max_m);
    j.key("humanoid_pose_error_raw_median_deg").value(e.raw_median_deg);
    j.key("humanoid_pose_error_raw_max_deg").value(e.raw_max_deg);
    j.key("humanoid_pose_error_filtered_median_deg").value(e.filtered_median_deg);
    j.key("humanoid_pose_error_filtered_max_deg").value(e.filtered_max_deg);
    j.key("humanoid_pose_error_raw_relative_median_m").value(e.raw_relative_median_m);
    j.key("humanoid_pose_error_raw_relative_max_m").value(e.raw_relative_max_m);
    j.key("humanoid_pose_error_filtered_relative_median_m").value(e.filtered_relative_median_m);
    j.key("humanoid_pose_error_filtered_relative_max_m").value(e.filtered_relative_max_m);
    j.key("marker_lost_max_s").value(s->marker_lost_max_s);
    j.key("marker_lost_total_s").value(s->marker_lost_total_s);
    // The SLAM map against the true lines (slam_map_figures.hpp): one block.
    telemetry::write_slam_map_keys(j, s->map);
    j.key("robot_min_obstacle_clearance_m").value(s->robot_min_obstacle_clearance_m);
  }
  j.key("loop").begin_object();
  j.key("period_ms").value(t.period_ms);
  j.key("cycles").value(integer(t.cycles));
  j.key("overruns").value(integer(t.overruns));
  j.key("missed_cycles").value(integer(t.missed_cycles));
  j.key("wall_cycles_over_period").value(integer(t.wall_cycles_over_period));
  j.key("exec_p50_us").value(t.exec_p50_us);
  j.key("exec_p99_us").value(t.exec_p99_us);
  j.key("exec_p999_us").value(t.exec_p999_us);
  j.key("exec_max_us").value(t.exec_max_us);
  j.key("exec_mean_us").value(t.exec_mean_us);
  j.key("exec_cpu_p50_us").value(t.exec_cpu_p50_us);
  j.key("exec_cpu_p99_us").value(t.exec_cpu_p99_us);
  j.key("exec_cpu_max_us").value(t.exec_cpu_max_us);
  j.key("wakeup_p99_us").value(t.wakeup_p99_us);
  j.key("wakeup_max_us").value(t.wakeup_max_us);
  write_rt(j, r);
  j.end_object();
  const loop::LoopCounters& c = in.host.counters();
  j.key("counters").begin_object();
  j.key("cycles").value(integer(c.cycles));
  j.key("floor_frames").value(integer(c.floor_frames));
  j.key("marker_frames").value(integer(c.marker_frames));
  j.key("marker_found").value(integer(c.marker_found));
  j.key("pose_failures").value(integer(c.pose_failures));
  j.key("pose_rejected").value(integer(c.pose_rejected));
  j.key("pose_alternative").value(integer(c.pose_alternative));
  j.key("ir_command_changes").value(integer(c.ir_command_changes));
  j.key("ir_requests_dropped").value(integer(c.ir_requests_dropped));
  j.key("telemetry_dropped").value(integer(c.telemetry_dropped));
  j.key("estops_sent").value(integer(c.estops_sent));
  j.end_object();
  // The two-branch marker solver: which branch, how often the choice was close.
  const pose::PlanarPoseCounters& mp = in.host.marker_pose();
  j.key("marker_pose").begin_object();
  j.key("solved").value(integer(mp.by_status[static_cast<std::size_t>(pose::PlanarPoseStatus::kOk)]));
  j.key("degenerate").value(integer(in.host.counters().pose_failures));
  j.key("flipped_chosen").value(integer(mp.flipped_chosen));
  j.key("close").value(integer(mp.close));
  j.key("decided_by_previous").value(integer(mp.decided_by_previous));
  j.key("single_minimum").value(integer(mp.single));
  j.end_object();
  j.key("cameras").begin_object();
  write_camera(j, "floor", in.floor);
  write_camera(j, "marker", in.marker);
  j.end_object();
  const loop::BoardLinkCounters& b = in.host.boards().counters();
  j.key("boards").begin_object();
  j.key("frames_received").value(integer(b.frames_received));
  j.key("frames_rejected").value(integer(b.frames_rejected));
  j.key("odometry_frames").value(integer(b.odometry_frames));
  j.key("send_failures").value(integer(b.send_failures));
  j.key("drain_limit_hits").value(integer(b.drain_limit_hits));
  j.end_object();
  j.key("can").begin_object();
  j.key("tx_frames").value(integer(r.can.tx_frames));
  j.key("rx_frames").value(integer(r.can.rx_frames));
  j.key("tx_dropped").value(integer(r.can.tx_dropped));
  j.key("rx_dropped").value(integer(r.can.rx_dropped));
  j.key("error_frames").value(integer(r.can.error_frames));
  j.key("bus_off_events").value(integer(r.can.bus_off_events));
  j.key("restarts").value(integer(r.can.restarts));
  j.key("reopens").value(integer(r.can.reopens));
  j.end_object();
  j.key("ir").begin_object();
  j.key("commands_sent").value(integer(r.ir.commands_sent));
  j.key("commands_refused").value(integer(r.ir.commands_refused));
  j.key("send_failures").value(integer(r.ir.send_failures));
  j.key("reconnects").value(integer(r.ir.reconnects));
  j.key("requests_dropped").value(static_cast<long long>(r.ir.requests_dropped));
  j.key("stalled").value(r.ir_stalled);
  j.end_object();
  j.end_object();
  return j.str() + "\n";
}

void write_summary(const std::string& path, const SummaryInputs& in) { replace_file_contents(path, summary_json(in)); }

void print_path_figures(const telemetry::PathFigures& p, const char* of, std::FILE* out) {
  std::fprintf(out,
               "  robot path (%s): rotation %.0f deg in all, %.2f m driven (%.2f m backwards); manoeuvres %.1f s, "
               "humanoid waiting %.1f s\n",
               of, p.robot_rotation_total_deg, p.robot_distance_m, p.robot_reversing_distance_m, p.manoeuvre_time_s,
               p.humanoid_wait_time_s);
}

void print_run_report(const RunReport& r, std::FILE* out) {
  const telemetry::LoopTiming& t = r.timing;
  std::fprintf(out, "mission %s after %.1f s%s%s\n",
               r.outcome == loop::MissionOutcome::kCompleted ? "completed" : "ABORTED", r.duration_s,
               r.outcome == loop::MissionOutcome::kAborted ? ": " : "",
               r.outcome == loop::MissionOutcome::kAborted ? loop::to_string(r.abort) : "");
  std::fprintf(out,
               "  loop: period %.0f ms, %llu cycles, overruns %llu (%llu cycles skipped); execution CPU p50 %.0f us "
               "p99 %.0f us max %.0f us, wall p50 %.0f us p99 %.0f us max %.0f us; wake-up p99 %.0f us max %.0f us\n",
               t.period_ms, static_cast<unsigned long long>(t.cycles), static_cast<unsigned long long>(t.overruns),
               static_cast<unsigned long long>(t.missed_cycles), t.exec_cpu_p50_us, t.exec_cpu_p99_us,
               t.exec_cpu_max_us, t.exec_p50_us, t.exec_p99_us, t.exec_max_us, t.wakeup_p99_us, t.wakeup_max_us);
}

}  // namespace coopnav::runner
