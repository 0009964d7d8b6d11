#pragma once
/// Footprint-aware Hybrid-A* search (Dolgov, Thrun, Montemerlo & Diebel 2010, "Path planning for
/// autonomous vehicles in unknown semi-structured environments") for a differential-drive chair:
/// the whole rectangle (or circle) is checked against the raw occupancy grid, so the search finds
/// out whether the chair can really pass a gap or turn into a door that the disc-shaped global
/// planner (D* Lite on the inflated grid) only assumes it can.
///
/// Units: metres, radians, seconds. Poses are those of the drive axle (Pose2).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "chairnav/footprint.hpp"
#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"

namespace chairnav {

/// Settings of FootprintSearch. Every field has a default; validate() names the first bad one.
struct FootprintSearchParams {
  int headings{72};                ///< heading bins over a full turn (bin width 2 pi / headings)
  int max_expansions{200000};      ///< work cap: plan() gives up after this many expansions
  double step{0.0};                ///< primitive length [m]; 0: sqrt(2) * grid resolution
  double min_turning_radius{0.0};  ///< [m] arcs tighter than this are left out (0: all)
  int max_arc_bins{1};             ///< arcs turn by 1..max_arc_bins heading bins per step
  double turn_cost{0.2};           ///< an arc costs step * (1 + turn_cost) [-]
  double pivot_cost{0.03};         ///< cost of one pivot step (one heading bin) [m-equivalent]
  /// Keeping off obstacles where there is room (the footprint search's answer to Nav2's
  /// inflation costs): a motion ending where the footprint's centre is less than
  /// clearance_ref beyond its half width (a disc: its radius) from the nearest blocked cell
  /// costs up to clearance_cost times its length more, in proportion to how much less [-].
  /// 0: shortest paths, hugging walls at the sweep margin.
  double clearance_cost{1.0};
  double clearance_ref{0.3};  ///< [m]
  /// A softer margin for the corners, which the centre's distance above does not see: a motion
  /// ending where the footprint grown by soft_margin [m] meets a blocked cell costs soft_cost
  /// times its length more [-]. Where there is room the path keeps the corners that far off
  /// (room for the chair's tracking error); in a gap narrower than that it still passes, at
  /// sweep_margin. 0 cost: off.
  double soft_margin{0.05};
  double soft_cost{1.0};
  double goal_tolerance{0.3};  ///< [m] the axle must end this close to the goal point
  /// [m] side of the square search box, centred on the start-goal midpoint (grown to contain both
  /// with the chair's bounding radius around them, clipped to the grid). The axle never leaves it.
  double window{10.0};
  /// [m] extra clearance the search keeps around the footprint, so that checking poses a little
  /// apart along a motion proves the whole swept motion free (see plan()). Must be positive.
  double sweep_margin{0.02};
  /// Getting out of a tight spot: when the start pose is itself closer than sweep_margin to a
  /// blocked cell (a chair that the safety stop halted by a jamb), motions that begin within
  /// escape_distance [m] of the start are checked at escape_margin [m] instead, their poses
  /// spaced to match, so the search can plan the chair out where it stands; elsewhere the sweep
  /// margin holds. 0 < escape_margin <= sweep_margin (equal: off).
  double escape_margin{0.005};
  double escape_distance{0.3};
  /// f = g + weight * h: 1 is plain A* (least cost, slow: the 2-D heuristic knows nothing of
  /// turning); the default 1.3 expands about 20 times fewer nodes for paths a few % longer.
  double heuristic_weight{1.3};
  /// Every this many expansions (and at the start) try the analytic shot: pivot to face the goal,
  /// then drive straight to it. 0: off.
  int shot_interval{10};
  /// The grid given to set_grid() is this many times finer per axis than the search lattice:
  /// collisions are checked on it (a cell blocked where an obstacle overlaps loses up to a cell
  /// of every gap on each side, so a finer raster passes gaps a coarse one closes), while the
  /// states, the heuristic and fits_some_heading() live on cells `collision_subdivision` times
  /// coarser, which keeps the search as fast. 1: one grid for both.
  int collision_subdivision{1};

  /// Throws InvalidArgument naming the first bad field (NaN, negative, out of range).
  void validate() const;
};

/// What FootprintSearch::plan() found.
struct FootprintPath {
  bool found{false};  ///< a collision-free path to the goal region exists and is in `poses`
  /// Empty when found; otherwise one of "start pose collides", "start pose has no free motion:
  /// ...", "goal region has no free pose", "exhausted: no way through", "expansion cap N
  /// reached".
  std::string reason;
  /// Not found because of where the search starts ("start pose collides", "start pose has no
  /// free motion"): a verdict about the start pose on the raster, not about a way to the goal.
  bool pinned{false};
  /// Axle poses start..goal [m, rad]: the start, then one pose per motion primitive (a straight
  /// or arc of about `step`, or a one-bin pivot on the spot). Empty when not found.
  std::vector<Pose2> poses;
  double cost{0.0};          ///< path cost [m-equivalent]: length, arc and pivot costs
  std::size_t expanded{0};   ///< search nodes expanded
  double compute_time{0.0};  ///< wall time of plan() [s]
};

/// Hybrid-A* for a footprint over a raw occupancy grid.
///
/// Motion primitives from a pose at heading bin k (all forward, no reverse): a straight of length
/// `step`, arcs of length `step` turning left or right by 1..max_arc_bins bins (radius
/// step / (n * bin width) >= min_turning_radius), and pivots on the spot by one bin either way.
/// Headings stay exactly on the bins (the start heading is first pivoted to its nearest bin);
/// positions are continuous, and a (cell, heading bin) keeps the cheapest pose that reached it.
///
/// Collision checks are exact-conservative: a footprint overlaps a blocked cell when the closed
/// polygon meets the closed cell square (touching counts), computed row by row (the polygon's
/// extent in each cell row against per-row counts of blocked cells) behind a Euclidean distance
/// transform that accepts or rejects most poses at once. Along a motion the search checks the
/// footprint grown by `sweep_margin` at poses close enough that no point of the chair moves more
/// than 2 * sweep_margin between two of them, which proves every intermediate pose free (near a
/// start that is already within sweep_margin of an obstacle, escape_margin takes its place).
///
/// The heuristic is a 2-D Dijkstra from the goal region over the window's cells whose centre fits
/// the footprint at some heading bin (fits_some_heading, computed lazily and cached), or the
/// caller's cost-to-go; states whose cell it cannot reach are kept (ordered last), so "exhausted:
/// no way through" means the lattice has no way, not that the heuristic found none.
///
/// Not thread-safe: plan() and the const queries reuse mutable scratch buffers (no allocation per
/// expansion once they have grown). Deterministic: the same inputs give the same path.
class FootprintSearch {
 public:
  /// Throws InvalidArgument for bad params.
  explicit FootprintSearch(const Footprint& footprint, const FootprintSearchParams& params = {});

  /// The raw occupancy grid (a cell is blocked where an obstacle overlaps it; not inflated).
  /// Builds the distance transform and the per-row blocked counts once; outside the grid counts
  /// as blocked.
  /// With collision_subdivision n > 1 its rows and columns must be multiples of n (else
  /// InvalidArgument): the lattice (grid()) is that grid coarsened n x n, a cell blocked when any
  /// of its n x n is.
  void set_grid(const OccupancyGrid& obstacles);
  /// Newly blocked cells (a sensor's hits): updates the grid and everything cached. Blocking only;
  /// an out-of-grid cell throws InvalidArgument (and nothing changes).
  /// The cells are those of the collision grid (collision_grid(); grid() when n = 1).
  void update_cells(const std::vector<Cell>& cells);

  /// True iff the footprint at `pose`, grown by `margin` [m], overlaps a blocked cell square
  /// (closed sets) or leaves the grid. Exact-conservative: never false for an overlapping pose.
  bool collides(const Pose2& pose, double margin = 0.0) const;
  /// Whether some heading bin k (heading k * 2 pi / headings) places the footprint with its axle
  /// at the centre of cell `c` collision-free. Throws InvalidArgument for a cell outside the grid.
  bool fits_some_heading(const Cell& c) const;

  /// Hybrid-A* from `start` to any pose whose axle lies within goal_tolerance of `goal` [m]
  /// (heading free). `heuristic` (optional): cost-to-go [m] per grid cell, row-major, size
  /// rows * cols, +inf for unreachable; the search uses max(heuristic, straight-line bound).
  /// Throws InvalidArgument before set_grid(), for a non-finite start or goal, or a heuristic of
  /// the wrong size.
  FootprintPath plan(const Pose2& start, const Vec2& goal,
                     const std::vector<float>* heuristic = nullptr) const;
  /// The same with every motion checked at escape_margin instead of sweep_margin: the last
  /// word before a navigator says no way exists (sweep_margin is a berth, not a proof; a gap
  /// certified at 2 cm loses up to a raster cell to each side's rasterisation).
  FootprintPath plan_tight(const Pose2& start, const Vec2& goal) const;

  /// plan() in slices, so that a control loop can give a long search a bounded share of each
  /// period (about 3 us per expansion here; a capped search of 200 000 takes over half a second):
  /// begin() sets the search up (and ends it at once for a start or goal plan() refuses at
  /// once); resume(budget) expands at most `budget` more nodes and returns true once the search
  /// has ended; take() hands over its result. Run to its end in one slice or many, it expands the
  /// same nodes in the same order as plan() and finds the same path, on an unchanged grid. Cells
  /// blocked by update_cells() between slices count from the next expansion on (nodes already
  /// expanded are not checked again: check the path taken against the grid). Any plan() or
  /// plan_tight() drops a search begun here (they share the search state). Throws as plan().
  void begin(const Pose2& start, const Vec2& goal, const std::vector<float>* heuristic = nullptr);
  /// plan_tight() in slices, as begin().
  void begin_tight(const Pose2& start, const Vec2& goal);
  /// Throws InvalidArgument when no search was begun (or it was taken or dropped).
  bool resume(std::size_t budget);
  /// Whether a search was begun and not yet taken or dropped (it may have ended).
  bool searching() const { return job_.active; }
  /// Throws InvalidArgument unless a search begun has ended (resume() returned true).
  FootprintPath take();
  /// Drops a search begun.
  void cancel() { job_.active = false; }

  const Footprint& footprint() const { return footprint_; }
  const FootprintSearchParams& params() const { return params_; }
  /// The grid with every update applied (throws InvalidArgument before set_grid()).
  /// That is the lattice: the grid of fits_some_heading() and of plan()'s heuristic.
  const OccupancyGrid& grid() const;
  /// The raster collisions are checked on, with every update applied (grid() when n = 1).
  const OccupancyGrid& collision_grid() const;
  bool has_grid() const { return has_grid_; }

 private:
  // A motion primitive: its heading change [bins], cost and the poses checked along it, in the
  // frame of its start pose (per heading bin, rotated into the world: dx, dy, cos, sin).
  struct Sample {
    double dx, dy, c, s;
  };
  struct Primitive {
    int dk{0};
    double cost{0.0};
    double length{0.0};  // [m], 0 for a pivot
    int samples{0};
    double margin{0.0};         // [m] the sweep margin its samples are spaced for
    std::vector<Sample> world;  // [k * samples + i], the last one is the end pose
  };
  struct Node {
    double x, y, g;
    std::int32_t parent;
    std::int32_t bin;
    bool closed;
  };
  struct QueueEntry {
    double f, g;
    std::int32_t node;
  };

  // Footprint geometry in the body frame (axle at the origin), grown by `margin` [m].
  bool hits(double x, double y, double c, double s, double margin) const;
  bool hits_rows(double x, double y, double c, double s, double margin) const;
  // Distance-field shortcuts only: 1 collides, 0 free, -1 cannot tell.
  int quick_check(double x, double y, double c, double s, double margin) const;
  bool fits_heading_at(int row, int col, int k) const;  // lattice cell, heading bin
  bool fits_uncached(int row, int col) const;
  bool fits_cell(int row, int col) const;  // cached, unchecked
  void build_primitives();
  void build_masks();
  void compute_distance_field();
  void compute_row_counts(int row);
  double edt_at(double x, double y) const;  // [m]; -1 outside the padded grid
  // The clearance penalty of a motion of `length` [m] ending at (x, y) heading bin k.
  double clearance_penalty(double x, double y, int k, double length) const;
  bool blocked_in_row(int row, int c0, int c1) const;
  bool sweep_free(double x, double y, int k, const Primitive& p) const;
  Primitive make_primitive(int dk, double length, double cost, double margin) const;
  bool try_shot(const Node& from, const Vec2& goal, double& cost) const;

  Footprint footprint_;
  FootprintSearchParams params_;
  double bin_{0.0};            // heading bin width [rad]
  double centre_offset_{0.0};  // the footprint's centre ahead of the axle [m]
  double half_width_{0.0};     // its half width (a disc: its radius) [m]
  double step_{0.0};           // primitive length [m]
  std::vector<double> cos_;    // per heading bin
  std::vector<double> sin_;
  // Straight, arcs, then the pivots by +1 and -1 bin (last two), at sweep_margin; the same set
  // at escape_margin.
  std::vector<Primitive> primitives_;
  std::vector<Primitive> escape_primitives_;
  // The one-bin pivot of `set` turning by `dir` (+1 counter-clockwise, -1 clockwise).
  static const Primitive& pivot_of(const std::vector<Primitive>& set, int dir) {
    return set[set.size() - (dir > 0 ? 2 : 1)];
  }

  // plan() and plan_tight(): `tight_everywhere` checks every motion at escape_margin.
  FootprintPath search(const Pose2& start, const Vec2& goal, const std::vector<float>* heuristic,
                       bool tight_everywhere) const;
  // The search's state between slices: the window, how the start escapes, the result so far
  // (the nodes and queue are the scratch buffers below).
  struct Job {
    bool active{false};
    bool done{false};
    Pose2 start{};
    Vec2 goal{0.0, 0.0};
    int wc0{0}, wc1{0}, wr0{0}, wr1{0}, wcols{1}, wrows{1};  // window [lattice cells]
    bool tight{false};    // motions near the start are checked at escape_margin
    double escape2{0.0};  // how near [m^2]
    FootprintPath out;
  };
  // Set-up (the goal region, the heuristic, the roots); ends the job at once when it must.
  void start_job(const Pose2& start, const Vec2& goal, const std::vector<float>* heuristic,
                 bool tight_everywhere) const;
  bool run_job(std::size_t budget) const;        // true once the job has ended
  long long job_cell(double x, double y) const;  // window cell index, -1 outside
  void settle(long long cell) const;             // the lazy 2-D Dijkstra up to `cell`
  double h_of(double x, double y, long long cell) const;
  void push(double x, double y, int k, double g, std::int32_t parent) const;
  mutable Job job_;

  bool has_grid_{false};
  OccupancyGrid grid_{1, 1};
  double res_{1.0};
  // Distance from each cell centre to the nearest blocked cell centre [m] over the grid padded by
  // one blocked ring ((rows + 2) x (cols + 2)), capped at cap_ (incremental updates stay exact).
  std::vector<float> edt_;
  double cap_{0.0};
  // Per row: blocked cells in columns [0, c) at [row * (cols + 1) + c].
  std::vector<std::int32_t> row_counts_;
  // Per heading bin: the collision-raster rows (drow, dcol0, dcol1) the footprint overlaps with
  // its axle at a lattice cell's centre, relative to the lattice cell's first raster cell (exact:
  // the raster is translation invariant by whole lattice cells).
  struct Span {
    int drow, dcol0, dcol1;
  };
  std::vector<std::vector<Span>> masks_;
  // The search lattice: grid_ coarsened sub_ x sub_ (a copy of it when sub_ is 1).
  OccupancyGrid lattice_{1, 1};
  double lres_{1.0};
  int sub_{1};
  mutable std::vector<std::uint8_t> fits_;  // 0 unknown, 1 fits, 2 does not
  mutable int fit_hint_{0};

  // Search scratch, grown as needed and reused.
  mutable std::vector<Node> nodes_;
  mutable std::vector<QueueEntry> heap_;
  mutable std::vector<std::int32_t> state_node_;
  mutable std::vector<std::uint32_t> state_stamp_;
  mutable std::uint32_t stamp_{0};
  mutable std::vector<float> h2d_;
  mutable std::vector<std::pair<float, std::int32_t>> dijkstra_heap_;
  mutable std::vector<Pose2> shot_;
};

}  // namespace chairnav
