#pragma once
/// One description of a periodic contact problem, shared by all methods.
#include <string>

#include "pericontact/geometry/indenter.hpp"
#include "pericontact/geometry/lattice.hpp"
#include "pericontact/geometry/material.hpp"

namespace pericontact {

/// How the load is given.
enum class LoadKind {
  load_per_indenter,  ///< P, force on each indenter  [force]
  nominal_pressure,   ///< p-bar = N * P  [pressure]
  contact_radius,     ///< a, radius of each contact spot  [length]
  approach            ///< delta, rigid approach of the indenters below the mean plane of the
                      ///< deformed surface (FFT method only)  [length]
};

/// Key used in input and output for a load kind ("load_per_indenter", ...).
std::string to_string(LoadKind kind);

struct LoadSpec {
  LoadKind kind = LoadKind::load_per_indenter;
  double value = 0.0;
};

/// A regular array of identical indenters pressed into an elastic half-space.
struct Problem {
  Material material;
  Lattice lattice;
  Indenter indenter;
};

}  // namespace pericontact
