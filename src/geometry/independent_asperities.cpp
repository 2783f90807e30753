#include "pericontact/geometry/independent_asperities.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pericontact/error.hpp"

namespace pericontact {

double isolated_load_at_approach(const Indenter& indenter, double delta, double& radius) {
  radius = 0.0;
  if (!(delta > 0.0)) return 0.0;
  if (!indenter.smooth()) {
    radius = indenter.radius();
    return 2.0 * radius * delta;
  }
  // delta(a) increases with a: bisection in ln a on a bracket grown from a first estimate.
  double hi = indenter.kind() == ShapeKind::sphere ? std::sqrt(delta * indenter.radius()) : delta;
  while (indenter.isolated_approach(hi) < delta && hi < indenter.max_radius()) hi *= 2.0;
  hi = std::min(hi, indenter.max_radius());
  double lo = hi;
  while (indenter.isolated_approach(lo) > delta && lo > 1e-300) lo *= 0.5;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (indenter.isolated_approach(mid) < delta ? lo : hi) = mid;
  }
  radius = 0.5 * (lo + hi);
  return indenter.isolated_load(radius);
}

double independent_entry_pressure(const Problem& problem, std::size_t site) {
  const double top = problem.basis[highest_site(problem)].height;
  const double depth = top - problem.basis.at(site).height;
  if (!(depth > 0.0)) return 0.0;
  double total = 0.0, radius = 0.0;
  for (const Site& s : problem.basis)
    total += isolated_load_at_approach(s.indenter, depth - (top - s.height), radius);
  return problem.material.contact_modulus * problem.lattice.density() * total;
}

IndependentAsperities independent_asperities(const Problem& problem, double pbar) {
  if (!problem.has_indenters())
    throw InputError("surface", "(height map)", "the independent-asperity model needs indenters");
  const double modulus = problem.material.contact_modulus;
  const double density = problem.lattice.density();
  const double top = problem.basis[highest_site(problem)].height;
  // The nominal pressure of the model at the approach delta.
  const auto nominal = [&](double delta) {
    double total = 0.0, radius = 0.0;
    for (const Site& s : problem.basis)
      total += isolated_load_at_approach(s.indenter, delta - (top - s.height), radius);
    return modulus * density * total;
  };
  IndependentAsperities out;
  // The approach: bisection on a bracket grown from the highest level carrying all the load.
  // (No isolated_reference here: its radius search has no end beyond a table's last radius.)
  // A profile table ends: beyond its last radius the load stops growing.
  double hi = 1e-3 * problem.nearest_indenter_distance();
  for (const Site& site : problem.basis) hi = std::max(hi, top - site.height);
  for (int i = 0; nominal(hi) < pbar; ++i) {
    if (i > 200)
      throw ModelLimitError(
          "the independent-asperity model cannot carry nominal_pressure = " + format_value(pbar) +
          ": the profile tables end before the levels carry it");
    hi *= 2.0;
  }
  double lo = 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (nominal(mid) < pbar ? lo : hi) = mid;
  }
  out.approach = 0.5 * (lo + hi);
  for (const Site& s : problem.basis) {
    IndependentLevel level;
    const double depth = top - s.height;
    level.penetration = out.approach - depth;
    double radius = 0.0;
    const double load = modulus * isolated_load_at_approach(s.indenter, level.penetration, radius);
    level.entry_nominal_pressure = independent_entry_pressure(problem, &s - problem.basis.data());
    if (load > 0.0) {
      const IsolatedReference ref = isolated_reference(s.indenter, modulus, load);
      level.in_contact = true;
      level.contact_radius = radius;
      level.load_per_indenter = load;
      level.max_pressure = ref.max_pressure;
      level.mean_pressure = load / (std::numbers::pi * radius * radius);
    }
    out.levels.push_back(level);
  }
  return out;
}

}  // namespace pericontact
