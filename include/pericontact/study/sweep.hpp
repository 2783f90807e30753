#pragma once
/// A series of loads: the curve of contact radius, pressures and the isolated reference
/// against the load (the seed's Fig. 5), by one method or both side by side.
#include <optional>
#include <string>
#include <vector>

#include "pericontact/study/solve.hpp"

namespace pericontact {

/// How a point of a sweep ended.
enum class PointStatus {
  ok,            ///< solved
  beyond_model,  ///< beyond the localization model's limit (the spots would touch)
  not_converged  ///< solved, but the solver did not converge
};
/// "ok", "beyond_model", "not_converged".
std::string to_string(PointStatus status);

/// One point of a sweep. The solutions keep their numbers but not the method's own solution
/// (grid fields, spot pressure), so that long sweeps stay small.
struct SweepPoint {
  double value = 0.0;                    ///< the swept quantity's value
  PointStatus status = PointStatus::ok;  ///< of the localization method (method both) or the one
  std::optional<Solution> localization;  ///< none for method fft, and beyond the model
  std::optional<Solution> fft;           ///< method fft or both
  PointStatus fft_status = PointStatus::ok;  ///< method both: the FFT solve's
};

struct Sweep {
  LoadQuantity quantity = LoadQuantity::load_per_indenter;
  Method method = Method::localization;
  std::vector<SweepPoint> points;
  /// Where points are beyond the model: the largest value of the quantity it carries (NaN
  /// otherwise, or where it has none).
  double largest_value = std::numeric_limits<double>::quiet_NaN();
  /// The problem's levels (sites of the basis): curve.csv has per-level columns for more than
  /// one.
  int levels = 1;
  bool map = false;  ///< a height map (no indenters)
  /// Several levels: the nominal pressure at which each enters contact (entry_loads, by the
  /// localization method, or the FFT method for method fft); empty for one level.
  std::vector<double> entry_nominal_pressure;
  double seconds = 0.0;
  /// Points beyond the localization model, and points whose solve did not converge.
  int beyond_model() const;
  int not_converged() const;
};

/// The most points one sweep solves.
inline constexpr std::size_t kMaxSweepPoints = 100000;

/// Solves `problem` at every value of `quantity` in order, each point of the localization
/// method starting from the previous contact radius. Points beyond the localization model are
/// kept as beyond_model (for a load above one found beyond it, without a solve); method both
/// solves them by the FFT method still. Every value is checked before anything is solved
/// (InputError naming the quantity and the point; key "sweep.values" for none or more than
/// kMaxSweepPoints of them). `progress` is told of each point.
Sweep sweep(const Problem& problem, LoadQuantity quantity, const std::vector<double>& values,
            const SolverOptions& options, const Progress& progress = {});

/// The curve of a sweep as columns of numbers (curve.csv): one row per point, the column names
/// in `columns`, the status of each row in `status` (and `fft_status` for method both).
struct CurveTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> status;
  std::vector<std::string> fft_status;  ///< method both only
  bool both = false;                    ///< method both: the rows have an fft_status
  /// The names of curve.csv's columns: `columns`, then "status" (and "fft_status").
  std::vector<std::string> header() const {
    std::vector<std::string> names = columns;
    names.push_back("status");
    if (both) names.push_back("fft_status");
    return names;
  }
};
/// The columns of a single-method curve, in order (the swept quantity, if not among them, is
/// added by curve_table).
const std::vector<std::string>& curve_columns();
/// The columns that method both adds after the localization method's.
const std::vector<std::string>& curve_fft_columns();
/// One row of curve_columns() for a solution; every value NaN without one.
std::vector<double> curve_row(const Solution* solution);
/// The per-level columns of a curve of `levels` levels (none for one level): for each level m
/// (1-based) in_contact_m, contact_radius_m, load_per_indenter_m, max_pressure_m,
/// centre_pressure_m, isolated_contact_radius_m, isolated_max_pressure_m,
/// independent_contact_radius_m, independent_load_per_indenter_m, and with method both
/// fft_contact_radius_m, fft_load_per_indenter_m, fft_max_pressure_m; then load_per_cell.
std::vector<std::string> curve_level_columns(int levels, bool both);
/// The whole table. Rows beyond the model hold NaN but for the swept quantity's own column.
/// Several levels: the columns of one level that mean nothing there go (the isolated indenter,
/// the relative differences, a/l, the centre and mean pressure: each level has its own), and
/// contact_radius is named mean_contact_radius (the mean over the indenters in contact). A
/// height map: the indenters' columns go, contact_radius is mean_spot_radius, and approach,
/// mean_gap and spots_per_cell are added.
CurveTable curve_table(const Sweep& sweep);

}  // namespace pericontact
