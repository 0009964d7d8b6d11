#pragma once
/// The move rules shared by A* and D* Lite: 8-connected moves costing 1 and sqrt(2) cells, no
/// corner cutting (a diagonal needs both orthogonal cells beside it free), octile heuristic. Both
/// searches unroll their move loops over a padded grid (padded_grid.hpp) in one fixed order, N, S,
/// W, E, NW, NE, SW, SE, which keeps them deterministic.
///
/// Costs are held as 64-bit fixed point (kOrthogonal = 2^30 units per cell). Integer costs make
/// every comparison exact, so the two planners see identical ties, the octile heuristic is exactly
/// consistent, and D* Lite's "rhs(s) == c(s, u) + g(u)" tests (Koenig & Likhachev 2002, Fig. 4) are
/// exact rather than subject to rounding. Why this loses nothing: kDiagonal = round(sqrt(2) 2^30)
/// is off by eps = 1.1e-11 cells per diagonal. Two step mixes (a, b) != (a', b') of 1s and sqrt(2)s
/// can only be ordered differently in fixed point than in exact arithmetic if their true costs
/// differ by less than q eps, q = |b - b'|; but |a - a' + q sqrt(2)| >= 1 / (3 q) for integers
/// (Pell), so that needs q > 170 000 diagonal steps. Reported costs are recomputed in double from
/// the path's step counts, so they are the exact sums of 1s and sqrt(2)s.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "chairnav/errors.hpp"
#include "chairnav/grid.hpp"

namespace chairnav::detail {

/// Fixed-point cost [2^-30 cells].
using Cost = std::int64_t;

constexpr Cost kOrthogonal = Cost{1} << 30;  ///< one cell
constexpr Cost kDiagonal = 1518500250;       ///< round(sqrt(2) * 2^30)
/// "Unreachable". Far below the int64 limit so that g + c + h + km never overflows.
constexpr Cost kInfinity = std::numeric_limits<Cost>::max() / 4;

/// Octile distance between (r0, c0) and (r1, c1): the exact obstacle-free 8-connected path cost,
/// hence an admissible and consistent heuristic.
inline Cost octile(int r0, int c0, int r1, int c1) {
  const int dr = std::abs(r0 - r1);
  const int dc = std::abs(c0 - c1);
  const int lo = dr < dc ? dr : dc;
  const int hi = dr < dc ? dc : dr;
  return static_cast<Cost>(hi - lo) * kOrthogonal + static_cast<Cost>(lo) * kDiagonal;
}

/// Throws InvalidArgument naming `what` ("start", "goal") when `cell` is outside `grid`
/// ("start (12, 40) is outside the 10x10 grid") or blocked ("goal (3, 4) is blocked").
inline void check_free_endpoint(const OccupancyGrid& grid, const Cell& cell, const char* what) {
  grid.check_in_bounds(cell, what);
  if (grid.blocked_unchecked(cell.row, cell.col)) {
    throw InvalidArgument(std::string(what) + " " + to_string(cell) + " is blocked");
  }
}

/// Cost of a cell path [cells] as the sum of its 1 and sqrt(2) steps (0 for one cell, infinity for
/// an empty path). The path is assumed valid.
inline double path_length_cells(const std::vector<Cell>& path) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  long orthogonal = 0;
  long diagonal = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const bool diag = path[k].row != path[k - 1].row && path[k].col != path[k - 1].col;
    (diag ? diagonal : orthogonal) += 1;
  }
  constexpr double kSqrt2 = 1.41421356237309504880;
  return static_cast<double>(orthogonal) + kSqrt2 * static_cast<double>(diagonal);
}

/// A fixed-point cost in cells.
inline double fixed_to_cells(Cost c) {
  return static_cast<double>(c) / static_cast<double>(kOrthogonal);
}

/// Fixed-point penalty per unit of q_u + q_v for a move of length `step`: round(step * weight /
/// 504) (see CellCosts). Rounding happens once per move kind, so all searches share it exactly.
inline Cost penalty_unit(Cost step, double weight) {
  return static_cast<Cost>(std::llround(static_cast<double>(step) * weight / 504.0));
}

/// The most a single move can cost under `weight` [2^-30 cells].
inline Cost max_move_cost(double weight) {
  return kDiagonal + penalty_unit(kDiagonal, weight) * 2 * 252;
}

/// Throws InvalidArgument when a path over every one of `cells` cells, each move at its most
/// expensive, could overflow the fixed-point sums (g + h + km must stay below kInfinity).
inline void check_cost_range(std::size_t cells, double weight) {
  if (static_cast<double>(cells) * static_cast<double>(max_move_cost(weight)) >
      static_cast<double>(kInfinity) / 4) {
    throw InvalidArgument("costs weight " + format_number(weight) + " is too large for a grid of " +
                          std::to_string(cells) + " cells (the path costs could overflow)");
  }
}

/// Costs copied into the padded layout of padded_grid.hpp (a border of zero penalties, which no
/// move reaches since the border is blocked).
inline std::vector<std::uint8_t> padded_costs(const std::vector<std::uint8_t>& cost, int rows,
                                              int cols) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(rows + 2) * (cols + 2), 0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      out[static_cast<std::size_t>(r + 1) * (cols + 2) + c + 1] =
          cost[static_cast<std::size_t>(r) * cols + c];
    }
  }
  return out;
}

}  // namespace chairnav::detail
