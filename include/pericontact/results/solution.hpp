#pragma once
/// The results stage: one result type for both methods. Whatever solved the problem, a Solution
/// holds the contact radius and the spots of every site of the basis, the loads and pressures,
/// the real contact area, the isolated indenter under the same load, the seed's dimensionless
/// groups, the relative differences from the isolated indenter, the discretisation error where
/// there is one, and how the solve ended. The method's own solution (the spot pressure of the
/// localization method, the grid fields and spots of the FFT method) stays attached.
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/geometry/indenter.hpp"
#include "pericontact/geometry/independent_asperities.hpp"
#include "pericontact/geometry/load.hpp"
#include "pericontact/geometry/problem.hpp"
#include "pericontact/localization/localization_solver.hpp"
#include "pericontact/localization/multi_level_solver.hpp"

namespace pericontact {

/// The methods: the localization method, the exact periodic FFT solver, or both side by side
/// (sweeps; a Solution is always of one of the first two).
enum class Method { localization, fft, both };
/// "localization", "fft", "both".
std::string to_string(Method method);
/// The method called `name`. Throws InputError("method", ...) for another name.
Method method_from_string(const std::string& name);

/// How a solve ended.
enum class SolveStatus {
  converged,     ///< the load is met and the solver's tolerance reached
  not_converged  ///< the iteration limit was reached first: the last iterate is reported
};
/// "converged", "not_converged".
std::string to_string(SolveStatus status);

/// The seed's dimensionless groups (section 4); NaN where they do not apply. l is the lattice's
/// nearest-neighbour distance (the seed's pitch), R the sphere's radius.
struct DimensionlessGroups {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double a_over_l = kNaN;        ///< a / l, the contact density (spots touch at 0.5 on one site)
  double pbar_prime = kNaN;      ///< pi pbar / (2 E*)
  double p_max_prime = kNaN;     ///< pi p_max / (2 E*); NaN where the peak is unbounded
  bool sphere = false;           ///< spheres of one radius: the groups below are defined
  double a_over_R = kNaN;        ///< a' = a / R
  double l_over_R = kNaN;        ///< l' = l / R
  double P_prime = kNaN;         ///< P' = pi P / (2 E* R^2)
  double hertz_a_over_R = kNaN;  ///< Hertz's a / R at the same P
};

/// (isolated - periodic) / periodic at the same load per indenter: > 0 where the isolated
/// indenter (Hertz for spheres) gives the larger value. NaN without an isolated reference.
struct RelativeDifferences {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double contact_radius = kNaN;
  double contact_area = kNaN;  ///< of the spot areas, pi a^2
  double max_pressure = kNaN;
  double mean_pressure = kNaN;
};

/// The contact of one site of the basis (one level of a multi-level array).
struct SiteSolution {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int site = 0;             ///< index into Problem::basis
  double height = 0.0;      ///< the site's apex height h  [length]
  bool in_contact = false;  ///< whether the site's indenters touch
  /// The radius of the site's spot; the FFT method: the mean over its indenters in contact of
  /// sqrt(area / pi), each indenter's area that of its own surface. 0 out of contact  [length]
  double contact_radius = kNaN;
  double load_per_indenter = kNaN;  ///< P of each of the site's indenters; 0 out of contact
  double max_pressure = kNaN;       ///< [pressure]; NaN where unbounded, 0 out of contact
  double centre_pressure = kNaN;    ///< p at the indenter's centre; NaN where unbounded
  /// The localization method: the spread of the level's centre pressure over the direction,
  /// (max - min) / mean, a measure of the model's own error there (docs/theory.md).
  std::optional<double> centre_pressure_spread;
  /// Out of contact: the distance from the apex to the deformed surface (the FFT method: the
  /// gap field at the apex)  [length].
  std::optional<double> gap;
  /// The nominal pressure at which the site first touches (0 for the highest sites), where an
  /// entry-load study has computed it  [pressure].
  std::optional<double> entry_nominal_pressure;
  int spots = 0;      ///< the site's contact spots in the rectangular cell (the FFT method:
                      ///< the spots holding some of its surfaces; a spot joined across sites
                      ///< counts for each, and each carries the pressure on its own surface);
                      ///< the localization method: 1 in contact
  int indenters = 0;  ///< the site's indenters in that cell (the localization method: 1)
  std::optional<IsolatedReference> isolated;  ///< the site's indenter under its own P
  RelativeDifferences relative_difference;
  /// Several sites: the independent-asperity model at the same nominal pressure (isolated
  /// indenters under one rigid approach).
  std::optional<IndependentLevel> independent;
};

/// The result of solving a problem at one load, by either method.
struct Solution {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Method method = Method::localization;
  SolveStatus status = SolveStatus::converged;
  std::string message;  ///< why the solve did not converge (empty where it did)

  double contact_radius = kNaN;     ///< a; the FFT method: the indenters' mean radius (see sites)
  double load_per_indenter = kNaN;  ///< P (the mean over the basis); NaN for a height map
  double load_per_cell = kNaN;      ///< one indenter of every site; NaN for a height map
  double nominal_pressure = kNaN;   ///< pbar = N P  [pressure]
  double max_pressure = kNaN;       ///< [pressure]; NaN where unbounded (cone tip, punch edge)
  /// Where p is largest, in polar coordinates about the nearest indenter's centre; NaN for a map.
  double max_pressure_radius = kNaN;
  double max_pressure_angle = kNaN;  ///< [rad]
  double centre_pressure = kNaN;     ///< p at an indenter's centre; NaN where unbounded
  /// The localization method only: (max - min) / mean of p at r -> 0 over the direction, a
  /// measure of the model's own error (docs/theory.md).
  std::optional<double> centre_pressure_spread;
  double mean_pressure = kNaN;                ///< P / (pi a^2); NaN for a map  [pressure]
  double contact_area_fraction = kNaN;        ///< real contact area / nominal area  [-]
  std::optional<double> pixel_area_fraction;  ///< the FFT method: contact pixels / all pixels
  /// The FFT method with a hardness: the pixels at p = H / all pixels (the plastic contact).
  std::optional<double> plastic_area_fraction;
  std::optional<double> approach;     ///< the FFT method: the rigid approach  [length]
  std::optional<double> mean_gap;     ///< the FFT method: the gap's mean over the cell  [length]
  std::optional<int> spots_per_cell;  ///< the FFT method: contact spots in the rectangular cell
  /// The FFT method on a lattice: some spot holds the surfaces of more than one indenter (the
  /// grid does not resolve the crease between them).
  std::optional<bool> spots_joined;
  double touching_radius = kNaN;  ///< half the nearest indenter distance; NaN for a map
  /// The isolated indenter under the same P; none for a height map or a basis whose sites
  /// differ (each site has its own, in `sites`).
  std::optional<IsolatedReference> isolated;
  RelativeDifferences relative_difference;
  DimensionlessGroups dimensionless;
  /// The FFT method with its coarse grid solved: the relative change from it.
  std::optional<DiscretisationError> discretisation_error;
  std::vector<SiteSolution> sites;  ///< one per site of the basis; empty for a height map
  /// Several sites: the rigid approach of the independent-asperity model  [length].
  std::optional<double> independent_approach;
  /// Where the result lies outside the range in which its method was validated: what and what
  /// to do (the localization method's centre-pressure spread above kValidatedCentreSpread,
  /// spots beyond kValidatedTouching of the touching radius, spheres with a/R above
  /// kSmallSlope).
  std::vector<std::string> warnings;
  int iterations = 0;    ///< linear solves (localization) or conjugate-gradient iterations (FFT)
  double seconds = 0.0;  ///< the solve's time

  /// The method's own solution (one of the three is set).
  std::shared_ptr<const SingleLevelSolution> localization;
  std::shared_ptr<const MultiLevelSolution> multi_level;
  std::shared_ptr<const PeriodicResult> fft;

  bool converged() const { return status == SolveStatus::converged; }
};

/// The validated ranges behind Solution::warnings: the localization method's centre-pressure
/// spread, its spot radius over the touching radius (a/l = 0.46 on one level), and a/R of
/// half-space theory's small slopes.
constexpr double kValidatedCentreSpread = 0.05;
constexpr double kValidatedTouching = 0.92;
constexpr double kSmallSlope = 0.3;

/// The localization method's solution as a Solution.
Solution localization_solution(const Problem& problem, SingleLevelSolution solution);
/// The multi-level localization method's solution as a Solution (one site per level; the
/// spot figures are the mean radius over the spots in contact, the largest peak, the highest
/// level's centre pressure).
Solution localization_solution(const Problem& problem, MultiLevelSolution solution);
/// The FFT method's solution as a Solution.
Solution fft_solution(const Problem& problem, PeriodicResult result);

/// (value - reference) / reference; NaN where either is not finite or the reference is 0. The
/// relative difference of every report: isolated against periodic, localization against FFT.
double relative_difference(double value, double reference);

/// The value of `quantity` in a solution (P' and pbar' from the dimensionless groups; the
/// approach of the FFT method); NaN where it has none.
double load_quantity_value(const Solution& solution, LoadQuantity quantity);

}  // namespace pericontact
