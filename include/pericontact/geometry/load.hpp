#pragma once
/// The load of a periodic contact problem: what is prescribed and how much.
#include <string>
#include <vector>

namespace pericontact {

struct Problem;

/// What a solver prescribes.
enum class LoadKind {
  load_per_indenter,  ///< P, force on each indenter (the mean over the basis)  [force]
  nominal_pressure,   ///< p-bar = N * P  [pressure]
  contact_radius,     ///< a, radius of each contact spot (localization method only)  [length]
  approach            ///< delta, rigid approach of the highest indenters below the mean plane
                      ///< of the deformed surface (FFT method only)  [length]
};

/// Key used in input and output for a load kind ("load_per_indenter", ...).
std::string to_string(LoadKind kind);

struct LoadSpec {
  LoadKind kind = LoadKind::load_per_indenter;
  double value = 0.0;
};

/// The quantities a load may be given in (the [load] keys): the four kinds, the seed's
/// dimensionless groups for spheres, P' = pi P / (2 E* R^2) and pbar' = pi pbar / (2 E*), and the
/// load on one cell of the lattice (one indenter of every site of the basis). With several sites
/// (levels), P' is the load per cell in the seed's group, its "overall load" on one indenter of
/// each level.
enum class LoadQuantity {
  load_per_indenter,
  nominal_pressure,
  contact_radius,
  P_prime,
  pbar_prime,
  approach,
  load_per_cell
};

/// The names of the quantities, in the order of LoadQuantity.
const std::vector<std::string>& load_quantity_names();
std::string to_string(LoadQuantity quantity);
/// The quantity called `name`. Throws InputError(key, name, ...) for an unknown one, with a
/// suggestion for a likely typo.
LoadQuantity load_quantity(const std::string& name, const std::string& key = "load");

/// Checks that `quantity` can load `problem`: the primed groups need spheres of one radius, a
/// height map takes nominal_pressure or approach, a flat punch's radius is not a load. Throws
/// InputError naming the quantity.
void check_load_quantity(const Problem& problem, LoadQuantity quantity);
/// Checks a value of `quantity`: any finite approach (delta <= 0 is before the first touch),
/// any other load finite and > 0. Throws InputError naming the quantity.
void check_load_value(LoadQuantity quantity, double value);
/// The value of `quantity` (a force or pressure: not contact_radius or approach, which give
/// NaN) that means the nominal pressure `pbar` for the problem.
double load_quantity_at(const Problem& problem, LoadQuantity quantity, double pbar);
/// The load `quantity` = `value` as the solvers take it (the primed groups converted with the
/// sphere's radius and E*, a load per cell to the nominal pressure), after both checks.
LoadSpec to_load(const Problem& problem, LoadQuantity quantity, double value);

}  // namespace pericontact
