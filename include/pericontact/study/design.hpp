#pragma once
/// Design questions on one input: where in a range of a key do the results meet targets
/// ("max_pressure <= 1.2e3", "contact_area_fraction >= 0.03", "contact_radius = 5")? The range
/// is sampled, each change of a target's sign is refined by Brent's method, where the fast
/// method's model ends (spots that would touch) is found by bisection, and the answer (the
/// roots of `=` targets, the intervals where every inequality holds) is checked by a second,
/// exact method. The study knows nothing of case files: it is given the methods as functions of
/// the key's value (io/case_design binds them to a case's key).
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "pericontact/progress.hpp"

namespace pericontact {

enum class DesignRelation { equal, at_most, at_least };
/// "=", "<=", ">=".
std::string to_string(DesignRelation relation);

/// One target: a result compared with a value.
struct DesignTarget {
  std::string result;  ///< a result's name (io/case_design lists them)
  DesignRelation relation = DesignRelation::equal;
  double value = 0.0;
  /// "max_pressure <= 1200".
  std::string text() const;
};

/// One evaluation at a value x of the key.
struct DesignPoint {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double x = kNaN;
  /// "ok"; "beyond_model" (the fast method's model does not hold there: the spots would
  /// touch); "not_converged"; "failed" (with `note`).
  std::string status = "ok";
  std::string note;
  std::vector<double> values;  ///< one per target, in order (NaN where the status is not ok)
  bool ok() const { return status == "ok"; }
};

/// Evaluates the targets' results at x.
using DesignEvaluator = std::function<DesignPoint(double x)>;

struct DesignOptions {
  int samples = 33;           ///< equally spaced values of the key, ends included, 3 ... 10001
  double x_tolerance = 1e-7;  ///< relative to the range: roots to this
  /// Relative to the range: where the fast method's model ends, to this (its solves close to
  /// the limit are the slowest of all).
  double limit_tolerance = 1e-4;
  int max_checks = 8;  ///< answers checked by the exact method
  void validate() const;
};

/// Where an interval's end comes from.
enum class DesignBound { range, target, model_limit };
std::string to_string(DesignBound bound);

struct DesignInterval {
  double from = 0.0, to = 0.0;
  DesignBound from_kind = DesignBound::range, to_kind = DesignBound::range;
  int from_target = -1, to_target = -1;  ///< the target whose boundary it is (kind target)
};

/// An answer checked by the exact method: both methods' values of every target there.
struct DesignCheck {
  double x = 0.0;
  std::string why;  ///< "root of target 1", "boundary of target 2"
  DesignPoint fast, exact;
  std::vector<double> difference;  ///< (fast - exact) / |exact| per target
};

struct DesignResult {
  double from = 0.0, to = 0.0;
  std::vector<DesignTarget> targets;
  std::vector<DesignPoint> samples;  ///< the sampling, in order of x
  int evaluations = 0;               ///< of the fast method in all
  /// `=` targets: the values of the key where they are met and every other target holds.
  std::vector<double> roots;
  /// Inequalities only: the sub-ranges where every target holds.
  std::vector<DesignInterval> feasible;
  /// Where the fast method's model does not hold (its ends found to limit_tolerance).
  std::vector<DesignInterval> beyond_model;
  bool met = false;
  /// Not met: the evaluated point closest to meeting every target (the smallest of the largest
  /// relative violations) and that violation.
  std::optional<DesignPoint> best;
  double best_violation = std::numeric_limits<double>::quiet_NaN();
  std::vector<DesignCheck> checks;
  std::string note;            ///< what limited the answer, where anything did
  double seconds = 0.0;        ///< in all
  double fast_seconds = 0.0;   ///< of it, in the fast method's evaluations
  double check_seconds = 0.0;  ///< in the checks (both methods)
};

/// Solves the design question on [from, to] with `fast`, checking the answers with `exact`
/// where given. Throws InputError for an empty range, no targets or bad options.
DesignResult design_solve(const DesignEvaluator& fast, const DesignEvaluator& exact, double from,
                          double to, const std::vector<DesignTarget>& targets,
                          const DesignOptions& options = {}, const Progress& progress = {});

/// The relative violation of `target` by `value`: 0 where it holds (`=`: |v - t| / |t|).
double design_violation(const DesignTarget& target, double value);

}  // namespace pericontact
