#pragma once
/// The navigator's picture of the world: the rasterised prior map, what the sensor has found on
/// top of it, the perceived obstacles the local planner sees, and the configuration-space grid
/// D* Lite plans on.

#include <cstdint>
#include <utility>
#include <vector>

#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/sensor.hpp"
#include "chairnav/world.hpp"

namespace chairnav {

/// Costs beyond the lethal c-space, as Nav2's inflation layer: a cell whose centre lies d [m]
/// from the nearest blocked cell's square, d beyond the inflation radius r, costs
/// round(252 exp(-scaling (d - r))) on Nav2's 0..252 scale, and nothing beyond r + radius. D* Lite
/// then prefers the middle of corridors and doors where there is room.
struct CostLayer {
  double weight{0.0};   ///< D* Lite's penalty weight (CellCosts::weight); 0: no costs at all
  double scaling{3.0};  ///< Nav2's cost_scaling_factor [1/m]
  double radius{1.0};   ///< the costs end this far beyond the inflation radius [m]
  /// Throws InvalidArgument naming the field (`prefix` + name).
  void validate(const char* prefix = "cost_") const;
};

/// Perceived map. A cell is blocked in the c-space when an obstacle overlaps it (the rasterised
/// map: no wall is ever crossed, however coarse the grid) or when its centre lies within the
/// inflation radius of a known obstacle (exact distances to the shapes) or of a sensed cell's
/// square. Sensed cells become boxes of the perceived world (or, where such a box would overlap
/// the chair, a 5 cm box at the hit point). With a `subdivision` n > 1 the boxes are those of
/// the cells n times finer per axis that the hits fall in (the raster the footprint search checks
/// collisions on: the local planners and the bumper then see the gaps it passes as wide as it
/// does); the c-space and the sensed cells stay the map's.
class PerceivedMap {
 public:
  /// The prior map of `world`'s known obstacles over `bounds` [m] at `resolution` [m/cell];
  /// `radius` [m] is the c-space inflation. With `plan` false no c-space is built (the
  /// navigator without a global planner): the c-space is then the raw map.
  PerceivedMap(const World& world, const Aabb2& bounds, double resolution, double radius, bool plan,
               const CostLayer& costs = {}, int subdivision = 1);

  const OccupancyGrid& prior() const { return raw_; }
  const OccupancyGrid& cspace() const { return cspace_; }
  const World& perceived() const { return perceived_; }
  /// The penalties of CostLayer per cell (row-major; empty without costs).
  const std::vector<std::uint8_t>& costs() const { return costs_; }
  const CostLayer& cost_layer() const { return layer_; }
  double radius() const { return radius_; }
  /// Cells the sensor found blocked that the prior map did not have, in order of discovery.
  const std::vector<Cell>& sensed_cells() const { return sensed_list_; }
  bool sensed(const Cell& c) const { return sensed_[raw_.index(c)] != 0; }
  bool prior_blocked(const Cell& c) const { return raw_.cells()[raw_.index(c)] != 0; }
  bool cspace_blocked(const Cell& c) const { return cspace_.cells()[raw_.index(c)] != 0; }

  /// The in-bounds cell nearest to `p` [m].
  Cell cell_of(const Vec2& p) const;

  /// Folds a scan taken with the chair at `pose` into the map: new sensed cells and their boxes.
  /// Returns the cells sensed for the first time.
  std::vector<Cell> add_scan(const Scan& scan, const Footprint& footprint, const Pose2& pose);
  /// Blocks the c-space around newly sensed cells; returns the c-space cells that were free
  /// before, plus `goal` itself when it is among `sensed` (news for the goal's escape lane).
  /// With costs, `raised` (if given) receives the cells whose penalty rose, each once.
  std::vector<Cell> inflate_sensed(const std::vector<Cell>& sensed, const Cell& goal,
                                   std::vector<Cell>* raised = nullptr);

 private:
  void build_cspace(const World& world);
  void build_costs();
  void stamp_costs(const Cell& blocked, std::vector<Cell>* raised);
  void add_sensed_box(const Vec2& centre, double side, const Vec2& hit, const Footprint& footprint,
                      const Pose2& pose);

  OccupancyGrid raw_;
  OccupancyGrid cspace_;
  World perceived_;
  double radius_;
  std::vector<std::pair<int, int>> kernel_;  // cells whose centre is within radius_ of (0, 0)
  CostLayer layer_;
  struct CostOffset {
    int dr, dc;
    std::uint8_t q;
  };
  std::vector<CostOffset> cost_kernel_;  // offsets within r + radius, with their penalty
  std::vector<std::uint8_t> costs_;
  std::vector<std::uint8_t> raised_mark_;  // scratch: cell already in `raised`
  std::vector<std::uint8_t> sensed_;       // per cell: a beam hit it, the prior map was free
  std::vector<Cell> sensed_list_;
  int subdivision_{1};
  OccupancyGrid fine_{1, 1};  // subdivision > 1: the finer cells that have a sensed box
};

}  // namespace chairnav
