#pragma once
/// Both methods on one problem and load: how far the fast localization method is from the exact
/// periodic solution there, and which to trust.
#include <optional>
#include <string>
#include <vector>

#include "pericontact/study/solve.hpp"

namespace pericontact {

/// One quantity by both methods.
struct ComparedQuantity {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double localization = kNaN;  ///< NaN where the load is beyond the localization method
  double fft = kNaN;
  double relative_difference = kNaN;       ///< (localization - fft) / fft: the localization error
  double fft_discretisation_error = kNaN;  ///< the FFT value's own error estimate (relative)
};

/// The pressure of both methods at a point of a radial line from a spot centre.
struct PressureLinePoint {
  double r = 0.0;      ///< distance from the first indenter's centre  [length]
  double theta = 0.0;  ///< the line's direction (toward a neighbour, toward the gap)  [rad]
  double localization = 0.0;
  double fft = 0.0;
};

/// One level of a multi-level array by both methods.
struct LevelComparison {
  ComparedQuantity contact_radius, load_per_indenter, max_pressure;
  /// The nominal pressure at which the level enters contact (0 for the highest).
  ComparedQuantity entry_nominal_pressure;
};

struct Comparison {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::optional<Solution> localization;  ///< none where the load is beyond the model
  std::string localization_note;         ///< why there is none
  Solution fft;
  ComparedQuantity contact_radius, contact_area_fraction, max_pressure, load_per_indenter;
  /// Several levels: each level's figures and entry load by both methods (one per site).
  std::vector<LevelComparison> levels;
  /// Over the spot of the first indenter of the highest site, at the FFT pixel centres within
  /// the larger radius.
  double pressure_relative_l2_difference = kNaN;
  double pressure_max_difference_over_fft_peak = kNaN;
  /// Two radial lines (toward a nearest neighbour, toward the gap), 101 points each out to
  /// 1.1 times the larger radius; empty without a localization solution.
  std::vector<PressureLinePoint> pressure_lines;
  /// The method to trust here: localization where it applies and agrees with the exact
  /// solution to 0.5 % in contact radius and 2 % in peak pressure (on every level in contact);
  /// fft otherwise; none where a solve did not converge (the reason says which).
  std::optional<Method> recommendation;
  std::string reason;
  double localization_seconds = 0.0;
  double fft_seconds = 0.0;  ///< the FFT method's whole time (grid, coarse and fine solves)
};

/// Solves the problem at the load by both methods (options.method is not used). The load must be
/// one both take (load_per_indenter or nominal_pressure, as P' and pbar' become). With several
/// levels, the entry loads too (options.entry_loads). Throws InputError for a height map or
/// another load.
Comparison compare(const Problem& problem, const LoadSpec& load, const SolverOptions& options,
                   const Progress& progress = {});

}  // namespace pericontact
