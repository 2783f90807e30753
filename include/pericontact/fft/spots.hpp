#pragma once
/// Contact spots of a solution on a periodic grid: connected regions of the contact set with
/// wrap-around at the cell's edges.
#include <cstdint>
#include <vector>

#include "pericontact/fft/fft_solver.hpp"
#include "pericontact/geometry/lattice.hpp"

namespace pericontact {

/// The part of a spot on one indenter's surface (HeightMap::owner): where spots of several
/// indenters have joined, each indenter's load, peak and area are those of its own surface.
struct SpotShare {
  int indenter = -1;  ///< the indenter (index into cell_indenters())
  int pixels = 0;
  /// The spot's area apportioned to the indenter: its pixels with their boundary faces moved to
  /// the sub-pixel edge, scaled so that the shares sum to the spot's area  [length^2]
  double area = 0.0;
  double load = 0.0;               ///< integral of p over the indenter's pixels  [force]
  double max_pressure = 0.0;       ///< [pressure]
  Vec2 max_pressure_at{0.0, 0.0};  ///< pixel centre of the maximum  [length]
};

/// One connected contact region (4-connected pixels with p > 0, periodic).
struct Spot {
  int pixels = 0;
  double pixel_area = 0.0;    ///< pixels x pixel area  [length^2]
  double pixel_radius = 0.0;  ///< sqrt(pixel_area / pi)  [length]
  /// Sub-pixel estimate of the radius of a round spot (NaN for spots that are not round or that
  /// wrap around the cell): the edge is located between each boundary pixel and its outer
  /// neighbour from the local edge law p = C s^(1/2) inside, g = (4 C / 3 E*) s^(3/2) outside,
  /// and the radius is the mean distance of these edge points from the centroid  [length].
  double subpixel_radius = 0.0;
  /// Sub-pixel estimate of the spot's area, for every shape. The local edge law places the
  /// contact edge on the grid line of each boundary face (see edge_offset; the edge's normal
  /// from the fall of p^2). A spot that is star-shaped about its centroid (roundness > 0.8, no
  /// wrap-around) takes (1/2) the integral of r^2 over the angle about the centroid through
  /// these edge points (trapezoidal rule); any other (merged, wrapping) the pixels' area with every
  /// boundary face moved to its edge point, the mean of the row and column sums. NaN where the edge
  /// law does not hold (subpixel = false, an unresolved spot, or a plastic zone, p = H, within a
  /// pixel of the spot's edge: the pressure steps down there)  [length^2].
  double subpixel_area = 0.0;
  double area = 0.0;  ///< the spot's area as reported: subpixel_area where known, else pixel_area
  /// sqrt(area / pi), the radius of the circle of the spot's area  [length]
  double equivalent_radius = 0.0;
  double load = 0.0;               ///< integral of p over the spot  [force]
  double max_pressure = 0.0;       ///< [pressure]
  Vec2 max_pressure_at{0.0, 0.0};  ///< pixel centre of the maximum  [length]
  Vec2 centroid{0.0, 0.0};         ///< area centroid, in [0, lx) x [0, ly)  [length]
  /// pixel_radius / (r_far + half a pixel), r_far the largest distance of a pixel centre from the
  /// centroid: 1 for a well-resolved disc, 0.909 for a regular hexagon, smaller for elongated
  /// or merged spots. 0 for a spot that wraps around the cell.
  double roundness = 0.0;
  bool wraps = false;  ///< the spot connects to its own periodic image (percolates)
  /// Whether the grid resolves the spot: some pixel of it has its four neighbours in contact.
  /// An unresolved spot (one pixel, a line of pixels) has no sub-pixel area: its area is its
  /// pixels'.
  bool resolved = false;
  /// With the surface's owners given to find_spots: the spot's part on each indenter whose
  /// surface touches in it, by increasing indenter index (one share for a spot of its own).
  std::vector<SpotShare> shares;
};

/// Distance s in (0, spacing) of a contact edge from the centre of the last pixel in contact,
/// from the local edge law p = C s^(1/2) inside and g = (4 C / 3 E*) (spacing - s)^(3/2)
/// outside: (spacing - s)^(3/2) / s^(1/2) = 3 E* g / (4 p).
double edge_offset(double p_inside, double gap_outside, double contact_modulus, double spacing);

/// All spots of a grid solution, largest first. `contact_modulus` enters the sub-pixel edge law;
/// `subpixel = false` skips it (for edges that are not smooth, such as a flat punch's).
/// `owner` (HeightMap::owner of the surface solved, or null) splits each spot into its shares.
std::vector<Spot> find_spots(const FftSolution& solution, double contact_modulus,
                             bool subpixel = true,
                             const std::vector<std::int32_t>* owner = nullptr);

}  // namespace pericontact
