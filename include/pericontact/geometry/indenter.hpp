#pragma once
/// Axisymmetric indenter profiles z = f(r) and the isolated-indenter pressure they produce.
#include <memory>
#include <string>
#include <vector>

namespace pericontact {

/// The kinds of profile pericontact knows.
enum class ShapeKind {
  sphere,  ///< paraboloid f = r^2 / (2R), the Hertz approximation of a sphere of radius R
  cone,    ///< f = r tan(alpha)
  power,   ///< f = C r^k, k >= 1
  table,   ///< f(r) tabulated, interpolated by a cubic spline with f'(0) = 0
  flat     ///< flat-ended cylindrical punch of fixed radius: the contact radius is the punch radius
};

/// Name used in input and output ("sphere", "cone", ...).
std::string to_string(ShapeKind kind);

/// An axisymmetric indenter profile.
///
/// For a smooth profile the pressure under an isolated indenter with contact radius a is
/// eq. (1.2) of the seed; pericontact evaluates it in the equivalent Abel form
///   G(r) = (E*/pi) * int_0^{arccosh(a/r)} delta'(r cosh u) du,
///   delta'(t) = t * int_0^{pi/2} sin(phi) * Lap f(t sin(phi)) dphi,      Lap f = f'' + f'/r,
/// where delta(t) is the approach of an isolated indenter whose contact radius is t.
class Indenter {
 public:
  static Indenter sphere(double radius);
  static Indenter cone(double slope);
  static Indenter power(double coefficient, double exponent);
  /// Tabulated profile: radii strictly increasing from 0, heights with f(0) = 0 assumed at r = 0
  /// (a shift of the heights is removed). Throws InputError for malformed tables.
  static Indenter table(std::vector<double> radius, std::vector<double> height,
                        std::string source = "table");
  static Indenter flat(double radius);

  ShapeKind kind() const { return kind_; }
  /// false only for the flat punch.
  bool smooth() const { return kind_ != ShapeKind::flat; }
  /// R for the sphere and the flat punch, NaN otherwise  [length].
  double radius() const { return radius_; }
  /// tan(alpha) for the cone; C for the power law.
  double slope() const { return slope_; }
  double coefficient() const { return slope_; }
  double exponent() const { return exponent_; }
  /// The largest radius at which f is known (infinity except for tables)  [length].
  double max_radius() const;

  /// f(r)  [length].
  double height(double r) const;
  /// Lap f(r) = f''(r) + f'(r)/r  [1/length].
  double laplacian(double r) const;
  /// delta'(t): rate of the isolated approach with the contact radius t  [-].
  double approach_rate(double t) const;
  /// Approach of an isolated indenter with contact radius a: delta(a) = int_0^a delta'(t) dt.
  double isolated_approach(double a) const;
  /// Isolated pressure G(r) on a spot of radius a, per unit E* (multiply by E*)  [-].
  /// For the flat punch: G(r) = 1 / (2 pi a sqrt(a^2 - r^2)), the Boussinesq distribution
  /// per unit load. For r >= a returns 0.
  double isolated_pressure(double r, double a) const;
  /// Isolated load P(a) per unit E*: 2 int_0^a t delta'(t) dt  [length^2].
  double isolated_load(double a) const;
  /// Contact radius of an isolated indenter under the load P (given as P / E*). For the flat
  /// punch, its radius.
  double isolated_contact_radius(double load_over_modulus) const;
  /// Whether the isolated pressure is bounded on the spot: false for the cone and power laws
  /// with k <= 1 (logarithmic peak at the centre) and for the flat punch (edge singularity).
  bool bounded_pressure() const;
  /// Human-readable description, e.g. "sphere R = 1".
  std::string describe() const;
  /// Whether `other` has the same profile f(r) (same shape and parameters; a table: the same
  /// table).
  bool same_profile(const Indenter& other) const;

 private:
  Indenter() = default;
  struct Spline;
  ShapeKind kind_ = ShapeKind::sphere;
  double radius_ = 0.0;
  double slope_ = 0.0;
  double exponent_ = 2.0;
  std::string source_;
  std::shared_ptr<const Spline> spline_;
};

/// The isolated indenter under the same load: Hertz (sphere), Sneddon (cone), Boussinesq (flat
/// punch) or the numerical axisymmetric solution (power law, table).
struct IsolatedReference {
  std::string name;             ///< "Hertz", "Sneddon", "Boussinesq" or "axisymmetric"
  double contact_radius = 0.0;  ///< [length]
  double max_pressure = 0.0;    ///< [pressure]; NaN where the pressure is unbounded
  double mean_pressure = 0.0;   ///< P / (pi a^2)  [pressure]
  double approach = 0.0;        ///< rigid approach of the isolated indenter  [length]
};

/// The isolated indenter under the load P (contact modulus E*).
IsolatedReference isolated_reference(const Indenter& indenter, double contact_modulus, double load);

/// Eq. (1.2) of the seed evaluated literally by adaptive quadrature of the double integral
/// (Laplacian times Galin's kernel H1). Slow; used to validate Indenter::isolated_pressure.
/// Returns G(r) per unit E*.
double galin_pressure_direct(const Indenter& indenter, double r, double a);

}  // namespace pericontact
