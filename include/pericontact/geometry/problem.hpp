#pragma once
/// One description of a periodic contact problem, shared by every method: the material and the
/// rigid periodic surface pressed into the half-space — a Bravais lattice carrying a basis of
/// indenter sites (one or more indenters per primitive cell, each with its own position, shape
/// and height), or a periodic height map.
#include <array>
#include <memory>
#include <vector>

#include "pericontact/geometry/indenter.hpp"
#include "pericontact/geometry/lattice.hpp"
#include "pericontact/geometry/material.hpp"
#include "pericontact/geometry/periodic_grid.hpp"

namespace pericontact {

/// One indenter of every primitive cell: the indenter `indenter` stands at each lattice point
/// plus `position`, its apex at the height `height`.
struct Site {
  Vec2 position{0.0, 0.0};  ///< offset from the lattice points  [length]
  Indenter indenter;
  /// h, the height of the apex; the highest site touches the half-space first, a site below it
  /// only after the approach h_max - h  [length]
  double height = 0.0;
};

/// A periodic contact problem. Either `basis` holds the indenter sites of the lattice (a
/// single-level array is a basis of one site at the origin, height 0) and `height_map` is
/// empty, or `height_map` holds the surface, `basis` is empty and `lattice` is the map's
/// rectangular cell (vectors (lx, 0) and (0, ly)).
struct Problem {
  /// Identical indenters, one at every lattice point.
  Problem(Material material, Lattice lattice, Indenter indenter);
  /// A lattice with a basis of sites. Throws InputError (key "basis") for an empty basis or two
  /// sites at the same position of the cell.
  Problem(Material material, Lattice lattice, std::vector<Site> basis);
  /// A periodic height map.
  Problem(Material material, HeightMap surface);

  Material material;
  Lattice lattice;          ///< the indenters' Bravais lattice, or the height map's cell
  std::vector<Site> basis;  ///< the indenter sites of each primitive cell; empty for a map
  std::shared_ptr<const HeightMap> height_map;  ///< the surface as a map; null for indenters

  /// Whether the surface is a lattice of indenters (not a height map).
  bool has_indenters() const { return height_map == nullptr; }
  /// Indenters per unit area, N = basis.size() / cell area; 0 for a height map  [1/length^2].
  double indenter_density() const;
  /// The shortest distance between two indenters of any sites (the lattice's nearest-neighbour
  /// distance for a basis of one site); the spots touch at half of it  [length].
  double nearest_indenter_distance() const;
  /// The first site's indenter, the indenter of every site where `uniform_indenters()`.
  const Indenter& indenter() const;
  /// Whether every site is a sphere of one radius R (the seed's groups P', a', l' apply).
  bool spheres_of_one_radius() const;
  /// Whether every site has the same profile and height (a single-level array, however many
  /// sites the basis holds).
  bool uniform_indenters() const;
};

/// The symmetry group of the arrangement about site `site`: the elements of the lattice's point
/// group that map every site onto a periodic image of itself, taken about the site's position.
/// The lattice's whole group for a basis of one site; for the seed's three interleaved
/// hexagonal levels, the six elements of C3v.
std::vector<LatticeSymmetry> site_symmetry(const Problem& problem, std::size_t site);

/// The directions of a site's profiles, polar angles in [0, 2 pi) about it.
struct SiteDirections {
  double neighbour = 0.0;  ///< toward its nearest spot (of the highest site among equally near)
  int toward_site = 0;     ///< the site of that spot
  double gap = 0.0;        ///< halfway to the next spot at that distance: toward the gap
};
/// The directions of site `site`: for one site the lattice's neighbour_and_gap_angles().
SiteDirections site_directions(const Problem& problem, std::size_t site);

/// The index of the highest site (the first of equal ones): the reference level, which touches
/// first.
std::size_t highest_site(const Problem& problem);

/// Whether the contact pressure is bounded: always for a height map; not where a site is a flat
/// punch, a cone or a power law with k <= 1, whose peak (and stresses at the surface) are
/// infinite.
bool pressure_bounded(const Problem& problem);

}  // namespace pericontact
