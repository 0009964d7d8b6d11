#include "chairnav/recovery.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chairnav/errors.hpp"

namespace chairnav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxReverseSpeed = 0.2;  // [m/s]: the bound for a passenger aboard
constexpr double kAligned = 0.1;          // [rad]: a pivot toward the way-point ends here
}  // namespace

const char* to_string(RecoveryKind kind) {
  switch (kind) {
    case RecoveryKind::None:
      return "none";
    case RecoveryKind::Replan:
      return "replan";
    case RecoveryKind::Pivot:
      return "pivot";
    case RecoveryKind::Reverse:
      return "reverse";
    case RecoveryKind::Wait:
      return "wait";
  }
  return "unknown";
}

void RecoveryParams::validate() const {
  require_positive(progress_distance, "progress_distance");
  require_positive(progress_timeout, "progress_timeout");
  require_positive(after, "recovery_after");
  require_positive(reverse_speed, "reverse_speed");
  if (reverse_speed > kMaxReverseSpeed) {
    throw InvalidArgument("reverse_speed must be at most 0.2 m/s, got " +
                          format_number(reverse_speed));
  }
  require_positive(reverse_distance, "reverse_distance");
  require_positive(pivot_speed, "pivot_speed");
  require_positive(wait, "recovery_wait");
}

Recovery::Recovery(const RecoveryParams& p, const Footprint& footprint, double dt)
    : params_(p), footprint_(footprint), dt_(dt) {
  params_.validate();
}

void Recovery::observe(double remaining, double t) {
  if (remaining <= best_ - params_.progress_distance) {
    best_ = remaining;
    progress_time_ = t;
  }
}

bool Recovery::stuck(double t) const { return t - progress_time_ >= params_.progress_timeout; }

bool Recovery::due(double t) const {
  return params_.enabled && active_ == RecoveryKind::None &&
         t - std::max(progress_time_, last_end_) >= params_.after;
}

RecoveryKind Recovery::start(double t) {
  static constexpr RecoveryKind kCycle[] = {RecoveryKind::Replan, RecoveryKind::Pivot,
                                            RecoveryKind::Reverse, RecoveryKind::Wait};
  RecoveryKind kind = kCycle[cycle_ % 4];
  ++cycle_;
  if (kind == RecoveryKind::Reverse && !params_.allow_reverse) {
    kind = kCycle[cycle_ % 4];
    ++cycle_;
  }
  active_ = kind;
  started_ = t;
  turned_ = 0.0;
  pivot_dir_ = 0.0;
  backed_ = 0.0;
  ++count_;
  ++tried_[static_cast<int>(kind)];
  return kind;
}

RecoveryKind Recovery::start(double t, const Vec2& at) {
  const RecoveryKind kind = start(t);
  if (kind == RecoveryKind::Replan) {
    if (have_spot_ && (at - spot_).norm() <= kLoopLeave) {
      ++loops_;
    } else {
      have_spot_ = true;
      spot_ = at;
      loops_ = 0;
    }
  }
  return kind;
}

bool Recovery::start_reverse(double t) {
  if (!params_.enabled || !params_.allow_reverse) return false;
  if (active_ != RecoveryKind::None) end(t);
  active_ = RecoveryKind::Reverse;
  started_ = t;
  backed_ = 0.0;
  ++count_;
  ++tried_[static_cast<int>(RecoveryKind::Reverse)];
  return true;
}

void Recovery::moved_to(const Vec2& at) {
  if (have_spot_ && (at - spot_).norm() > kLoopLeave) {
    have_spot_ = false;
    loops_ = 0;
  }
}

void Recovery::end(double t) {
  if (active_ == RecoveryKind::Reverse && backed_ > 0.0) ++reversals_;
  active_ = RecoveryKind::None;
  last_end_ = t;
}

bool Recovery::free_after(const Pose2& pose, const Command& cmd, const World& perceived) const {
  // The exact arc, unclamped (a reverse command is negative): the whole outline at the next pose,
  // and halfway, must keep off every perceived obstacle.
  const Pose2 half = Unicycle::step_exact(pose, cmd.v, cmd.w, 0.5 * dt_);
  const Pose2 next = Unicycle::step_exact(pose, cmd.v, cmd.w, dt_);
  return !perceived.collides(footprint_, half) && !perceived.collides(footprint_, next);
}

bool Recovery::command(const Pose2& pose, const Vec2& waypoint, const std::vector<Vec2>& past,
                       const World& perceived, double t, Command& out) {
  switch (active_) {
    case RecoveryKind::None:
    case RecoveryKind::Replan:
      end(t);
      return false;
    case RecoveryKind::Wait:
      if (t - started_ >= params_.wait) {
        end(t);
        return false;
      }
      out = {0.0, 0.0};
      return true;
    case RecoveryKind::Pivot: {
      const Vec2 d = waypoint - pose.position();
      const double error =
          d.norm() > 1e-9 ? angle_difference(std::atan2(d.y(), d.x()), pose.theta) : 0.0;
      if (turned_ >= kPi || (pivot_dir_ == 0.0 && std::abs(error) < kAligned) ||
          (pivot_dir_ != 0.0 && error * pivot_dir_ <= kAligned)) {
        end(t);
        return false;
      }
      if (pivot_dir_ == 0.0) pivot_dir_ = error >= 0.0 ? 1.0 : -1.0;
      const double rate = std::min(params_.pivot_speed, std::abs(error) / dt_);
      Command c{0.0, pivot_dir_ * rate};
      if (!free_after(pose, c, perceived)) {
        // No room that way: the other way round, once; else the pivot is over.
        c.w = -c.w;
        if (turned_ > 0.0 || !free_after(pose, c, perceived)) {
          end(t);
          return false;
        }
        pivot_dir_ = -pivot_dir_;
      }
      turned_ += std::abs(c.w) * dt_;
      out = c;
      return true;
    }
    case RecoveryKind::Reverse: {
      if (backed_ == 0.0) {
        // The point reverse_distance back along the recent trajectory (its forward part).
        double along = 0.0;
        reverse_target_ = pose.position();
        for (std::size_t k = past.size(); k-- > 1 && along < params_.reverse_distance;) {
          along += (past[k] - past[k - 1]).norm();
          reverse_target_ = past[k - 1];
        }
        if (along < 0.05) {
          // No trajectory to back along (a run that starts cornered, facing an obstacle):
          // straight back, the rear outline checked like any reverse.
          reverse_target_ = pose.position() - params_.reverse_distance *
                                                  Vec2(std::cos(pose.theta), std::sin(pose.theta));
        }
      }
      const Vec2 to = reverse_target_ - pose.position();
      if (backed_ >= params_.reverse_distance || to.norm() < 0.05) {
        end(t);
        return false;
      }
      // Steer the rear toward the target: the rear points along theta + pi.
      const double error = angle_difference(std::atan2(to.y(), to.x()), pose.theta + kPi);
      Command c{-params_.reverse_speed,
                std::clamp(2.0 * error, -params_.pivot_speed, params_.pivot_speed)};
      if (!free_after(pose, c, perceived)) {
        c.w = 0.0;  // straight back, if that has room
        if (!free_after(pose, c, perceived)) {
          end(t);
          return false;
        }
      }
      backed_ += params_.reverse_speed * dt_;
      reversed_ += params_.reverse_speed * dt_;
      out = c;
      return true;
    }
  }
  return false;
}

std::string Recovery::summary() const {
  auto part = [](int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::string s =
      part(tried_[1], "re-plan", "re-plans") + ", " + part(tried_[2], "pivot", "pivots");
  if (params_.allow_reverse) s += ", " + part(tried_[3], "reverse", "reverses");
  s += ", " + part(tried_[4], "wait", "waits");
  return s;
}

}  // namespace chairnav
