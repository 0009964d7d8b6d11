#include "chairnav/geometry.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "chairnav/errors.hpp"

namespace chairnav {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

double wrap_angle(double angle) {
  require_finite(angle, "angle");
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kTwoPi = 2.0 * kPi;
  // fmod keeps precision for large angles better than repeated subtraction.
  double a = std::fmod(angle + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  a -= kPi;
  // Map -pi to +pi so that the range is (-pi, pi].
  if (a <= -kPi) a += kTwoPi;
  return a;
}

double angle_difference(double to, double from) { return wrap_angle(to - from); }

Vec2 Pose2::transform(const Vec2& body_point) const {
  return transform(body_point, std::cos(theta), std::sin(theta));
}

void Pose2::validate(const char* what) const {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(theta)) {
    throw InvalidArgument(std::string(what) + " must be finite, got (" + format_number(x) + ", " +
                          format_number(y) + ", " + format_number(theta) + ")");
  }
  if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate) {
    throw InvalidArgument(std::string(what) + " must lie within +-1e6 m, got (" + format_number(x) +
                          ", " + format_number(y) + ")");
  }
}

}  // namespace chairnav
