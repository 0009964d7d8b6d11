#include "chairnav/sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_set>

#include "chairnav/errors.hpp"

namespace chairnav {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;

// SplitMix64: tiny, fast, and identical everywhere (std::normal_distribution is not).
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// The nearest float32 value: what a sensor_msgs/LaserScan field holds.
double to_float32(double x) { return static_cast<double>(static_cast<float>(x)); }

// Uniform in (0, 1]: never 0, so log() below stays finite.
double uniform_open0(std::uint64_t& state) {
  return (static_cast<double>(splitmix64(state) >> 11) + 1.0) * (1.0 / 9007199254740992.0);
}
}  // namespace

void SensorParams::validate() const {
  if (beams < 1) {
    throw InvalidArgument("beams must be at least 1, got " + std::to_string(beams));
  }
  // Every control step casts every beam: a count far beyond any real scanner (a few thousand
  // beams) is a typo that would stall the loop or exhaust memory, not a sensor.
  if (beams > kMaxBeams) {
    throw InvalidArgument("beams must be at most " + std::to_string(kMaxBeams) + ", got " +
                          std::to_string(beams));
  }
  require_positive(field_of_view, "field_of_view");
  if (field_of_view > kTwoPi + 1e-9) {
    throw InvalidArgument("field_of_view must be at most 2 pi, got " +
                          format_number(field_of_view));
  }
  require_positive(max_range, "max_range");
  require_non_negative(range_noise_std, "range_noise_std");
  mounting.validate("mounting");
}

RangeSensor::RangeSensor(const SensorParams& params) : params_(params) {
  params_.validate();
  const int n = params_.beams;
  const bool full_circle = params_.field_of_view >= kTwoPi - 1e-9;
  // A full circle would put the last beam on top of the first: spread n beams over 2 pi instead.
  // A LaserScan message carries the first angle and the increment as float32, so the beams are
  // cast along those values: what a bag holds is then exactly what was measured.
  if (n > 1) {
    angle_min_ = to_float32(-0.5 * params_.field_of_view);
    angle_increment_ =
        to_float32(full_circle ? params_.field_of_view / n : params_.field_of_view / (n - 1));
  }
  beam_angles_.resize(n);
  for (int i = 0; i < n; ++i)
    beam_angles_[i] = angle_min_ + static_cast<double>(i) * angle_increment_;
  reseed(params_.seed);
}

std::vector<double> RangeSensor::beam_angles() const { return beam_angles_; }

Pose2 RangeSensor::sensor_pose(const Pose2& pose) const {
  const Vec2 p = pose.transform(params_.mounting.position());
  return {p.x(), p.y(), wrap_angle(pose.theta + params_.mounting.theta)};
}

void RangeSensor::reseed(std::uint64_t seed) {
  rng_state_ = seed;
  has_spare_ = false;
  spare_ = 0.0;
}

double RangeSensor::gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2.0 * std::log(uniform_open0(rng_state_)));
  const double phi = kTwoPi * uniform_open0(rng_state_);
  spare_ = r * std::sin(phi);
  has_spare_ = true;
  return r * std::cos(phi);
}

LaserScan RangeSensor::laser_scan(const World& world, const Pose2& pose) {
  pose.validate("sensor scan pose");
  LaserScan s;
  s.angle_min = angle_min_;
  s.angle_increment = angle_increment_;
  s.range_min = 0.0;
  s.range_max = to_float32(params_.max_range);
  s.mounting = params_.mounting;
  const int n = params_.beams;
  s.ranges.resize(n);
  const Pose2 o = sensor_pose(pose);
  const bool noisy = params_.range_noise_std > 0.0;
  for (int i = 0; i < n; ++i) {
    // The direction LaserScan::to_scan gives beam i, so its hit point lies where the ray hit.
    const double angle =
        wrap_angle(o.theta + angle_min_ + static_cast<double>(i) * angle_increment_);
    const RayHit h = world.ray_cast(o.position(), angle, params_.max_range, ObstacleFilter::All);
    // One draw per beam whether it returns or not, so the noise of a beam does not depend on
    // what the other beams saw.
    const double noise = noisy ? params_.range_noise_std * gaussian() : 0.0;
    s.ranges[i] = h.hit ? to_float32(std::clamp(h.range + noise, 0.0, params_.max_range))
                        : std::numeric_limits<double>::infinity();
  }
  return s;
}

Scan RangeSensor::scan(const World& world, const Pose2& pose) {
  return laser_scan(world, pose).to_scan(pose);
}

void LaserScan::validate() const {
  require_finite(angle_min, "angle_min");
  require_finite(angle_increment, "angle_increment");
  require_non_negative(range_min, "range_min");
  require_positive(range_max, "range_max");
  if (range_min > range_max) {
    throw InvalidArgument("range_min must be at most range_max (" + format_number(range_max) +
                          "), got " + format_number(range_min));
  }
  if (ranges.size() > static_cast<std::size_t>(SensorParams::kMaxBeams)) {
    throw InvalidArgument("ranges must have at most " + std::to_string(SensorParams::kMaxBeams) +
                          " beams, got " + std::to_string(ranges.size()));
  }
  mounting.validate("mounting");
}

Scan LaserScan::to_scan(const Pose2& pose) const {
  validate();
  pose.validate("pose");
  Scan s;
  const Vec2 origin = pose.transform(mounting.position());
  s.origin = {origin.x(), origin.y(), wrap_angle(pose.theta + mounting.theta)};
  const std::size_t n = ranges.size();
  s.angles.resize(n);
  s.ranges.resize(n);
  s.hit.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double angle =
        wrap_angle(s.origin.theta + angle_min + static_cast<double>(i) * angle_increment);
    const double r = ranges[i];
    // ROS: inf, NaN and ranges outside [range_min, range_max] are no return.
    const bool ret = std::isfinite(r) && r >= range_min && r <= range_max;
    s.angles[i] = angle;
    s.hit[i] = ret;
    s.ranges[i] = ret ? r : range_max;
    if (!ret) continue;
    s.points.push_back(origin + r * Vec2(std::cos(angle), std::sin(angle)));
    s.hit_ranges.push_back(r);
    s.hit_beams.push_back(static_cast<int>(i));
  }
  return s;
}

Cell hit_cell(const Scan& scan, std::size_t k, const OccupancyGrid& grid) {
  // The range is a float32 value (LaserScan), up to 2^-24 of itself short of the surface: the
  // nudge covers that too.
  const double nudge = 1e-6 * grid.resolution() + 1.2e-7 * scan.hit_ranges[k];
  const double a = scan.angles[scan.hit_beams[k]];
  return grid.world_to_cell(scan.points[k] + nudge * Vec2(std::cos(a), std::sin(a)));
}

Scan RangeSensor::scan(const World& world, const Pose2& pose, const OccupancyGrid& grid) {
  Scan s = scan(world, pose);
  std::unordered_set<int> seen;
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const Cell c = hit_cell(s, k, grid);
    if (!grid.in_bounds(c)) continue;
    if (seen.insert(grid.index(c)).second) s.cells.push_back(c);
  }
  return s;
}

}  // namespace chairnav
