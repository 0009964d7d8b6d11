#pragma once
/// A planar range finder (a 2-D lidar on the chair) ray-cast against the true world: what lets the
/// navigator find the obstacles its prior map does not have.

#include <cstdint>
#include <vector>

#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// Range-finder parameters. The defaults describe a common indoor lidar (270 degrees, 1 degree
/// between beams, 5 m); the paper's Player/Stage laser is not specified further.
struct SensorParams {
  static constexpr int kMaxBeams = 100000;  ///< the most beams a scan may have
  int beams{271};                           ///< number of beams [-], in [1, kMaxBeams]
  double field_of_view{
      4.71238898038469};          ///< angular span, centred on the heading [rad], (0, 2 pi]
  double max_range{5.0};          ///< [m]
  double range_noise_std{0.0};    ///< std of Gaussian noise added to each hit range [m]
  Pose2 mounting{0.0, 0.0, 0.0};  ///< sensor pose in the chair's body frame [m, rad]
  std::uint64_t seed{0};          ///< seed of the range noise

  /// Throws InvalidArgument naming the first bad field.
  void validate() const;
};

/// One scan. Per-beam arrays have `beams` entries in beam order (counter-clockwise); the hit
/// arrays hold only the beams that returned.
struct Scan {
  Pose2 origin;                ///< world pose of the sensor at the scan [m, rad]
  std::vector<double> angles;  ///< world direction of each beam [rad]
  std::vector<double> ranges;  ///< measured range of each beam, max_range when nothing returned [m]
  std::vector<bool> hit;       ///< whether each beam returned
  std::vector<Vec2> points;    ///< world hit points of the returning beams [m]
  std::vector<double> hit_ranges;  ///< measured ranges of the returning beams [m]
  std::vector<int> hit_beams;      ///< beam index of each hit
  /// Grid cells marked by the hits: the cell containing each hit point, each cell once, in order
  /// of first appearance. Only in-bounds cells (a hit outside the map marks nothing). Empty when
  /// the scan was taken without a grid.
  std::vector<Cell> cells;
};

/// A laser scan in the layout of ROS sensor_msgs/LaserScan: beam i points at angle_min + i *
/// angle_increment in the sensor frame; a range that is inf, NaN or outside [range_min,
/// range_max] is no return. RangeSensor::laser_scan fills it as a ROS driver does: angles and
/// ranges are float32 values, so a scan written to a bag and read back is the same scan.
struct LaserScan {
  double angle_min{0.0};        ///< [rad]
  double angle_increment{0.0};  ///< [rad]
  double range_min{0.0};        ///< [m]
  double range_max{0.0};        ///< [m]
  std::vector<double> ranges;   ///< [m], one per beam
  Pose2 mounting;               ///< the sensor's pose in the chair's body frame [m, rad]

  /// Throws InvalidArgument naming the first bad field.
  void validate() const;
  /// The scan's returns as world hit points for a chair at `pose` [m, rad].
  Scan to_scan(const Pose2& pose) const;
};

/// The grid cell of the scan's k-th hit (k < points.size()). The exact hit point lies on the
/// obstacle's boundary (to within float32 rounding), often on a cell edge; a nudge along the beam
/// (far below any noise or resolution) puts it in the cell the obstacle occupies. May be out of the
/// grid's bounds.
Cell hit_cell(const Scan& scan, std::size_t k, const OccupancyGrid& grid);

/// A planar range finder. Each beam is cast with World::ray_cast (FCL broadphase for candidates,
/// exact ray-shape intersection) against whatever world it is given: the navigator gives it the
/// true world, known and unknown obstacles alike.
class RangeSensor {
 public:
  explicit RangeSensor(const SensorParams& params = {});

  const SensorParams& params() const { return params_; }

  /// Beam directions in the sensor frame [rad]: evenly spread over the field of view, from
  /// -fov/2 to +fov/2 inclusive; a full circle (fov = 2 pi) does not repeat its first beam. Beam i
  /// is angle_min + i * angle_increment with both rounded to float32 (LaserScan's layout).
  std::vector<double> beam_angles() const;

  /// World pose of the sensor on a chair at `pose` [m, rad].
  Pose2 sensor_pose(const Pose2& pose) const;

  /// Scans `world` (all obstacles) from a chair at `pose` as a ROS lidar driver reports it: beam i
  /// along angle_min + i * angle_increment, both float32 values; each range (noise added, clamped
  /// to [0, max_range]) rounded to float32; +inf where nothing returned; range_min 0, range_max
  /// max_range as float32. Advances the noise generator.
  LaserScan laser_scan(const World& world, const Pose2& pose);
  /// The same scan as world hit points: laser_scan(world, pose).to_scan(pose).
  Scan scan(const World& world, const Pose2& pose);
  /// The same, and marks the cells of `grid` the hits fall in (only the grid's geometry is used).
  /// A hit exactly on a cell edge marks the cell beyond it, the one the obstacle lies in.
  Scan scan(const World& world, const Pose2& pose, const OccupancyGrid& grid);

  /// Restarts the noise generator from `seed`.
  void reseed(std::uint64_t seed);

 private:
  /// A standard normal draw (Box-Muller on our own generator, so that the sequence is the same
  /// with every standard library).
  double gaussian();

  SensorParams params_;
  double angle_min_{0.0};  // float32 values, as LaserScan carries them [rad]
  double angle_increment_{0.0};
  std::vector<double> beam_angles_;
  std::uint64_t rng_state_{0};
  bool has_spare_{false};
  double spare_{0.0};
};

}  // namespace chairnav
