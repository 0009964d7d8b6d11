#pragma once
/// Figures of merit of one navigation run: length, time, smoothness (the paper's omega plots of
/// Figs. 5, 6 and 9, plus acceleration and jerk), safety and compute time.

#include <limits>
#include <vector>

namespace chairnav {

/// A sampled trajectory. Every array but `clearance` and `compute_time` must have the same
/// length as `t`; those two may be empty (not recorded). v and w are the commands applied from
/// each sample's time on (zero-order hold).
struct Trajectory {
  std::vector<double> t;             ///< sample times, strictly increasing [s]
  std::vector<double> x;             ///< [m]
  std::vector<double> y;             ///< [m]
  std::vector<double> theta;         ///< [rad]
  std::vector<double> v;             ///< translational velocity [m/s]
  std::vector<double> w;             ///< angular velocity [rad/s]
  std::vector<double> clearance;     ///< distance to the nearest obstacle [m]; may be empty
  std::vector<double> compute_time;  ///< planner time per control step [s]; NaN entries (samples
                                     ///< where nothing was computed) are skipped; may be empty
};

/// The figures. Derivatives are finite differences of the samples: acceleration
/// a_k = (v_{k+1} - v_k) / (t_{k+1} - t_k) at the interval midpoints, jerk the difference of two
/// successive accelerations over the distance between their midpoints. Fewer than 2 (3) samples
/// give 0 for acceleration (jerk) figures.
struct Metrics {
  double path_length{0.0};              ///< sum of the distances between successive positions [m]
  double duration{0.0};                 ///< t_last - t_first [s]
  double w_min{0.0};                    ///< [rad/s]
  double w_max{0.0};                    ///< [rad/s]
  double w_std{0.0};                    ///< population standard deviation of w [rad/s]
  double sum_abs_dw{0.0};               ///< sum of |w_{k+1} - w_k| [rad/s]
  double linear_acc_rms{0.0};           ///< [m/s^2]
  double linear_acc_max{0.0};           ///< max |dv/dt| [m/s^2]
  double linear_jerk_rms{0.0};          ///< [m/s^3]
  double linear_jerk_max{0.0};          ///< max |d2v/dt2| [m/s^3]
  double angular_acc_rms{0.0};          ///< [rad/s^2]
  double angular_acc_max{0.0};          ///< max |dw/dt| [rad/s^2]
  double angular_jerk_rms{0.0};         ///< [rad/s^3]
  double angular_jerk_max{0.0};         ///< max |d2w/dt2| [rad/s^3]
  double min_clearance{std::numeric_limits<double>::infinity()};  ///< [m]; inf when not recorded
  int replans{0};                       ///< re-plans of the global path during the run
  double compute_time_mean{0.0};        ///< mean planner time per control step [s]
  double compute_time_max{0.0};         ///< [s]
};

/// Computes the figures of `trajectory`; `replans` is passed through. Throws InvalidArgument for
/// an empty trajectory, arrays of different lengths, non-finite samples or times that do not
/// strictly increase (naming the array and the sample).
Metrics compute_metrics(const Trajectory& trajectory, int replans = 0);

}  // namespace chairnav
