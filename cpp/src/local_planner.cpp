// Shared parts of the local planners: the clearance helper (closed-form planar distances or the
// foundation's FCL path) and the continuous arc check.
#include "chairnav/local_planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chairnav/errors.hpp"
#include "clearance_source.hpp"
#include "planner_support.hpp"

namespace chairnav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Gap above the margin below which conservative advancement declares contact [m]: 1 mm, as the
// advancement converges only geometrically on a contact it approaches at a shallow angle.
constexpr double kContactTolerance = 1e-3;

}  // namespace

CommandWindow CommandWindow::around(const UnicycleLimits& limits, const Command& last, double dt,
                                    double max_dv, double max_dw) {
  require_positive(dt, "dt");
  // A negative or NaN comfort limit would invert the window (and let v go negative).
  detail::require_positive_or_inf(max_dv, "max_dv");
  detail::require_positive_or_inf(max_dw, "max_dw");
  require_finite(last.v, "last_command.v");
  require_finite(last.w, "last_command.w");
  const double vm = limits.max_linear_velocity, wm = limits.max_angular_velocity;
  const double v0 = std::clamp(last.v, 0.0, vm), w0 = std::clamp(last.w, -wm, wm);
  // inf * dt stays inf: an acceleration limit that is off leaves the full range.
  const double dv = std::min(limits.max_linear_acceleration * dt, max_dv);
  const double dw = std::min(limits.max_angular_acceleration * dt, max_dw);
  CommandWindow out;
  out.v_min = std::max(0.0, v0 - dv);
  out.v_max = std::min(vm, v0 + dv);
  out.w_min = std::max(-wm, w0 - dw);
  out.w_max = std::min(wm, w0 + dw);
  return out;
}

Command CommandWindow::clamp(const Command& c) const {
  return {std::clamp(c.v, v_min, v_max), std::clamp(c.w, w_min, w_max)};
}

bool CommandWindow::contains(const Command& c, double tolerance) const {
  return c.v >= v_min - tolerance && c.v <= v_max + tolerance && c.w >= w_min - tolerance &&
         c.w <= w_max + tolerance;
}

Aabb2 square_region(const Vec2& center, double radius) {
  if (!std::isfinite(radius)) return {Vec2(-kInf, -kInf), Vec2(kInf, kInf)};
  return {center - Vec2(radius, radius), center + Vec2(radius, radius)};
}

namespace detail {

double effective_margin(double margin, double current_clearance) {
  if (current_clearance > margin) return margin;
  // Already inside the margin: no closer than now (the current pose itself stays admissible).
  return std::max(0.0, std::min(margin, current_clearance - 1e-9));
}

void require_positive_or_inf(double value, const char* name) {
  if (std::isnan(value) || !(value > 0.0)) {
    throw InvalidArgument(std::string(name) + " must be positive, got " + format_number(value));
  }
}

void require_count(int value, const char* name) {
  if (value <= 0) {
    throw InvalidArgument(std::string(name) + " must be positive, got " + std::to_string(value));
  }
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------

LocalClearance::LocalClearance(const Footprint& footprint, ClearanceBackend backend)
    : footprint_(footprint), backend_(backend) {
  if (backend == ClearanceBackend::Analytic) {
    source_ = make_analytic_clearance(footprint);
  } else if (backend == ClearanceBackend::Fcl) {
    source_ = make_fcl_clearance(footprint);
  } else {
    throw InvalidArgument("clearance_backend must be analytic or fcl, got " +
                          std::to_string(static_cast<int>(backend)));
  }
}

LocalClearance::~LocalClearance() = default;
LocalClearance::LocalClearance(LocalClearance&&) noexcept = default;
LocalClearance& LocalClearance::operator=(LocalClearance&&) noexcept = default;

void LocalClearance::gather(const World& world, const Aabb2& region, const Vec2& anchor) {
  source_->gather(world, region, anchor);
}

void LocalClearance::gather_near(const World& world, const Aabb2& region, const Pose2& pose,
                                 double reach) {
  source_->gather_near(world, region, pose, reach);
}

std::size_t LocalClearance::gathered() const { return source_->gathered(); }

int LocalClearance::obstacle_index(std::size_t k) const {
  if (k >= gathered()) {
    throw InvalidArgument("gathered obstacle " + std::to_string(k) + " is out of range for " +
                          std::to_string(gathered()) + " gathered");
  }
  return source_->index(k);
}

double LocalClearance::clearance(const Pose2& pose, double cap) const {
  return source_->clearance(pose, cap);
}

DistanceResult LocalClearance::distance_to(std::size_t k, const Pose2& pose) const {
  obstacle_index(k);  // range check
  return source_->distance_to(k, pose);
}

double LocalClearance::sweep_rate(double v, double w) const {
  if (footprint_.shape() == Footprint::Shape::Circle || w == 0.0) {
    return std::abs(v) + footprint_.bounding_radius() * std::abs(w);
  }
  // Each body point (x, y) moves at the constant speed |(v - w y, w x)| along its own arc; the
  // fastest points of a rectangle are corners.
  const double x0 = footprint_.offset() - 0.5 * footprint_.length();
  const double x1 = footprint_.offset() + 0.5 * footprint_.length();
  const double y = 0.5 * footprint_.width();
  const double lateral = std::abs(v) + std::abs(w) * y;  // the corner on the outer side
  const double forward = std::abs(w) * std::max(std::abs(x0), std::abs(x1));
  return std::sqrt(lateral * lateral + forward * forward);
}

ArcCheck LocalClearance::check_arc(const Pose2& start, double v, double w, double duration,
                                   const ArcCheckOptions& options) const {
  start.validate("start");
  require_finite(v, "v");
  require_finite(w, "w");
  require_finite(duration, "duration");
  if (std::isnan(options.margin)) throw InvalidArgument("margin must not be nan");
  const double margin = options.margin;
  const double start_clearance = options.start_clearance;
  const double free_after = options.free_after;
  const int max_queries = options.max_queries;
  const double track_cap = options.track_cap;
  const bool first_contact = options.first_contact;
  const double probe_first = options.probe_first;
  const double slack = options.slack;
  ArcCheck out;
  out.time = duration;
  double d = start_clearance;
  if (std::isnan(d)) {
    d = clearance(start);
    ++out.queries;
  }
  out.min_clearance = d;
  if (d <= margin) {  // the start itself; later poses get the contact tolerance
    out.collision = true;
    out.time = 0.0;
    return out;
  }
  const double rate = sweep_rate(v, w);
  if (!(duration > 0.0) || !(rate > 0.0)) return out;
  const double t_free = std::min(duration, free_after);
  // Between checked poses the clearance may dip by up to `slack` below the margin.
  const double step_margin = margin - std::max(0.0, slack);
  double t = (d - step_margin) / rate;
  if (t >= t_free) return out;
  auto pose_at = [&](double time) { return Unicycle::step_exact(start, v, w, time); };
  // Obstacles farther than the rest of the sweep can reach cannot be hit.
  auto query = [&](double time, double until) {
    const double reach = margin + rate * (until - t) + kContactTolerance;
    const double c = clearance(pose_at(time), std::max(reach, track_cap));
    ++out.queries;
    out.min_clearance = std::min(out.min_clearance, c);
    return c;
  };
  // Probes in bisection order: a pose inside the margin anywhere on the arc proves a collision at
  // once (an arc into an obstacle is otherwise crept along in small steps), and each free probe
  // clears (d - margin) / rate on either side of itself. Probes inside a cleared stretch are
  // skipped.
  constexpr int kMaxProbes = 7;
  constexpr double kFractions[kMaxProbes] = {0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875};
  double probe_t[kMaxProbes + 1], probe_r[kMaxProbes + 1];
  int probes = 0;
  double t_end = t_free;  // search the first contact before this time
  bool contact = false;
  // The probe asked for keeps the full margin: only the start's full-margin stretch covers it.
  const bool hinted = probe_first > (d - margin) / rate && probe_first < t_free;
  if (t < 0.25 * t_free || hinted) {
    const double t_lo = t;
    for (int k = hinted ? -1 : 0; k < kMaxProbes; ++k) {
      if (out.queries + 1 >= max_queries) break;
      const double tp = k < 0 ? probe_first : t_lo + kFractions[k] * (t_free - t_lo);
      bool cleared = k >= 0 && tp <= t_lo;
      for (int i = 0; i < probes && !cleared; ++i) {
        cleared = std::abs(tp - probe_t[i]) <= probe_r[i];
      }
      if (cleared) continue;
      const double dp = query(tp, t_free);
      if (dp <= margin) {  // an exact pose: no tolerance needed
        contact = true;
        t_end = tp;
        if (!first_contact) {
          out.collision = true;
          out.time = tp;
          return out;
        }
        break;
      }
      probe_t[probes] = tp;
      probe_r[probes] = (dp - step_margin) / rate;  // +inf when nothing is within reach
      ++probes;
    }
    // Sorted by time for the sweep below (insertion sort of at most eight).
    for (int i = 1; i < probes; ++i) {
      for (int j = i; j > 0 && probe_t[j] < probe_t[j - 1]; --j) {
        std::swap(probe_t[j], probe_t[j - 1]);
        std::swap(probe_r[j], probe_r[j - 1]);
      }
    }
  }
  // Conservative advancement through what the probes left open.
  int next_probe = 0;
  while (t < t_end) {
    while (next_probe < probes && t >= probe_t[next_probe] - probe_r[next_probe]) {
      t = std::max(t, probe_t[next_probe] + probe_r[next_probe]);
      ++next_probe;
    }
    if (t >= t_end) break;
    if (out.queries >= max_queries) {
      out.collision = true;
      out.time = t;
      return out;
    }
    const double reach = margin + rate * (t_end - t) + kContactTolerance;
    d = query(t, t_end);
    if (d >= reach) break;  // includes +inf: nothing within reach
    if (d - margin <= kContactTolerance) {
      out.collision = true;
      out.time = t;
      return out;
    }
    t += (d - step_margin) / rate;
  }
  if (contact) {  // a probe found a contact and nothing before it did
    out.collision = true;
    out.time = t_end;
  }
  return out;
}

}  // namespace chairnav
