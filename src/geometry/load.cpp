#include "pericontact/geometry/load.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "pericontact/error.hpp"
#include "pericontact/geometry/problem.hpp"

namespace pericontact {

std::string to_string(LoadKind kind) {
  switch (kind) {
    case LoadKind::load_per_indenter:
      return "load_per_indenter";
    case LoadKind::nominal_pressure:
      return "nominal_pressure";
    case LoadKind::contact_radius:
      return "contact_radius";
    case LoadKind::approach:
      return "approach";
  }
  return "unknown";
}

const std::vector<std::string>& load_quantity_names() {
  static const std::vector<std::string> names = {
      "load_per_indenter", "nominal_pressure", "contact_radius", "P_prime",
      "pbar_prime",        "approach",         "load_per_cell"};
  return names;
}

std::string to_string(LoadQuantity quantity) {
  return load_quantity_names()[static_cast<std::size_t>(quantity)];
}

LoadQuantity load_quantity(const std::string& name, const std::string& key) {
  const auto& names = load_quantity_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError(
        key, "\"" + name + "\"",
        "unknown load quantity; " + did_you_mean(name, names) + "allowed: " + join(names));
  return static_cast<LoadQuantity>(it - names.begin());
}

void check_load_quantity(const Problem& problem, LoadQuantity quantity) {
  const std::string key = to_string(quantity);
  if (!problem.has_indenters()) {
    if (quantity != LoadQuantity::nominal_pressure && quantity != LoadQuantity::approach)
      throw InputError(key, "(given)",
                       "a height map takes nominal_pressure or approach (there are no indenters "
                       "to count or scale by)");
    return;
  }
  const Indenter& indenter = problem.indenter();
  const auto all = [&](auto&& property) {
    return std::all_of(problem.basis.begin(), problem.basis.end(),
                       [&](const Site& site) { return property(site.indenter); });
  };
  if (quantity == LoadQuantity::P_prime || quantity == LoadQuantity::pbar_prime) {
    if (!all([](const Indenter& i) { return i.kind() == ShapeKind::sphere; }))
      throw InputError(key, "(given)",
                       key +
                           " is one of the seed's groups for spheres (scaled with R); with "
                           "indenter.shape = \"" +
                           to_string(indenter.kind()) +
                           "\" give load_per_indenter, nominal_pressure or contact_radius");
    if (quantity == LoadQuantity::P_prime && !problem.spheres_of_one_radius())
      throw InputError(key, "(given)",
                       "P_prime scales with the sphere's radius R, and the sites of this basis "
                       "differ in R; give load_per_indenter or nominal_pressure");
  }
  if (quantity == LoadQuantity::contact_radius &&
      !all([](const Indenter& i) { return i.smooth(); }))
    throw InputError(key, "(given)",
                     "the flat punch's contact radius is its own radius; give "
                     "load_per_indenter or nominal_pressure");
}

void check_load_value(LoadQuantity quantity, double value) {
  const std::string key = to_string(quantity);
  if (quantity == LoadQuantity::approach) {
    if (!std::isfinite(value))
      throw InputError(key, format_value(value), "the approach must be finite");
    return;
  }
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(key, format_value(value), "a load must be a finite number > 0");
}

namespace {

/// The nominal pressures linear elasticity and double precision carry, as fractions of E*:
/// above E* the strains are of order one; below 1e-12 E* the displacements drown in round-off
/// against the surface's own heights.
constexpr double kLowestPressure = 1e-12;
constexpr double kHighestPressure = 1.0;

/// The load as the solvers take it, converted but not checked.
LoadSpec to_load_unchecked(const Problem& problem, LoadQuantity quantity, double value) {
  const double modulus = problem.material.contact_modulus;
  switch (quantity) {
    case LoadQuantity::load_per_indenter:
      return {LoadKind::load_per_indenter, value};
    case LoadQuantity::nominal_pressure:
      return {LoadKind::nominal_pressure, value};
    case LoadQuantity::contact_radius:
      return {LoadKind::contact_radius, value};
    case LoadQuantity::approach:
      return {LoadKind::approach, value};
    case LoadQuantity::load_per_cell:
      return {LoadKind::nominal_pressure, value * problem.lattice.density()};
    case LoadQuantity::P_prime: {  // P' = pi P / (2 E* R^2); per cell with several sites
      const double radius = problem.indenter().radius();
      const double force = 2.0 * modulus * radius * radius * value / std::numbers::pi;
      if (problem.basis.size() > 1)
        return {LoadKind::nominal_pressure, force * problem.lattice.density()};
      return {LoadKind::load_per_indenter, force};
    }
    case LoadQuantity::pbar_prime:  // pbar' = pi pbar / (2 E*)
      return {LoadKind::nominal_pressure, 2.0 * modulus * value / std::numbers::pi};
  }
  return {LoadKind::load_per_indenter, value};
}

/// Refuses a load whose nominal pressure is outside [1e-12 E*, E*) (`value` as given).
LoadSpec checked_magnitude(const Problem& problem, LoadQuantity quantity, double value,
                           LoadSpec load) {
  double pbar = std::numeric_limits<double>::quiet_NaN();
  if (load.kind == LoadKind::nominal_pressure) pbar = load.value;
  if (load.kind == LoadKind::load_per_indenter && problem.has_indenters())
    pbar = load.value * problem.indenter_density();
  const double modulus = problem.material.contact_modulus;
  if (std::isfinite(pbar) &&
      !(pbar >= kLowestPressure * modulus && pbar < kHighestPressure * modulus)) {
    const std::string what =
        quantity == LoadQuantity::nominal_pressure
            ? std::string("the nominal pressure")
            : "the nominal pressure it gives, pbar = " + format_value(pbar, 4) + ",";
    throw InputError(to_string(quantity), format_value(value),
                     what + " must lie between 1e-12 E* and E* (E* = " + format_value(modulus) +
                         "): " +
                         (pbar >= kHighestPressure * modulus
                              ? "strains of order one are outside linear elasticity"
                              : "so small a load is lost in round-off against the surface's "
                                "heights; scale the problem's units"));
  }
  return load;
}

}  // namespace

LoadSpec to_load(const Problem& problem, LoadQuantity quantity, double value) {
  check_load_value(quantity, value);
  check_load_quantity(problem, quantity);
  return checked_magnitude(problem, quantity, value, to_load_unchecked(problem, quantity, value));
}

double load_quantity_at(const Problem& problem, LoadQuantity quantity, double pbar) {
  const double modulus = problem.material.contact_modulus;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!problem.has_indenters())
    return quantity == LoadQuantity::nominal_pressure ? pbar
           : quantity == LoadQuantity::pbar_prime     ? std::numbers::pi * pbar / (2.0 * modulus)
                                                      : nan;
  const double cell = problem.lattice.cell_area();
  switch (quantity) {
    case LoadQuantity::nominal_pressure:
      return pbar;
    case LoadQuantity::pbar_prime:
      return std::numbers::pi * pbar / (2.0 * modulus);
    case LoadQuantity::load_per_cell:
      return pbar * cell;
    case LoadQuantity::load_per_indenter:
      return pbar / problem.indenter_density();
    case LoadQuantity::P_prime: {
      const double radius = problem.indenter().radius();
      const double force =
          problem.basis.size() > 1 ? pbar * cell : pbar / problem.indenter_density();
      return std::numbers::pi * force / (2.0 * modulus * radius * radius);
    }
    case LoadQuantity::contact_radius:
    case LoadQuantity::approach:
      return nan;
  }
  return nan;
}

}  // namespace pericontact
