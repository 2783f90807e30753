#pragma once
/// Coated bodies: elastic layers perfectly bonded on the elastic half-space, and the surface's
/// response to a periodic pressure.
#include <vector>

namespace pericontact {

/// One elastic layer of a coating.
struct Layer {
  double thickness = 0.0;  ///< t  [length], > 0
  double E = 1.0;          ///< Young's modulus  [pressure], > 0
  double nu = 0.3;         ///< Poisson's ratio, (-1, 0.5]
};

/// A stack of layers on the half-space, the first at the surface, each bonded to the next and
/// the last to the substrate. Empty: the bare half-space.
struct Coating {
  std::vector<Layer> layers;
  bool empty() const { return layers.empty(); }
  /// Throws InputError naming the key (coating.thickness, coating.E, coating.nu) for a value out
  /// of its range.
  void validate() const;
};

/// The normal surface response of a coated half-space (substrate E, nu below the coating) to a
/// pressure wave p cos(q . x) with no shear on the surface: the normal displacement into the
/// body is w = compliance(|q|) p cos(q . x). Each wave is a plane-strain problem along q: in
/// each layer and in the substrate the Papkovich–Neuber potentials are sums of exp(+-|q| z)
/// (the substrate's decaying only), and the surface's two conditions with four continuity
/// conditions at each interface (u_x, u_z, sigma_zz, sigma_xz) fix them (docs/theory.md).
/// The plane-strain stresses of one pressure wave of unit amplitude, cos(k x') along the wave,
/// at a depth: sigma_x'x' = along cos, sigma_y'y' = across cos, sigma_zz = zz cos, sigma_x'z =
/// -shear sin (the homogeneous half-space: along = -(1 - kz) e, across = -2 nu e, zz = -(1 + kz)
/// e, shear = kz e, e = exp(-kz)).
struct WaveStress {
  double along = 0.0, across = 0.0, zz = 0.0, shear = 0.0;
};

class LayeredHalfSpace;

/// One wave's solution in a coated half-space: its coefficients, for the stresses at any depth.
class LayeredWave {
 public:
  /// The stresses at depth z >= 0 (at an interface, those of the material below).
  WaveStress stress(double z) const;
  /// The normal displacement of the surface into the body per unit pressure  [length / pressure].
  double surface_displacement() const { return surface_; }

 private:
  friend class LayeredHalfSpace;
  const LayeredHalfSpace* body_ = nullptr;
  double q_ = 0.0;
  std::vector<double> x_;  ///< 4 per layer, 2 for the substrate
  double surface_ = 0.0;
};

class LayeredHalfSpace {
 public:
  /// Throws InputError for moduli <= 0 or Poisson ratios outside (-1, 0.5] (an incompressible
  /// material, nu = 0.5, is allowed: the Papkovich-Neuber form holds there).
  LayeredHalfSpace(Coating coating, double substrate_E, double substrate_nu);

  /// w / p for the wave number q > 0  [length / pressure]. For no coating 2 (1 - nu^2) / (E q).
  double compliance(double q) const { return wave(q).surface_displacement(); }
  /// The wave of number q > 0 solved (the stresses at any depth). The object must outlive it.
  LayeredWave wave(double q) const;
  /// Poisson's ratio of the material at depth z (the layer's, or the substrate's below them).
  double poisson_at(double z) const;
  /// compliance(q) relative to the bare substrate's, 2 (1 - nu^2) / (E q): 1 for q t -> 0, the
  /// first layer's E*_substrate / E*_layer for q t -> infinity.
  double relative_compliance(double q) const;

  const Coating& coating() const { return coating_; }
  double substrate_E() const { return E_; }
  double substrate_nu() const { return nu_; }
  /// The bare substrate's plane-strain modulus E / (1 - nu^2).
  double substrate_modulus() const { return E_ / (1.0 - nu_ * nu_); }

 private:
  Coating coating_;
  double E_, nu_;
};

/// The surface's response in a contact of indenters with a coated half-space: the compliance
/// of the indenters (their own half-space's, (1 - nu1^2) 2 / (E1 q)) and of the coated body in
/// series, relative to 2 / (E* q) of the indenters and the bare substrate (E* =
/// Material::contact_modulus), so that 1 stands for no coating. Tabulated once, in log(q t1)
/// (t1 the first layer's thickness) over the wave numbers asked for, 600 nodes a decade,
/// Lagrange's cubic between them (within 2e-11); beyond q t1 = 60 the first layer's half-space
/// (to exp(-120)), elsewhere outside the table the layered solution itself.
class SurfaceResponse {
 public:
  /// `indenter_compliance` = (1 - nu1^2) / E1 (0: rigid indenters); the table spans the wave
  /// numbers q_min ... q_max (> 0; by default q t1 from 1e-12 to 60).
  SurfaceResponse(const LayeredHalfSpace& body, double indenter_compliance, double q_min = 0.0,
                  double q_max = 0.0);
  /// The total compliance at wave number q over 2 / (E* q).
  double relative(double q) const;
  /// The same from the layered solution itself (no table): the reference for relative().
  double exact(double q) const;
  double contact_modulus() const { return modulus_; }  ///< E* of indenters and bare substrate

 private:
  LayeredHalfSpace body_;
  double indenter_;
  double modulus_;
  double scale_;              ///< t1
  double low_, high_, step_;  ///< log(q t1) at the first and last nodes, and their spacing
  int intervals_ = 0;
  std::vector<double> values_;  ///< relative() at the nodes
  double deep_ = 1.0;           ///< relative() for q t1 beyond 60
};

}  // namespace pericontact
