// D* Lite against A* (and A* against an independent Dijkstra), hand-made failure modes, and the
// incremental-work guarantee. CHAIRNAV_DSTAR_CASES sets the number of randomised cases (default
// 400) so a local run can go much deeper than CI.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "chairnav/dstar_lite.hpp"
#include "chairnav/errors.hpp"
#include "chairnav/grid.hpp"
#include "dstar_queue.hpp"

using namespace chairnav;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt2 = std::sqrt(2.0);

int env_int(const char* name, int fallback) {
  const char* s = std::getenv(name);
  return s && *s ? std::atoi(s) : fallback;
}

std::string thrown_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "<no InvalidArgument>";
}

OccupancyGrid random_grid(std::mt19937_64& rng, int rows, int cols, double density) {
  OccupancyGrid g(rows, cols);
  std::bernoulli_distribution blocked(density);
  for (auto& b : g.cells()) b = blocked(rng) ? 1 : 0;
  return g;
}

Cell random_cell(std::mt19937_64& rng, const OccupancyGrid& g) {
  return {static_cast<int>(rng() % g.rows()), static_cast<int>(rng() % g.cols())};
}

bool free_cell(const OccupancyGrid& g, const Cell& c) { return g.in_bounds(c) && !g.is_blocked(c); }

// The move rules written out independently of the library: 8-neighbour step, both cells free, a
// diagonal only with both orthogonal cells beside it free. Returns the step's cost, or -1.
double step_cost(const OccupancyGrid& g, const Cell& a, const Cell& b) {
  const int dr = b.row - a.row;
  const int dc = b.col - a.col;
  if (std::abs(dr) > 1 || std::abs(dc) > 1 || (dr == 0 && dc == 0)) return -1.0;
  if (!free_cell(g, a) || !free_cell(g, b)) return -1.0;
  if (dr != 0 && dc != 0) {
    if (!free_cell(g, {a.row + dr, a.col}) || !free_cell(g, {a.row, a.col + dc})) return -1.0;
    return kSqrt2;
  }
  return 1.0;
}

// Checks a path is start..goal, every step legal, and `cost` is the sum of its steps.
void expect_valid_path(const OccupancyGrid& g, const std::vector<Cell>& path, const Cell& start,
                       const Cell& goal, double cost) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), start);
  EXPECT_EQ(path.back(), goal);
  double sum = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double c = step_cost(g, path[k - 1], path[k]);
    ASSERT_GT(c, 0.0) << "illegal step " << to_string(path[k - 1]) << " -> " << to_string(path[k]);
    sum += c;
  }
  if (path.size() == 1) {
    EXPECT_TRUE(free_cell(g, path[0]));
  }
  EXPECT_NEAR(sum, cost, 1e-9);
}

// Independent reference for A*: textbook Dijkstra in double over step_cost(), each step scaled by
// `factor(a, b)` (1 for the unweighted rules).
double dijkstra_cost(const OccupancyGrid& g, const Cell& s, const Cell& t,
                     const std::function<double(const Cell&, const Cell&)>& factor = nullptr) {
  std::vector<double> dist(g.size(), kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[g.index(s)] = 0.0;
  open.push({0.0, g.index(s)});
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[v]) continue;
    const Cell a = g.cell_of_index(v);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const Cell b{a.row + dr, a.col + dc};
        double c = step_cost(g, a, b);
        if (c <= 0.0) continue;
        if (factor) c *= factor(a, b);
        if (d + c < dist[g.index(b)]) {
          dist[g.index(b)] = d + c;
          open.push({d + c, g.index(b)});
        }
      }
    }
  }
  return dist[g.index(t)];
}

// Plans and checks the result against A* from scratch on the planner's current grid.
void plan_and_check(DStarLite& p) {
  const std::vector<Cell> path = p.plan();
  const OccupancyGrid& g = p.grid();
  if (g.is_blocked(p.start()) || g.is_blocked(p.goal())) {
    EXPECT_TRUE(path.empty());
    EXPECT_EQ(p.path_cost(), kInf);
    return;
  }
  const GridPath ref = astar(g, p.start(), p.goal());
  if (ref.path.empty()) {
    EXPECT_TRUE(path.empty()) << "D* Lite found a path A* did not";
    EXPECT_EQ(p.path_cost(), kInf);
    return;
  }
  ASSERT_FALSE(path.empty()) << "D* Lite found no path, A* found cost " << ref.cost;
  EXPECT_NEAR(p.path_cost(), ref.cost, 1e-9);
  expect_valid_path(g, path, p.start(), p.goal(), p.path_cost());
}

OccupancyGrid grid_from(const std::vector<std::string>& rows) {
  OccupancyGrid g(static_cast<int>(rows.size()), static_cast<int>(rows[0].size()));
  for (int r = 0; r < g.rows(); ++r) {
    for (int c = 0; c < g.cols(); ++c) g.set_blocked({r, c}, rows[r][c] == '#');
  }
  return g;
}

}  // namespace

TEST(AStar, MatchesIndependentDijkstraOnRandomGrids) {
  std::mt19937_64 rng(7);
  const int cases = std::max(1, env_int("CHAIRNAV_DSTAR_CASES", 400) / 4);
  int with_path = 0;
  for (int k = 0; k < cases; ++k) {
    const int rows = 1 + static_cast<int>(rng() % 30);
    const int cols = 1 + static_cast<int>(rng() % 30);
    OccupancyGrid g = random_grid(rng, rows, cols, 0.1 * static_cast<double>(rng() % 5));
    const Cell s = random_cell(rng, g);
    const Cell t = random_cell(rng, g);
    g.set_blocked(s, false);
    g.set_blocked(t, false);
    const GridPath a = astar(g, s, t);
    const double ref = dijkstra_cost(g, s, t);
    if (std::isinf(ref)) {
      EXPECT_TRUE(a.path.empty());
      EXPECT_EQ(a.cost, kInf);
    } else {
      ++with_path;
      EXPECT_NEAR(a.cost, ref, 1e-9);
      expect_valid_path(g, a.path, s, t, a.cost);
    }
  }
  EXPECT_GT(with_path, cases / 3);
}

TEST(AStar, AnyNonzeroByteIsBlocked) {
  // A wall of assorted nonzero bytes with one gap at the bottom.
  std::vector<std::uint8_t> bytes(5 * 5, 0);
  const std::uint8_t walls[] = {2, 4, 255, 8};
  for (int r = 0; r < 4; ++r) bytes[r * 5 + 2] = walls[r];
  const OccupancyGrid g(5, 5, bytes);
  const GridPath a = astar(g, {0, 0}, {0, 4});
  expect_valid_path(g, a.path, {0, 0}, {0, 4}, a.cost);
  DStarLite p(g, {0, 0}, {0, 4});
  plan_and_check(p);
  // (0,0) -> (4,1) -> (4,3) -> (0,4): no diagonal may clip the wall's end at (3,2).
  EXPECT_NEAR(a.cost, 8 + 2 * kSqrt2, 1e-12);
}

TEST(AStar, PathsLongerThanItsCompactCountsStillComeOutExact) {
  // 70000 orthogonal steps overflow A*'s 16-bit step counts (it then searches again with full
  // costs): the wall along row 1 leaves the way up to row 0 and along it.
  const int n = 70000;
  OccupancyGrid g(3, n);
  for (int c = 1; c < n - 1; ++c) g.set_blocked({1, c});
  g.set_blocked({1, n - 1});
  const GridPath a = astar(g, {1, 0}, {0, n - 1});
  expect_valid_path(g, a.path, {1, 0}, {0, n - 1}, a.cost);
  EXPECT_NEAR(a.cost, 1 + (n - 1), 1e-9);
  // Just below the limit the compact search answers (same cost, same rules).
  const GridPath b = astar(OccupancyGrid(1, 65000), {0, 0}, {0, 64999});
  EXPECT_NEAR(b.cost, 64999, 1e-9);
  EXPECT_EQ(b.path.size(), 65000u);
}

TEST(DStarLite, OpenGridCostIsTheOctileDistance) {
  const OccupancyGrid g(30, 50);
  DStarLite p(g, {2, 3}, {20, 45});
  const auto path = p.plan();
  const double octile = (42 - 18) + 18 * kSqrt2;
  EXPECT_NEAR(p.path_cost(), octile, 1e-12);
  expect_valid_path(g, path, {2, 3}, {20, 45}, p.path_cost());
  EXPECT_NEAR(astar(g, {2, 3}, {20, 45}).cost, octile, 1e-12);
}

TEST(DStarLite, StartEqualsGoalIsAOneCellPath) {
  DStarLite p(OccupancyGrid(5, 5), {2, 2}, {2, 2});
  EXPECT_EQ(p.plan(), (std::vector<Cell>{{2, 2}}));
  EXPECT_EQ(p.path_cost(), 0.0);
  const GridPath a = astar(OccupancyGrid(5, 5), {2, 2}, {2, 2});
  EXPECT_EQ(a.path, (std::vector<Cell>{{2, 2}}));
  EXPECT_EQ(a.cost, 0.0);
  // Leaving and coming back.
  p.move_start({0, 0});
  EXPECT_NEAR((p.plan(), p.path_cost()), 2 * kSqrt2, 1e-12);
  p.move_start({2, 2});
  EXPECT_EQ(p.plan().size(), 1u);
  EXPECT_EQ(p.path_cost(), 0.0);
}

TEST(DStarLite, RejectsBadEndpointsNamingTheCell) {
  OccupancyGrid g(10, 10);
  g.set_blocked({3, 4});
  EXPECT_EQ(thrown_message([&] {
              DStarLite(g, {12, 40}, {0, 0});
            }),
            "start (12, 40) is outside the 10x10 grid");
  EXPECT_EQ(thrown_message([&] { DStarLite(g, {0, 0}, {3, 4}); }), "goal (3, 4) is blocked");
  EXPECT_EQ(thrown_message([&] { DStarLite(g, {3, 4}, {0, 0}); }), "start (3, 4) is blocked");
  EXPECT_EQ(thrown_message([&] {
              DStarLite(g, {0, 0}, {0, -1});
            }),
            "goal (0, -1) is outside the 10x10 grid");
  EXPECT_EQ(thrown_message([&] {
              astar(g, {12, 40}, {0, 0});
            }),
            "start (12, 40) is outside the 10x10 grid");
  EXPECT_EQ(thrown_message([&] { astar(g, {0, 0}, {3, 4}); }), "goal (3, 4) is blocked");

  DStarLite p(g, {0, 0}, {9, 9});
  // A bad cell anywhere in the batch rejects the whole batch, before anything changes.
  EXPECT_EQ(thrown_message([&] {
              p.update_cells({{1, 1}, {10, 0}});
            }),
            "cell (10, 0) is outside the 10x10 grid");
  EXPECT_FALSE(p.grid().is_blocked({1, 1}));
  EXPECT_EQ(thrown_message([&] {
              p.update_cells({{1, 1}, {2, 2}}, std::vector<bool>{true});
            }),
            "blocked has 1 flags for 2 cells");
  EXPECT_EQ(thrown_message([&] {
              p.move_start({-1, 2});
            }),
            "start (-1, 2) is outside the 10x10 grid");
  EXPECT_EQ(p.start(), (Cell{0, 0}));
  plan_and_check(p);
}

TEST(DStarLite, DiagonalNeedsBothSideCellsFree) {
  // 2x2 grid, (0,0) -> (1,1): sqrt(2); each side cell blocked forces the way round the other.
  DStarLite p(OccupancyGrid(2, 2), {0, 0}, {1, 1});
  EXPECT_EQ(p.plan().size(), 2u);
  EXPECT_NEAR(p.path_cost(), kSqrt2, 1e-12);
  p.update_cells({{0, 1}});
  EXPECT_EQ(p.plan(), (std::vector<Cell>{{0, 0}, {1, 0}, {1, 1}}));
  EXPECT_NEAR(p.path_cost(), 2.0, 1e-12);
  p.update_cells({{1, 0}});
  EXPECT_TRUE(p.plan().empty());
  EXPECT_EQ(p.path_cost(), kInf);
  p.update_cells({{0, 1}}, false);
  EXPECT_EQ(p.plan(), (std::vector<Cell>{{0, 0}, {0, 1}, {1, 1}}));
  p.update_cells({{1, 0}}, false);
  EXPECT_EQ(p.plan().size(), 2u);
  EXPECT_NEAR(p.path_cost(), kSqrt2, 1e-12);
}

TEST(DStarLite, DiagonalChainOfCellsIsAWall) {
  // Cells touching only at corners form a wall once corner cutting is forbidden.
  OccupancyGrid g(10, 10);
  for (int r = 0; r < 10; ++r) g.set_blocked({r, 9 - r});
  DStarLite p(g, {0, 0}, {9, 9});
  EXPECT_TRUE(p.plan().empty());
  EXPECT_TRUE(astar(g, {0, 0}, {9, 9}).path.empty());
  p.update_cells({{4, 5}}, false);
  const auto path = p.plan();
  plan_and_check(p);
  EXPECT_NE(std::find(path.begin(), path.end(), Cell{4, 5}), path.end());
}

TEST(DStarLite, OneCellWallGapClosesAndReopens) {
  const OccupancyGrid g = grid_from({
      "..........",
      ".....#....",
      ".....#....",
      ".....#....",
      ".....#....",
      ".....#....",
      ".....#....",
      "..........",
  });
  DStarLite p(g, {3, 1}, {3, 8});
  plan_and_check(p);
  // Over the top: (3,1) -> (0,4) diagonally, along row 0 through the gap to (0,6) (no cutting the
  // wall's corner), then 1 + 2 sqrt(2) down to (3,8).
  const double top = 3 + 5 * kSqrt2;
  EXPECT_NEAR(p.path_cost(), top, 1e-12);
  // Close the top gap: round the bottom, (3,1) -> (7,4) -> (7,6) -> (3,8).
  p.update_cells({{0, 5}});
  plan_and_check(p);
  EXPECT_NEAR(p.path_cost(), 5 + 5 * kSqrt2, 1e-12);
  // Close the bottom too: the goal is unreachable.
  p.update_cells({{7, 5}});
  EXPECT_TRUE(p.plan().empty());
  EXPECT_EQ(p.path_cost(), kInf);
  // Reopen a hole in the middle of the wall: a straight corridor, the best path of all.
  p.update_cells({{3, 5}}, false);
  plan_and_check(p);
  EXPECT_NEAR(p.path_cost(), 7.0, 1e-12);
  // Close it again (unreachable again), then reopen the original top gap.
  p.update_cells({{3, 5}});
  EXPECT_TRUE(p.plan().empty());
  p.update_cells({{0, 5}}, false);
  plan_and_check(p);
  EXPECT_NEAR(p.path_cost(), top, 1e-12);
}

TEST(DStarLite, EnclosedStartAndGoalReportNoPathUntilOpened) {
  OccupancyGrid g(12, 12);
  // A ring around the start (3, 3) and one around the goal (8, 8).
  for (int d = -1; d <= 1; ++d) {
    for (const Cell& c : {Cell{2, 3 + d}, Cell{4, 3 + d}, Cell{3 + d, 2}, Cell{3 + d, 4}}) {
      g.set_blocked(c);
    }
    for (const Cell& c : {Cell{7, 8 + d}, Cell{9, 8 + d}, Cell{8 + d, 7}, Cell{8 + d, 9}}) {
      g.set_blocked(c);
    }
  }
  DStarLite p(g, {3, 3}, {8, 8});
  EXPECT_TRUE(p.plan().empty());
  EXPECT_GT(p.expanded(), 0u);
  // The exhaustive search emptied the queue; planning again must cope with an empty queue.
  EXPECT_EQ(p.queue_size(), 0u);
  EXPECT_TRUE(p.plan().empty());
  EXPECT_EQ(p.expanded(), 0u);
  p.update_cells({{4, 3}}, false);  // open the start's ring
  EXPECT_TRUE(p.plan().empty());
  p.update_cells({{7, 8}}, false);  // and the goal's
  plan_and_check(p);
  EXPECT_FALSE(p.plan().empty());
  // Closing the start's ring again while a path exists.
  p.update_cells({{4, 3}});
  EXPECT_TRUE(p.plan().empty());
  p.update_cells({{3, 4}}, false);
  plan_and_check(p);
}

TEST(DStarLite, ManyAlternatingChangesStayOptimal) {
  std::mt19937_64 rng(11);
  OccupancyGrid g = random_grid(rng, 40, 40, 0.2);
  g.set_blocked({0, 0}, false);
  g.set_blocked({39, 39}, false);
  DStarLite p(g, {0, 0}, {39, 39});
  plan_and_check(p);
  // Toggle cells on the current path, and one fixed cell, many times, moving the chair now and
  // then: every answer must equal A*'s.
  const Cell fixed{20, 20};
  for (int k = 0; k < 200; ++k) {
    const std::vector<Cell> path = p.plan();
    if (path.size() > 4 && k % 2 == 0) {
      const Cell c = path[2 + rng() % (path.size() - 3)];
      if (c != p.goal()) p.update_cells({c}, true);
    }
    p.update_cells({fixed}, k % 2 == 0);
    if (k % 7 == 0 && path.size() > 2) p.move_start(path[1]);
    if (k % 13 == 0) {
      // Free a random batch so the grid does not fill up.
      std::vector<Cell> batch;
      for (int i = 0; i < 10; ++i) batch.push_back(random_cell(rng, g));
      p.update_cells(batch, false);
    }
    plan_and_check(p);
    if (HasFatalFailure() || HasNonfatalFailure()) break;
  }
}

TEST(DStarLite, BlockingStartOrGoalGivesNoPathAndRecovers) {
  const OccupancyGrid g(15, 15);
  DStarLite p(g, {1, 1}, {13, 12});
  plan_and_check(p);
  p.update_cells({{1, 1}});
  EXPECT_TRUE(p.plan().empty());
  EXPECT_EQ(p.path_cost(), kInf);
  p.update_cells({{1, 1}}, false);
  plan_and_check(p);
  p.update_cells({{13, 12}});
  EXPECT_TRUE(p.plan().empty());
  p.update_cells({{5, 5}, {5, 6}, {6, 5}});  // more changes while the goal is blocked
  EXPECT_TRUE(p.plan().empty());
  p.update_cells({{13, 12}}, false);
  plan_and_check(p);
  // Moving onto a blocked cell is accepted too (the c-space can grow under the chair).
  p.move_start({5, 5});
  EXPECT_TRUE(p.plan().empty());
  p.move_start({7, 7});
  plan_and_check(p);
}

TEST(DStarLite, PlanningAgainWithoutChangesExpandsNothing) {
  std::mt19937_64 rng(3);
  OccupancyGrid g = random_grid(rng, 60, 60, 0.25);
  g.set_blocked({0, 0}, false);
  g.set_blocked({59, 59}, false);
  DStarLite p(g, {0, 0}, {59, 59});
  const auto first = p.plan();
  const std::size_t total = p.total_expanded();
  EXPECT_EQ(total, p.expanded());
  EXPECT_EQ(p.plan(), first);
  EXPECT_EQ(p.expanded(), 0u);
  EXPECT_EQ(p.total_expanded(), total);
  EXPECT_EQ(p.plans(), 2u);
  // A change elsewhere that leaves every relevant cost as it was costs almost nothing; moving
  // along the path reuses the search completely.
  if (first.size() > 3) {
    p.move_start(first[2]);
    const auto rest = p.plan();
    EXPECT_EQ(rest, std::vector<Cell>(first.begin() + 2, first.end()));
    EXPECT_LE(p.expanded(), 1u) << "moving along the path re-expanded " << p.expanded();
  }
}

TEST(DStarLite, MatchesAStarAfterRandomUpdatesAndMoves) {
  const int cases = env_int("CHAIRNAV_DSTAR_CASES", 400);
  const int shapes[][2] = {{8, 8}, {16, 16}, {25, 40}, {40, 25}, {64, 64}, {1, 30}, {30, 2}};
  const double densities[] = {0.0, 0.1, 0.2, 0.3, 0.4};
  std::mt19937_64 rng(2024);
  int plans_with_path = 0;
  int plans_without = 0;
  for (int k = 0; k < cases; ++k) {
    const auto& shape = shapes[k % 7];
    const double density = densities[(k / 7) % 5];
    OccupancyGrid g = random_grid(rng, shape[0], shape[1], density);
    const Cell s = random_cell(rng, g);
    const Cell t = random_cell(rng, g);
    g.set_blocked(s, false);
    g.set_blocked(t, false);
    DStarLite p(g, s, t);
    SCOPED_TRACE("case " + std::to_string(k));
    plan_and_check(p);
    for (int step = 0; step < 12; ++step) {
      const std::vector<Cell> path = p.plan();
      const OccupancyGrid& cur = p.grid();
      std::vector<Cell> cells;
      const int n = 1 + static_cast<int>(rng() % 6);
      switch (rng() % 5) {
        case 0:  // block cells on the current path (the sensor's typical discovery)
        case 1:
          for (int i = 0; i < n && !path.empty(); ++i) cells.push_back(path[rng() % path.size()]);
          for (int i = 0; i < n; ++i) cells.push_back(random_cell(rng, cur));
          p.update_cells(cells, true);
          break;
        case 2: {  // free and block at once
          std::vector<bool> flags;
          for (int i = 0; i < 2 * n; ++i) {
            cells.push_back(random_cell(rng, cur));
            flags.push_back(rng() % 2 == 0);
          }
          p.update_cells(cells, flags);
          break;
        }
        case 3:  // free cells (an obstacle that went away)
          for (int i = 0; i < 3 * n; ++i) cells.push_back(random_cell(rng, cur));
          p.update_cells(cells, false);
          break;
        default:  // the chair moves: along the path, or jumps anywhere (even onto a blocked cell)
          if (!path.empty() && rng() % 3 != 0) {
            p.move_start(path[std::min<std::size_t>(path.size() - 1, 1 + rng() % 4)]);
          } else {
            p.move_start(random_cell(rng, cur));
          }
          break;
      }
      plan_and_check(p);
      (p.path_cost() < kInf ? plans_with_path : plans_without) += 1;
    }
    if (HasFatalFailure() || HasNonfatalFailure()) break;
  }
  // Both outcomes must have been exercised a good deal.
  EXPECT_GT(plans_with_path, cases * 3);
  EXPECT_GT(plans_without, cases);
}

TEST(DStarLite, SmallChangeNearTheStartRepairsFarFewerNodesThanScratch) {
  std::mt19937_64 rng(5);
  OccupancyGrid g = random_grid(rng, 400, 400, 0.2);
  const Cell s{0, 0};
  const Cell t{399, 399};
  g.set_blocked(s, false);
  g.set_blocked(t, false);
  DStarLite p(g, s, t);
  const auto path = p.plan();
  ASSERT_GT(path.size(), 20u);
  const std::size_t scratch = p.expanded();
  // The chair advances 3 cells and sees 3 new blocked cells just ahead on its path.
  p.move_start(path[3]);
  p.update_cells({path[5], path[6], path[7]});
  plan_and_check(p);
  const std::size_t repair = p.expanded();
  DStarLite fresh(p.grid(), p.start(), p.goal());
  fresh.plan();
  EXPECT_NEAR(fresh.path_cost(), p.path_cost(), 1e-9);
  EXPECT_GT(repair, 0u);
  EXPECT_LT(repair * 20, scratch) << "repair " << repair << " vs scratch " << scratch;
  EXPECT_LT(repair * 20, fresh.expanded()) << "repair " << repair << " vs " << fresh.expanded();
  std::printf("scratch %zu, fresh %zu, repair %zu\n", scratch, fresh.expanded(), repair);
}

TEST(DStarLite, IsDeterministic) {
  auto run = [] {
    std::mt19937_64 rng(9);
    OccupancyGrid g = random_grid(rng, 50, 50, 0.25);
    g.set_blocked({0, 0}, false);
    g.set_blocked({49, 49}, false);
    DStarLite p(g, {0, 0}, {49, 49});
    std::vector<std::size_t> expanded;
    std::vector<std::vector<Cell>> paths;
    for (int k = 0; k < 20; ++k) {
      paths.push_back(p.plan());
      expanded.push_back(p.expanded());
      p.update_cells({random_cell(rng, p.grid()), random_cell(rng, p.grid())});
    }
    return std::make_pair(expanded, paths);
  };
  EXPECT_EQ(run(), run());
}

TEST(DStarLite, CopiesAreIndependentPlanners) {
  DStarLite a(OccupancyGrid(10, 10), {0, 0}, {9, 0});
  a.plan();
  DStarLite b = a;
  b.update_cells({{5, 0}, {5, 1}, {5, 2}, {5, 3}, {5, 4}, {5, 5}, {5, 6}, {5, 7}, {5, 8}});
  EXPECT_NEAR((a.plan(), a.path_cost()), 9.0, 1e-12);
  EXPECT_FALSE(a.grid().is_blocked({5, 0}));
  plan_and_check(b);
  // Through the one gap at (5, 9): (0,0) -> (4,9) -> (6,9) -> (9,0).
  EXPECT_NEAR(b.path_cost(), 13.0 + 7.0 * kSqrt2, 1e-12);
  DStarLite c(OccupancyGrid(2, 2), {0, 0}, {1, 1});
  c = b;
  EXPECT_EQ(c.plan(), b.plan());
}

TEST(DStarLite, OneRowCorridor) {
  DStarLite p(OccupancyGrid(1, 10), {0, 0}, {0, 9});
  EXPECT_EQ(p.plan().size(), 10u);
  EXPECT_NEAR(p.path_cost(), 9.0, 1e-12);
  p.update_cells({{0, 5}});
  EXPECT_TRUE(p.plan().empty());
  p.move_start({0, 7});
  plan_and_check(p);
  EXPECT_NEAR(p.path_cost(), 2.0, 1e-12);
}

TEST(DStarLite, MemoryIsSixteenBytesPerCellPlusTheQueue) {
  DStarLite p(OccupancyGrid(300, 200), {0, 0}, {299, 199});
  p.plan();
  const std::size_t padded = 302 * 202;  // g and rhs also cover a one-cell border
  EXPECT_GE(p.memory_bytes(), padded * 16);
  // The queue holds at most a frontier here, far below one entry per cell.
  EXPECT_LT(p.memory_bytes(), padded * 16 + padded * 24 / 4);
}

// The queue on its own against an ordered multiset, with what the search rarely does: pushes
// below the minimum (into the current k1 class and below it), many equal keys, compaction.
namespace {

// Random pushes (k1 mostly at or above the last key taken out, as k1 = g + h, k2 = g behave),
// pops and compactions against a multiset. `max_span` bounds the k1 spread, so the number of
// distinct k1 classes alive; `pushes_in_16` is how many of 16 operations push, and one in
// 16 * `compact_every` compacts the queue (dropping a third of it), the others pop.
void check_queue_against_reference(std::mt19937_64& rng, std::int64_t max_span, int ops,
                                   unsigned pushes_in_16, unsigned compact_every, int round) {
  detail::DStarQueue q;
  using Key = std::tuple<std::int64_t, std::int64_t, int>;  // k1, k2, v
  std::multiset<Key> ref;
  const std::int64_t span = 1 + static_cast<std::int64_t>(rng() % max_span);
  std::int64_t floor = 0;
  int next_v = 0;
  std::size_t most_classes = 0;
  for (int op = 0; op < ops; ++op) {
    const unsigned what = static_cast<unsigned>(rng() % 16);
    if (what < pushes_in_16 || ref.empty()) {
      const bool below = rng() % 10 == 0;
      const std::int64_t base = below ? floor / 2 : floor;
      const std::int64_t k1 = base + static_cast<std::int64_t>(rng() % span);
      const std::int64_t k2 =
          std::min<std::int64_t>(k1, static_cast<std::int64_t>(rng() % (span + 2)));
      q.push({k1, k2}, next_v, -next_v);
      ref.insert({k1, k2, next_v});
      ++next_v;
    } else if (what < 15 || rng() % compact_every != 0) {
      const detail::DStarQueue::Item& top = q.top();
      const Key& lo = *ref.begin();
      ASSERT_EQ(q.top_k1(), std::get<0>(lo)) << "round " << round << " op " << op;
      ASSERT_EQ(top.k2, std::get<1>(lo)) << "round " << round << " op " << op;
      ASSERT_EQ(top.tag, -top.v);
      // Equal keys may come out in any order: remove the very entry returned.
      const auto it = ref.find({q.top_k1(), top.k2, top.v});
      ASSERT_NE(it, ref.end());
      floor = q.top_k1();
      ref.erase(it);
      q.pop();
    } else {
      const int parity = static_cast<int>(rng() % 3);
      q.compact([&](std::int64_t, const detail::DStarQueue::Item& e) { return e.v % 3 != parity; });
      for (auto it = ref.begin(); it != ref.end();) {
        it = std::get<2>(*it) % 3 == parity ? ref.erase(it) : std::next(it);
      }
    }
    ASSERT_EQ(q.size(), ref.size());
    ASSERT_EQ(q.empty(), ref.empty());
    if (op % 64 == 0) {
      std::set<std::int64_t> classes;
      for (const Key& k : ref) classes.insert(std::get<0>(k));
      most_classes = std::max(most_classes, classes.size());
    }
  }
  // The wide runs must really hold hundreds of classes at once, so that the class table (256
  // slots, at most half full) grows at least twice.
  if (max_span > 1000 && span > 1000) {
    EXPECT_GT(most_classes, 300u) << "round " << round;
  }
}

}  // namespace

TEST(DStarQueue, TakesKeysOutInExactOrderWhateverThePushes) {
  std::mt19937_64 rng(11);
  const int rounds = std::max(1, env_int("CHAIRNAV_DSTAR_CASES", 400) / 4);
  // Few distinct values: classes and ties are common.
  for (int round = 0; round < rounds; ++round)
    check_queue_against_reference(rng, 12, 400, 8, 1, round);
}

TEST(DStarQueue, StaysExactWithHundredsOfKeyClassesAlive) {
  std::mt19937_64 rng(12);
  const int rounds = std::max(1, env_int("CHAIRNAV_DSTAR_CASES", 400) / 40);
  // Push-heavy over wide spans: hundreds of distinct k1 alive, the class table regrowing.
  for (int round = 0; round < rounds; ++round) {
    check_queue_against_reference(rng, 20000, 8000, 12, 20, round);
  }
}

// ---- Weighted grids (CellCosts): the same guarantees with penalties near obstacles. ----

namespace {

CellCosts random_costs(std::mt19937_64& rng, const OccupancyGrid& g, double weight) {
  CellCosts costs;
  costs.weight = weight;
  costs.cost.resize(g.size());
  // Mostly smooth bands with some noise, and many exact zeros, like an inflation layer.
  for (auto& q : costs.cost) q = rng() % 3 == 0 ? 0 : static_cast<std::uint8_t>(rng() % 253);
  return costs;
}

// Independent reference: Dijkstra in double over step_cost() * (1 + w (q_a + q_b) / 504).
double weighted_dijkstra_cost(const OccupancyGrid& g, const CellCosts& costs, const Cell& s,
                              const Cell& t) {
  return dijkstra_cost(g, s, t, [&](const Cell& a, const Cell& b) {
    return 1.0 + costs.weight * (costs.cost[g.index(a)] + costs.cost[g.index(b)]) / 504.0;
  });
}

// The weighted double cost of a path (legal steps assumed checked by the caller).
double weighted_path_cost(const OccupancyGrid& g, const CellCosts& costs,
                          const std::vector<Cell>& path) {
  double sum = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double c = step_cost(g, path[k - 1], path[k]);
    EXPECT_GT(c, 0.0) << "illegal step " << to_string(path[k - 1]) << " -> " << to_string(path[k]);
    sum +=
        c * (1.0 + costs.weight *
                       (costs.cost[g.index(path[k - 1])] + costs.cost[g.index(path[k])]) / 504.0);
  }
  return sum;
}

}  // namespace

TEST(WeightedAStar, MatchesIndependentWeightedDijkstra) {
  std::mt19937_64 rng(11);
  const int cases = std::max(1, env_int("CHAIRNAV_DSTAR_CASES", 400) / 4);
  const double weights[] = {0.5, 1.0, 2.0, 10.0, 50.0};
  int with_path = 0;
  for (int k = 0; k < cases; ++k) {
    const int rows = 1 + static_cast<int>(rng() % 30);
    const int cols = 1 + static_cast<int>(rng() % 30);
    OccupancyGrid g = random_grid(rng, rows, cols, 0.1 * static_cast<double>(rng() % 4));
    const Cell s = random_cell(rng, g);
    const Cell t = random_cell(rng, g);
    g.set_blocked(s, false);
    g.set_blocked(t, false);
    const CellCosts costs = random_costs(rng, g, weights[k % 5]);
    SCOPED_TRACE("case " + std::to_string(k));
    const GridPath a = astar(g, s, t, costs);
    const double ref = weighted_dijkstra_cost(g, costs, s, t);
    if (std::isinf(ref)) {
      EXPECT_TRUE(a.path.empty());
      EXPECT_EQ(a.cost, kInf);
      continue;
    }
    ++with_path;
    ASSERT_FALSE(a.path.empty());
    EXPECT_EQ(a.path.front(), s);
    EXPECT_EQ(a.path.back(), t);
    // Fixed point rounds sqrt(2) and the penalty unit once per move kind: relative 1e-6 at most.
    EXPECT_NEAR(a.cost, ref, 1e-6 * std::max(1.0, ref));
    EXPECT_NEAR(weighted_path_cost(g, costs, a.path), ref, 1e-6 * std::max(1.0, ref));
  }
  EXPECT_GT(with_path, cases / 3);
}

TEST(WeightedAStar, ZeroPenaltiesAreTheUnweightedSearch) {
  std::mt19937_64 rng(3);
  OccupancyGrid g = random_grid(rng, 40, 40, 0.2);
  g.set_blocked({0, 0}, false);
  g.set_blocked({39, 39}, false);
  CellCosts zero;
  zero.cost.assign(g.size(), 0);
  zero.weight = 3.0;
  const GridPath a = astar(g, {0, 0}, {39, 39});
  const GridPath b = astar(g, {0, 0}, {39, 39}, zero);
  ASSERT_FALSE(a.path.empty());
  EXPECT_NEAR(a.cost, b.cost, 1e-9);
}

TEST(WeightedDStarLite, MatchesWeightedAStarAfterRandomUpdatesCostsAndMoves) {
  const int cases = env_int("CHAIRNAV_DSTAR_CASES", 400) / 2;
  const int shapes[][2] = {{8, 8}, {16, 16}, {25, 40}, {40, 25}, {1, 30}, {30, 2}};
  const double weights[] = {0.5, 1.0, 2.0, 10.0, 50.0};
  std::mt19937_64 rng(4048);
  int with_path = 0;
  int without = 0;
  for (int k = 0; k < cases; ++k) {
    const auto& shape = shapes[k % 6];
    OccupancyGrid g = random_grid(rng, shape[0], shape[1], 0.1 * static_cast<double>(k % 4));
    const Cell s = random_cell(rng, g);
    const Cell t = random_cell(rng, g);
    g.set_blocked(s, false);
    g.set_blocked(t, false);
    DStarLite p(g, s, t, random_costs(rng, g, weights[k % 5]));
    SCOPED_TRACE("case " + std::to_string(k));
    for (int step = 0; step < 12; ++step) {
      const std::vector<Cell> path = p.plan();
      const OccupancyGrid& cur = p.grid();
      const bool endpoints_free = !cur.is_blocked(p.start()) && !cur.is_blocked(p.goal());
      const GridPath ref = endpoints_free ? astar(cur, p.start(), p.goal(), p.costs()) : GridPath{};
      if (ref.path.empty()) {
        EXPECT_TRUE(path.empty()) << "D* Lite found a path A* did not";
        EXPECT_EQ(p.path_cost(), kInf);
        ++without;
      } else {
        ASSERT_FALSE(path.empty()) << "D* Lite found no path, A* found cost " << ref.cost;
        // Same fixed-point arithmetic on the same graph: the optimal costs agree exactly.
        EXPECT_EQ(p.path_cost(), ref.cost);
        EXPECT_EQ(path.front(), p.start());
        EXPECT_EQ(path.back(), p.goal());
        EXPECT_NEAR(weighted_path_cost(cur, p.costs(), path), ref.cost,
                    1e-6 * std::max(1.0, ref.cost));
        ++with_path;
      }
      std::vector<Cell> cells;
      const int n = 1 + static_cast<int>(rng() % 6);
      switch (rng() % 5) {
        case 0: {  // penalties rise or fall on the path and elsewhere (an inflation update)
          std::vector<std::uint8_t> values;
          for (int i = 0; i < 2 * n; ++i) {
            cells.push_back(i % 2 == 0 && !path.empty() ? path[rng() % path.size()]
                                                        : random_cell(rng, cur));
            values.push_back(static_cast<std::uint8_t>(rng() % 253));
          }
          p.update_costs(cells, values);
          break;
        }
        case 1:
          for (int i = 0; i < n && !path.empty(); ++i) cells.push_back(path[rng() % path.size()]);
          p.update_cells(cells, true);
          break;
        case 2:
          for (int i = 0; i < 3 * n; ++i) cells.push_back(random_cell(rng, cur));
          p.update_cells(cells, false);
          break;
        default:
          if (!path.empty() && rng() % 3 != 0) {
            p.move_start(path[std::min<std::size_t>(path.size() - 1, 1 + rng() % 4)]);
          } else {
            p.move_start(random_cell(rng, cur));
          }
          break;
      }
    }
    if (HasFatalFailure() || HasNonfatalFailure()) break;
  }
  EXPECT_GT(with_path, cases * 3);
  EXPECT_GT(without, cases / 4);
}

TEST(WeightedDStarLite, PenaltiesKeepThePathInTheMiddleOfACorridor) {
  // A 9-cell-wide corridor whose penalties fall with the distance to its walls: the path runs
  // along the middle row, at a length of exactly the corridor's.
  OccupancyGrid g(9, 40);
  CellCosts costs;
  costs.weight = 2.0;
  costs.cost.resize(g.size());
  for (int r = 0; r < 9; ++r) {
    const int d = std::min(r, 8 - r);  // 0 at the walls, 4 in the middle
    for (int c = 0; c < 40; ++c)
      costs.cost[g.index({r, c})] = static_cast<std::uint8_t>(200 - 50 * d);
  }
  DStarLite p(g, {0, 0}, {8, 39}, costs);
  const std::vector<Cell> path = p.plan();
  ASSERT_FALSE(path.empty());
  int middle = 0;
  for (const Cell& c : path) middle += c.row == 4;
  EXPECT_GE(middle, 30);
  // Unweighted, the shortest path is a staircase that never needs the middle row for long.
  DStarLite flat(g, {0, 0}, {8, 39});
  ASSERT_FALSE(flat.plan().empty());
  EXPECT_NEAR(flat.path_cost(), 31 + 8 * kSqrt2, 1e-9);
}

TEST(WeightedDStarLite, RejectsBadCostsNamingTheProblem) {
  OccupancyGrid g(4, 5);
  CellCosts c;
  c.cost.assign(g.size(), 0);
  c.cost[g.index({2, 3})] = 253;
  EXPECT_EQ(thrown_message([&] {
              DStarLite(g, {0, 0}, {3, 4}, c);
            }),
            "cost 253 of cell (2, 3) is above 252 (lethal cells are blocked cells, not costs)");
  c.cost.assign(7, 0);
  EXPECT_EQ(thrown_message([&] {
              astar(g, {0, 0}, {3, 4}, c);
            }),
            "costs has 7 values for a 4x5 grid");
  c.cost.assign(g.size(), 0);
  c.weight = std::nan("");
  EXPECT_EQ(thrown_message([&] {
              DStarLite(g, {0, 0}, {3, 4}, c);
            }),
            "costs weight must be finite, got nan");
  c.weight = -1.0;
  EXPECT_EQ(thrown_message([&] {
              DStarLite(g, {0, 0}, {3, 4}, c);
            }),
            "costs weight must be in [0, 50], got -1");
  DStarLite unweighted(g, {0, 0}, {3, 4});
  EXPECT_EQ(thrown_message([&] {
              unweighted.update_costs({{1, 1}}, {3});
            }),
            "update_costs needs a planner built with costs");
  c.weight = 1.0;
  DStarLite p(g, {0, 0}, {3, 4}, c);
  EXPECT_EQ(thrown_message([&] {
              p.update_costs({{1, 1}}, {3, 4});
            }),
            "costs has 2 values for 1 cells");
  EXPECT_EQ(thrown_message([&] {
              p.update_costs({{1, 9}}, {3});
            }),
            "cell (1, 9) is outside the 4x5 grid");
  EXPECT_EQ(thrown_message([&] {
              p.update_costs({{1, 1}}, {255});
            }),
            "cost 255 of cell (1, 1) is above 252");
  EXPECT_EQ(p.costs().cost[g.index({1, 1})], 0);
}
