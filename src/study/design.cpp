#include "pericontact/study/design.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "pericontact/error.hpp"
#include "pericontact/numerics/roots.hpp"

namespace pericontact {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The sign of a target's function g = result - value at a point; NaN where not ok.
double g(const DesignTarget& target, const DesignPoint& p, std::size_t k) {
  return p.ok() && k < p.values.size() ? p.values[k] - target.value : kNaN;
}

/// Whether every inequality target holds at p (a relative slack of `slack` at a boundary).
bool inequalities_hold(const std::vector<DesignTarget>& targets, const DesignPoint& p,
                       double slack) {
  if (!p.ok()) return false;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    if (targets[k].relation == DesignRelation::equal) continue;
    if (!(design_violation(targets[k], p.values[k]) <= slack)) return false;
  }
  return true;
}

/// A breakpoint of the range: where a run of the model ends, or a target's root.
struct Break {
  double x;
  DesignBound kind;
  int target;
};

}  // namespace

std::string to_string(DesignRelation relation) {
  switch (relation) {
    case DesignRelation::equal:
      return "=";
    case DesignRelation::at_most:
      return "<=";
    case DesignRelation::at_least:
      return ">=";
  }
  return "?";
}

std::string to_string(DesignBound bound) {
  switch (bound) {
    case DesignBound::range:
      return "range";
    case DesignBound::target:
      return "target";
    case DesignBound::model_limit:
      return "model_limit";
  }
  return "?";
}

std::string DesignTarget::text() const {
  return result + " " + to_string(relation) + " " + format_value(value);
}

double design_violation(const DesignTarget& target, double value) {
  if (!std::isfinite(value)) return kNaN;
  const double scale = target.value != 0.0 ? std::fabs(target.value) : 1.0;
  switch (target.relation) {
    case DesignRelation::equal:
      return std::fabs(value - target.value) / scale;
    case DesignRelation::at_most:
      return std::max(0.0, (value - target.value) / scale);
    case DesignRelation::at_least:
      return std::max(0.0, (target.value - value) / scale);
  }
  return kNaN;
}

void DesignOptions::validate() const {
  if (samples < 3 || samples > 10001)
    throw InputError("samples", std::to_string(samples), "an integer in 3 ... 10001");
  if (!(x_tolerance > 0.0 && x_tolerance <= 1e-2))
    throw InputError("x_tolerance", format_value(x_tolerance), "in (0, 0.01] of the range");
  if (!(limit_tolerance >= x_tolerance && limit_tolerance <= 1e-2))
    throw InputError("limit_tolerance", format_value(limit_tolerance),
                     "in [x_tolerance, 0.01] of the range");
  if (max_checks < 0 || max_checks > 1000)
    throw InputError("max_checks", std::to_string(max_checks), "0 ... 1000");
}

DesignResult design_solve(const DesignEvaluator& fast, const DesignEvaluator& exact, double from,
                          double to, const std::vector<DesignTarget>& targets,
                          const DesignOptions& options, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  if (!(std::isfinite(from) && std::isfinite(to) && from < to))
    throw InputError("--in", format_value(from) + "," + format_value(to),
                     "a range FROM,TO of finite values with FROM < TO");
  if (targets.empty())
    throw InputError("--target", "(none)", "at least one target, e.g. max_pressure<=1.2e3");
  DesignResult out;
  out.from = from;
  out.to = to;
  out.targets = targets;
  const double tol = options.x_tolerance * (to - from);
  std::vector<DesignPoint> seen;  // every evaluation, for the best point
  const auto evaluate = [&](double x) {
    if (progress) {
      char text[96];
      std::snprintf(text, sizeof text, "design: evaluation %d at %.6g", out.evaluations + 1, x);
      progress(text);
    }
    const auto began = std::chrono::steady_clock::now();
    DesignPoint p = fast(x);
    out.fast_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    p.x = x;
    if (p.ok() && p.values.size() != targets.size())
      throw std::logic_error("design_solve: an evaluation without a value per target");
    ++out.evaluations;
    seen.push_back(p);
    return p;
  };

  // 1. The sampling.
  const int n = options.samples;
  for (int i = 0; i < n; ++i) {
    const double x = i == n - 1 ? to : from + (to - from) * i / (n - 1);
    out.samples.push_back(evaluate(x));
  }

  // 2. Runs of the range where the fast method holds, each end where the model stops found by
  // bisection (between an ok sample and one beyond the model).
  struct Run {
    std::vector<DesignPoint> points;  // in order of x
    DesignBound from_kind = DesignBound::range, to_kind = DesignBound::range;
  };
  std::vector<Run> runs;
  const auto limit_between = [&](DesignPoint inside, DesignPoint outside) {
    while (std::fabs(outside.x - inside.x) > options.limit_tolerance * (to - from)) {
      const DesignPoint mid = evaluate(0.5 * (inside.x + outside.x));
      (mid.ok() ? inside : outside) = mid;
    }
    return std::make_pair(inside, outside);
  };
  for (int i = 0; i < n;) {
    if (!out.samples[i].ok()) {
      ++i;
      continue;
    }
    Run run;
    int j = i;
    while (j + 1 < n && out.samples[j + 1].ok()) ++j;
    for (int k = i; k <= j; ++k) run.points.push_back(out.samples[k]);
    if (i > 0 && out.samples[i - 1].status == "beyond_model") {
      run.points.insert(run.points.begin(),
                        limit_between(out.samples[i], out.samples[i - 1]).first);
      run.from_kind = DesignBound::model_limit;
    }
    if (j < n - 1 && out.samples[j + 1].status == "beyond_model") {
      run.points.push_back(limit_between(out.samples[j], out.samples[j + 1]).first);
      run.to_kind = DesignBound::model_limit;
    }
    runs.push_back(std::move(run));
    i = j + 1;
  }
  // The stretches beyond the model: between the runs (and before the first, after the last)
  // where a sample is beyond it, bounded by the runs' ends.
  for (std::size_t r = 0; r <= runs.size(); ++r) {
    const double lo = r == 0 ? from : runs[r - 1].points.back().x;
    const double hi = r == runs.size() ? to : runs[r].points.front().x;
    if (!(hi > lo)) continue;
    const bool beyond =
        std::any_of(out.samples.begin(), out.samples.end(), [&](const DesignPoint& p) {
          return p.status == "beyond_model" && p.x > lo - tol && p.x < hi + tol;
        });
    if (!beyond) continue;
    DesignInterval stretch{lo, hi};
    stretch.from_kind = r == 0 ? DesignBound::range : DesignBound::model_limit;
    stretch.to_kind = r == runs.size() ? DesignBound::range : DesignBound::model_limit;
    out.beyond_model.push_back(stretch);
  }

  // 3. Each target's roots inside the runs, by Brent's method between samples of either sign.
  std::vector<std::pair<double, int>> roots;  // x, target
  for (const Run& run : runs) {
    for (std::size_t k = 0; k < targets.size(); ++k) {
      for (std::size_t s = 0; s + 1 < run.points.size(); ++s) {
        const DesignPoint& a = run.points[s];
        const DesignPoint& b = run.points[s + 1];
        const double ga = g(targets[k], a, k), gb = g(targets[k], b, k);
        if (ga == 0.0) roots.emplace_back(a.x, static_cast<int>(k));
        if (!(ga * gb < 0.0)) continue;
        const auto f = [&](double x) {
          const DesignPoint p = evaluate(x);
          return g(targets[k], p, k);
        };
        const Root r = brent_root(f, a.x, b.x, ga, gb, tol);
        if (r.converged) {
          roots.emplace_back(r.x, static_cast<int>(k));
        } else {
          // no result somewhere between (or no convergence): the boundary stays unresolved
          char text[160];
          std::snprintf(text, sizeof text,
                        "%starget %zu changes between %.8g and %.8g, where the method gave no "
                        "result everywhere: that boundary is not resolved",
                        out.note.empty() ? "" : "; ", k + 1, a.x, b.x);
          out.note += text;
        }
      }
      const DesignPoint& last = run.points.back();
      if (g(targets[k], last, k) == 0.0) roots.emplace_back(last.x, static_cast<int>(k));
    }
  }

  const bool equalities = std::any_of(targets.begin(), targets.end(), [](const DesignTarget& t) {
    return t.relation == DesignRelation::equal;
  });
  constexpr double kSlack = 1e-9;  // a boundary value meets its target to round-off
  if (equalities) {
    // 4a. The roots of `=` targets where every other target holds.
    std::sort(roots.begin(), roots.end());
    for (const auto& [x, k] : roots) {
      if (targets[static_cast<std::size_t>(k)].relation != DesignRelation::equal) continue;
      if (!out.roots.empty() && std::fabs(out.roots.back() - x) <= tol) continue;
      const DesignPoint p = evaluate(x);
      if (!inequalities_hold(targets, p, kSlack)) continue;
      if (!(design_violation(targets[static_cast<std::size_t>(k)],
                             p.values[static_cast<std::size_t>(k)]) <= 1e-6))
        continue;  // not the target's own root after all
      bool all = true;
      for (std::size_t m = 0; m < targets.size(); ++m)
        if (targets[m].relation == DesignRelation::equal && static_cast<int>(m) != k &&
            !(design_violation(targets[m], p.values[m]) <= 1e-6))
          all = false;
      if (all) out.roots.push_back(x);
    }
    out.met = !out.roots.empty();
  } else {
    // 4b. The sub-ranges between breakpoints where every inequality holds (tested at each
    // piece's middle), joined where they meet.
    for (const Run& run : runs) {
      std::vector<Break> breaks = {{run.points.front().x, run.from_kind, -1}};
      for (const auto& [x, k] : roots)
        if (x > run.points.front().x && x < run.points.back().x)
          breaks.push_back({x, DesignBound::target, k});
      breaks.push_back({run.points.back().x, run.to_kind, -1});
      std::sort(breaks.begin(), breaks.end(),
                [](const Break& a, const Break& b) { return a.x < b.x; });
      if (breaks.front().x == breaks.back().x) {  // a run of one sample
        if (inequalities_hold(targets, run.points.front(), 0.0)) {
          DesignInterval only{breaks.front().x, breaks.front().x, run.from_kind, run.to_kind};
          out.feasible.push_back(only);
        }
        continue;
      }
      for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
        const Break& u = breaks[b];
        const Break& v = breaks[b + 1];
        if (v.x - u.x <= 0.0) continue;
        const DesignPoint mid = evaluate(0.5 * (u.x + v.x));
        if (!inequalities_hold(targets, mid, 0.0)) continue;
        if (!out.feasible.empty() && out.feasible.back().to == u.x) {
          out.feasible.back().to = v.x;
          out.feasible.back().to_kind = v.kind;
          out.feasible.back().to_target = v.target;
          continue;
        }
        out.feasible.push_back(DesignInterval{u.x, v.x, u.kind, v.kind, u.target, v.target});
      }
    }
    out.met = !out.feasible.empty();
  }

  // 5. Not met: the point closest to meeting every target.
  if (!out.met) {
    for (const DesignPoint& p : seen) {
      if (!p.ok()) continue;
      double worst = 0.0;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        const double v = design_violation(targets[k], p.values[k]);
        worst = std::isnan(v) ? std::numeric_limits<double>::infinity() : std::max(worst, v);
        if (std::isinf(worst)) break;
      }
      if (std::isinf(worst)) continue;  // a result missing there
      if (!out.best || worst < out.best_violation) {
        out.best = p;
        out.best_violation = worst;
      }
    }
    if (!out.best) out.note = "the fast method gave no result anywhere in the range";
  }

  // 6. The answers checked by the exact method: each root, each boundary of a feasible
  // sub-range that a target or the model's limit makes.
  const auto checks_began = std::chrono::steady_clock::now();
  if (exact) {
    std::vector<std::pair<double, std::string>> wanted;
    for (std::size_t r = 0; r < out.roots.size(); ++r)
      wanted.emplace_back(out.roots[r], "root " + std::to_string(r + 1));
    for (const DesignInterval& f : out.feasible) {
      if (f.from_kind != DesignBound::range)
        wanted.emplace_back(f.from, "lower end (" + to_string(f.from_kind) + ")");
      if (f.to_kind != DesignBound::range && f.to != f.from)
        wanted.emplace_back(f.to, "upper end (" + to_string(f.to_kind) + ")");
    }
    if (!out.met && out.best) wanted.emplace_back(out.best->x, "best point");
    if (wanted.size() > static_cast<std::size_t>(options.max_checks))
      wanted.resize(static_cast<std::size_t>(options.max_checks));
    for (const auto& [x, why] : wanted) {
      if (progress) progress("design: checking " + why + " with the exact method");
      DesignCheck check;
      check.x = x;
      check.why = why;
      check.fast = fast(x);
      check.fast.x = x;
      check.exact = exact(x);
      check.exact.x = x;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        const double fv = check.fast.ok() ? check.fast.values[k] : kNaN;
        const double ev = check.exact.ok() ? check.exact.values[k] : kNaN;
        check.difference.push_back(
            std::isfinite(fv) && std::isfinite(ev) && ev != 0.0 ? (fv - ev) / std::fabs(ev) : kNaN);
      }
      out.checks.push_back(std::move(check));
    }
  }
  out.check_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - checks_began).count();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace pericontact
