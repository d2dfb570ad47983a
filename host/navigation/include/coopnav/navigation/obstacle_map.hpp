// coopnav/navigation/obstacle_map.hpp — the boxes standing on the floor and
// the wheeled robot's round footprint: where the robot may stand, which lines
// of sight a box blocks, whether a straight drive is free.
//
// Memory: a fixed array of at most kMaxObstacles boxes. collides() and
// line_of_sight() are O(obstacles); segment_free() O(length / step ×
// obstacles), bounded by the floor's size. All noexcept, no allocation:
// real-time safe.
#pragma once

#include <cstddef>

#include "coopnav/shared/fixed_vector.hpp"

namespace coopnav::navigation {

inline constexpr std::size_t kMaxObstacles = 16;

// An axis-aligned box on the floor.
struct Box {
  double x_min_m = 0, y_min_m = 0, x_max_m = 0, y_max_m = 0;
};

class ObstacleMap {
 public:
  explicit ObstacleMap(double robot_radius_m) noexcept : robot_radius_m_(robot_radius_m) {}

  bool add(const Box& box) noexcept { return boxes_.push_back(box); }  // false when kMaxObstacles are set
  std::size_t size() const noexcept { return boxes_.size(); }

  // The footprint (a disc of robot_radius_m) centred at (x, y) overlaps a box.
  bool collides(double x_m, double y_m) const noexcept;
  // The segment between the two points crosses no box.
  bool line_of_sight(double x0_m, double y0_m, double x1_m, double y1_m) const noexcept;
  // The footprint driven along the segment touches no box (sampled every
  // step_m, both ends included; at most kMaxSamples samples).
  bool segment_free(double x0_m, double y0_m, double x1_m, double y1_m, double step_m) const noexcept;

  static constexpr int kMaxSamples = 400;

 private:
  FixedVector<Box, kMaxObstacles> boxes_;
  double robot_radius_m_;
};

}  // namespace coopnav::navigation
