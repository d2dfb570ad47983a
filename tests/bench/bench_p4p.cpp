// Kamata's P4P (alone, with Gauss–Newton refinement, and as the seed of the
// two-branch planar solver, planar_pose.hpp) vs OpenCV's cv::solvePnP
// SOLVEPNP_IPPE on the same noisy views of the rhombus marker: position and
// angle error distributions side by side, time per call, and the ratios.
//
// Goals (checked, exit status 1 if one is missed): at σ = 0.5 and 1.0 px the
// two-branch solver's median, p90 and p99 of position and of angle error are
// each <= IPPE's, at <= 0.5x IPPE's time per call.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/pose/kamata_p4p.hpp"
#include "coopnav/pose/planar_pose.hpp"
#include "coopnav/pose/pose_refine.hpp"
#include "coopnav/pose/rhombus_marker_model.hpp"

using namespace coopnav;
using namespace coopnav::pose;

namespace {

// 20000 views: the two solvers' figures differ by less than 1 % where both
// choose the same branch, and with 5000 views the sampling noise of a
// percentile was of that order (ratios 0.986-1.023 over view sets).
constexpr int kViews = 20000;
constexpr int kTimingViews = 2000;  // the first views, timed
constexpr int kTimingRepeats = 20;  // solvers alternated per repeat, so a change of the machine's load hits all

struct View {
  Eigen::Isometry3d T_true;
  std::array<Eigen::Vector2d, 4> px;
  // A prediction of the pose, as a tracker would give it: the truth turned by
  // kPreviousAngleDeg about a random axis and moved kPreviousOffset_m.
  Eigen::Isometry3d T_previous;
};

constexpr double kPreviousAngleDeg = 5.0;
constexpr double kPreviousOffset_m = 0.05;

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// The marker 1..3 m away, anywhere in a 640x480 image, facing the camera within 60°.
std::vector<View> make_views(const CameraIntrinsics& k, const ModelPoints& model, double sigma_px, std::mt19937& rng) {
  std::uniform_real_distribution<double> depth(1.0, 3.0), lateral(-0.3, 0.3), tilt(-60.0, 60.0), roll(-20.0, 20.0);
  std::normal_distribution<double> noise(0.0, sigma_px);
  std::vector<View> views;
  while (views.size() < static_cast<std::size_t>(kViews)) {
    const double z = depth(rng);
    Eigen::Matrix3d R_facing;
    R_facing << 1, 0, 0, 0, -1, 0, 0, 0, -1;
    View v;
    v.T_true = Eigen::Isometry3d::Identity();
    v.T_true.linear() = R_facing *
                        Eigen::AngleAxisd(deg_to_rad(tilt(rng)), Eigen::Vector3d::UnitY()).toRotationMatrix() *
                        Eigen::AngleAxisd(deg_to_rad(tilt(rng) / 2), Eigen::Vector3d::UnitX()).toRotationMatrix() *
                        Eigen::AngleAxisd(deg_to_rad(roll(rng)), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    v.T_true.translation() = Eigen::Vector3d(lateral(rng) * z, lateral(rng) * z, z);
    bool ok = true;
    for (std::size_t i = 0; i < 4 && ok; ++i) {
      ok = project(k, v.T_true * model[i], v.px[i]);
      v.px[i] += Eigen::Vector2d(noise(rng), noise(rng));
    }
    v.T_previous = v.T_true;
    v.T_previous.linear() =
        Eigen::AngleAxisd(deg_to_rad(kPreviousAngleDeg), random_unit(rng)).toRotationMatrix() * v.T_true.linear();
    v.T_previous.translation() += kPreviousOffset_m * random_unit(rng);
    if (ok) views.push_back(v);
  }
  return views;
}

struct Errors {
  std::vector<double> position_mm, angle_deg;
  int failures = 0;
  void add(const Eigen::Isometry3d& T, const Eigen::Isometry3d& T_true) {
    position_mm.push_back(1000.0 * (T.translation() - T_true.translation()).norm());
    angle_deg.push_back(rad_to_deg(Eigen::AngleAxisd(T.linear().transpose() * T_true.linear()).angle()));
  }
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

ImagePoints normalised(const CameraIntrinsics& k, const std::array<Eigen::Vector2d, 4>& px) {
  ImagePoints x;
  for (std::size_t i = 0; i < 4; ++i) x[i] = unproject(k, px[i]).head<2>();
  return x;
}

// Microseconds per call of each solver over the first kTimingViews views,
// the solvers alternated per repeat.
template <typename... Solve>
std::array<double, sizeof...(Solve)> time_per_call_us(const std::vector<View>& views, Solve&&... solve) {
  std::array<double, sizeof...(Solve)> us{};
  const std::size_t n = std::min(views.size(), static_cast<std::size_t>(kTimingViews));
  for (int r = 0; r < kTimingRepeats; ++r) {
    std::size_t s = 0;
    (
        [&] {
          const auto t0 = std::chrono::steady_clock::now();
          for (std::size_t i = 0; i < n; ++i) solve(views[i]);
          const auto t1 = std::chrono::steady_clock::now();
          us[s++] += std::chrono::duration<double, std::micro>(t1 - t0).count();
        }(),
        ...);
  }
  for (double& u : us) u /= kTimingRepeats * static_cast<double>(n);
  return us;
}

// The goal rows: value / IPPE's for each figure, and whether each is <= 1.
bool print_ratios(const char* name, const Errors& e, const Errors& ref, double us, double us_ref) {
  bool ok = true;
  std::printf("  %-22s ", name);
  const double qs[] = {0.5, 0.9, 0.99};
  const char* names[] = {"median", "p90", "p99"};
  for (int m = 0; m < 2; ++m) {
    const std::vector<double>& a = m == 0 ? e.position_mm : e.angle_deg;
    const std::vector<double>& b = m == 0 ? ref.position_mm : ref.angle_deg;
    std::printf("%s ", m == 0 ? "pos:" : "| angle:");
    for (int q = 0; q < 3; ++q) {
      const double r = percentile(a, qs[q]) / percentile(b, qs[q]);
      ok = ok && r <= 1.0;
      std::printf("%s %.3f%s  ", names[q], r, r <= 1.0 ? "" : " (MISSED)");
    }
  }
  const double rt = us / us_ref;
  ok = ok && rt <= 0.5 && e.failures <= ref.failures;
  std::printf("| time %.3f (goal <= 0.5%s)\n", rt, rt <= 0.5 ? "" : ", MISSED");
  return ok;
}

void print_row(const char* name, const Errors& e, double us) {
  std::printf(
      "  %-22s pos mm: median %7.2f  p90 %7.2f  p99 %8.2f | angle deg: median %6.2f  p90 %6.2f  p99 %7.2f | %7.2f "
      "us/call | failures %d\n",
      name, percentile(e.position_mm, 0.5), percentile(e.position_mm, 0.9), percentile(e.position_mm, 0.99),
      percentile(e.angle_deg, 0.5), percentile(e.angle_deg, 0.9), percentile(e.angle_deg, 0.99), us, e.failures);
}

}  // namespace

int main() {
  CameraIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx = k.fy = 600.0;
  k.cx = 319.5;
  k.cy = 239.5;
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const ModelPoints model = rhombus_model_points(RhombusGeometry{});
  std::vector<cv::Point3d> object;
  for (const auto& p : model) object.emplace_back(p.x(), p.y(), p.z());

  std::printf("P4P on %d noisy views of a 0.20 x 0.16 m rhombus, 1..3 m, 640x480, f = 600 px\n", kViews);
  std::mt19937 rng(42);
  bool goals_met = true, goals_previous_met = true;
  for (const double sigma : {0.5, 1.0}) {
    const std::vector<View> views = make_views(k, model, sigma, rng);
    PlanarPoseConfig planar_config;
    planar_config.vertex_sigma = sigma / k.fx;
    Errors kamata, refined, planar, planar_previous, ippe;
    PlanarPoseCounters counters, counters_previous;
    for (const View& v : views) {
      const ImagePoints x = normalised(k, v.px);
      Eigen::Isometry3d T;
      if (solve_kamata_p4p(model, x, T) != P4PStatus::kOk) {
        ++kamata.failures;
        ++refined.failures;
      } else {
        kamata.add(T, v.T_true);
        refine_pose_gauss_newton(model, x, T);
        refined.add(T, v.T_true);
      }
      PlanarPoseResult pr;
      if (solve_planar_pose(model, x, nullptr, planar_config, pr, &counters) == PlanarPoseStatus::kOk) {
        planar.add(pr.T_camera_marker, v.T_true);
      } else {
        ++planar.failures;
      }
      if (solve_planar_pose(model, x, &v.T_previous, planar_config, pr, &counters_previous) == PlanarPoseStatus::kOk) {
        planar_previous.add(pr.T_camera_marker, v.T_true);
      } else {
        ++planar_previous.failures;
      }
      std::vector<cv::Point2d> image;
      for (const auto& p : v.px) image.emplace_back(p.x(), p.y());
      cv::Vec3d rvec, tvec;
      if (!cv::solvePnP(object, image, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE)) {
        ++ippe.failures;
        continue;
      }
      cv::Matx33d R;
      cv::Rodrigues(rvec, R);
      Eigen::Isometry3d Tc = Eigen::Isometry3d::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) Tc.linear()(r, c) = R(r, c);
        Tc.translation()(r) = tvec[r];
      }
      ippe.add(Tc, v.T_true);
    }
    volatile double sink = 0.0;
    std::vector<cv::Point2d> image(4);
    const auto us = time_per_call_us(
        views,
        [&](const View& v) {
          Eigen::Isometry3d T;
          solve_kamata_p4p(model, normalised(k, v.px), T);
          sink = sink + T.translation().z();
        },
        [&](const View& v) {
          Eigen::Isometry3d T;
          const ImagePoints x = normalised(k, v.px);
          if (solve_kamata_p4p(model, x, T) == P4PStatus::kOk) refine_pose_gauss_newton(model, x, T);
          sink = sink + T.translation().z();
        },
        [&](const View& v) {
          PlanarPoseResult pr;
          solve_planar_pose(model, normalised(k, v.px), nullptr, planar_config, pr);
          sink = sink + pr.T_camera_marker.translation().z();
        },
        [&](const View& v) {
          for (std::size_t i = 0; i < 4; ++i) image[i] = cv::Point2d(v.px[i].x(), v.px[i].y());
          cv::Vec3d rvec, tvec;
          cv::solvePnP(object, image, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE);
          sink = sink + tvec[2];
        });
    const double us_kamata = us[0], us_refined = us[1], us_planar = us[2], us_ippe = us[3];
    std::printf("\n sigma = %.1f px\n", sigma);
    print_row("Kamata", kamata, us_kamata);
    print_row("Kamata + Gauss-Newton", refined, us_refined);
    print_row("Kamata + two-branch", planar, us_planar);
    print_row("two-branch, previous", planar_previous, us_planar);
    print_row("cv::solvePnP IPPE", ippe, us_ippe);
    goals_met = print_ratios("two-branch / IPPE", planar, ippe, us_planar, us_ippe) && goals_met;
    goals_previous_met =
        print_ratios("previous / IPPE", planar_previous, ippe, us_planar, us_ippe) && goals_previous_met;
    std::printf(
        "  two-branch: Kamata's branch not chosen %u, close %u, single minimum %u, started from Kamata's pose %u of "
        "%d\n",
        counters.flipped_chosen, counters.close, counters.single, counters.kamata_seeded, kViews);
    std::printf("  with a previous pose (%.0f deg, %.0f mm off the truth): decided by it %u of %d\n", kPreviousAngleDeg,
                1000.0 * kPreviousOffset_m, counters_previous.decided_by_previous, kViews);
    std::printf("  time ratio IPPE / Kamata = %.2f, IPPE / (Kamata + GN) = %.2f\n", us_ippe / us_kamata,
                us_ippe / us_refined);
  }
  std::printf("\ngoals (single frame, no previous pose) %s\n", goals_met ? "met" : "MISSED");
  std::printf("goals (with a previous pose deciding close choices) %s\n", goals_previous_met ? "met" : "MISSED");
  return goals_met ? 0 : 1;
}
