#pragma once
/// The table of a family of runs (`--set KEY=V1,V2,...`): one row per run with the values of the
/// varied keys, the run's status and the headline results of its study, written as family.csv
/// at the family's folder. The results are those a design reads off each run: the contact
/// radius, the real contact area fraction, the peak pressure and the load (and each level's,
/// with several levels), the stresses' maxima and the yield onset, both methods' values.
#include <string>
#include <utility>
#include <vector>

#include "pericontact/io/case_family.hpp"

namespace pericontact {

struct Solution;
struct Comparison;
struct StressReport;
struct Sweep;

/// One result of a run: a column name of family.csv and its value (NaN: none).
struct Headline {
  std::string name;
  double value;
};

/// A solution's headline results: contact_radius (mean_contact_radius with several levels,
/// mean_spot_radius for a height map), contact_area_fraction, max_pressure, load_per_indenter,
/// nominal_pressure, a_over_l; the FFT method adds approach, mean_gap, spots_per_cell and the
/// estimated relative error of the radius; several levels add in_contact_m, contact_radius_m,
/// load_per_indenter_m and max_pressure_m for every level m (1-based).
std::vector<Headline> headline(const Solution& solution);
/// Both methods' radius, area fraction, peak and load (<name>_localization, <name>_fft,
/// <name>_difference), and each level's radius by both.
std::vector<Headline> headline(const Comparison& comparison);
/// The solution's headline, then tau_max and von_mises (the largest and its depth) and, where it
/// was computed, yield_nominal_pressure.
std::vector<Headline> headline(const StressReport& report);
/// The sweep's points, how many are beyond the model and how many did not converge (each run's
/// curve is in its own curve.csv).
std::vector<Headline> headline(const Sweep& sweep);

class FamilyTable {
 public:
  struct Row {
    std::vector<std::string> values;  ///< one per varied key, as written (quotes dropped)
    std::string folder;               ///< the run's sub-folder
    std::string status;               ///< ok, not_converged, beyond_model, input_error or failed
    int exit_code = 0;
    std::vector<Headline> results;  ///< empty where the run gave none
  };

  /// Adds a run (its varied keys must be those of the first run added).
  void add(const CaseRun& run, std::string status, int exit_code, std::vector<Headline> results);

  const std::vector<std::string>& keys() const { return keys_; }
  const std::vector<Row>& rows() const { return rows_; }
  /// Every result column, in the order first met (a run without one has NaN there).
  std::vector<std::string> result_columns() const;
  /// The value of `column` in `row`; NaN where the row has none.
  static double value(const Row& row, const std::string& column);
  /// family.csv: the varied keys, status, exit_code, folder, then the result columns (%.10g,
  /// "nan" where none; a text field holding a comma or a quote in quotes, RFC 4180).
  std::string csv() const;

 private:
  std::vector<std::string> keys_;
  std::vector<Row> rows_;
};

}  // namespace pericontact
