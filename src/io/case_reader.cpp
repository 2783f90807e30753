/// Reader of TOML case files (the format is documented key by key in docs/input.md).
///
/// Every check names the dotted key, the value as written and what is allowed, and happens
/// before anything is solved or written, so a front end can reject a case without side effects.
#include "pericontact/io/case_reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "numeric_table.hpp"
#include "pericontact/error.hpp"
#include "pericontact/fft/periodic_method.hpp"
#include "pericontact/io/height_map_reader.hpp"
#include "pericontact/resources.hpp"

namespace pericontact {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string> kTables = {"material", "lattice", "indenter", "level",
                                          "surface",  "load",    "solver",   "sweep",
                                          "stress",   "output",  "friction", "coating"};
const std::vector<std::string> kOutputKeys = {"fields", "formats"};
const std::vector<std::string> kCoatingKeys = {"thickness", "E", "nu"};
const std::vector<std::string> kFrictionKeys = {"coefficient", "direction"};
const std::vector<std::string> kTopLevelKeys = {"title"};
const std::vector<std::string> kMaterialKeys = {
    "contact_modulus", "halfspace_nu", "halfspace_poisson", "indenter_E",
    "indenter_nu",     "halfspace_E",  "halfspace_nu",      "hardness"};
const std::vector<std::string> kYoungKeys = {"indenter_E", "indenter_nu", "halfspace_E",
                                             "halfspace_nu"};
const std::vector<std::string> kLatticeKeys = {"kind", "pitch", "vectors"};
const std::vector<std::string> kLatticeKinds = {"hexagonal", "square", "custom"};
const std::vector<std::string> kIndenterKeys = {"shape",       "radius",   "slope",
                                                "coefficient", "exponent", "file"};
const std::vector<std::string> kShapes = {"sphere", "cone", "power", "table", "flat"};
const std::vector<std::string> kLevelKeys = {"height", "offset",      "shape",    "radius",
                                             "slope",  "coefficient", "exponent", "file"};
constexpr std::size_t kMaxLevels = 64;
/// The [load] keys: the library's load quantities.
const std::vector<std::string>& kLoadKeys = load_quantity_names();
const std::vector<std::string> kSurfaceKeys = {"file", "size", "generate"};
const std::vector<std::string> kGenerateKeys = {"hurst", "rms_slope", "grid",  "seed",
                                                "k_low", "roll_off",  "k_high"};
const std::vector<std::string> kMethods = {"localization", "fft", "both"};
const std::vector<std::string> kSolverKeys = {
    "method",         "rings",          "radial_nodes",
    "angular_nodes",  "use_symmetry",   "load_tolerance",
    "max_iterations", "grid",           "points_per_radius",
    "kernel",         "tolerance",      "fft_max_iterations",
    "threads",        "error_estimate", "entry_loads",
    "far_field",      "far_radius",     "target_error",
    "preconditioner"};
const std::vector<std::string> kSweepKeys = {"quantity", "from",    "to",
                                             "points",   "spacing", "values"};
const std::vector<std::string> kStressKeys = {
    "poisson_ratio", "max_depth",   "points",         "criterion", "yield_stress",
    "mean_stress",   "planes",      "profile_points", "volume",    "volume_depths",
    "map_grid",      "near_radius", "blend_width"};
const std::vector<std::string> kCriteria = {"von_mises", "tresca"};
const std::vector<std::string> kMeanStress = {"seed", "uniaxial_strain", "zero"};

std::string in_quotes(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out.push_back('"');
  out.append(text);
  out.push_back('"');
  return out;
}

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

/// The value of a TOML node as the user wrote it, for error messages.
std::string node_text(const toml::node& node) {
  if (const auto* s = node.as_string()) return in_quotes(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) {
    // A floating-point number reads as one ("2.0", not "2": an integer key says why it is not)
    std::string text = format_value(f->get());
    if (std::isfinite(f->get()) && text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
  }
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      if (i > 0) out += ", ";
      out += node_text(*array->get(i));
    }
    return out + "]";
  }
  if (const auto* table = node.as_table()) {
    std::vector<std::string> keys;
    for (auto&& [key, value] : *table) keys.emplace_back(key.str());
    return "{" + join(keys) + "}";
  }
  return "(date/time)";
}

std::string type_name(const toml::node& node) {
  if (node.is_string()) return "a string";
  if (node.is_integer()) return "an integer";
  if (node.is_floating_point()) return "a floating-point number";
  if (node.is_boolean()) return "a boolean";
  if (node.is_array()) return "an array";
  if (node.is_table()) return "a table";
  return "a date/time";
}

/// One table of the case file with its name for messages ("lattice").
class Section {
 public:
  Section(const toml::table* table, std::string name) : table_(table), name_(std::move(name)) {}

  bool present() const { return table_ != nullptr; }
  const std::string& name() const { return name_; }
  std::string dotted(std::string_view key) const { return name_ + "." + std::string(key); }
  const toml::node* node(std::string_view key) const {
    return table_ == nullptr ? nullptr : table_->get(key);
  }
  bool has(std::string_view key) const { return node(key) != nullptr; }
  std::string text(std::string_view key) const { return node_text(*node(key)); }

  /// Rejects keys outside `allowed`, suggesting the nearest allowed one.
  void check_keys(const std::vector<std::string>& allowed) const {
    if (table_ == nullptr) return;
    for (auto&& [key, value] : *table_) {
      const std::string name(key.str());
      if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
      throw InputError(dotted(name), node_text(value),
                       "unknown key in [" + name_ + "]; " + did_you_mean(name, allowed) +
                           "allowed keys: " + join(allowed));
    }
  }

  /// A real number (integers accepted). NaN is never accepted; infinity only if asked for.
  std::optional<double> number(std::string_view key, bool allow_infinity = false) const {
    const toml::node* n = node(key);
    if (n == nullptr) return std::nullopt;
    double value = 0.0;
    if (const auto* i = n->as_integer()) {
      value = static_cast<double>(i->get());
    } else if (const auto* f = n->as_floating_point()) {
      value = f->get();
    } else {
      throw InputError(dotted(key), node_text(*n), "must be a number, not " + type_name(*n));
    }
    if (std::isnan(value) || (std::isinf(value) && !allow_infinity)) {
      throw InputError(dotted(key), node_text(*n), "must be a finite number");
    }
    return value;
  }

  std::optional<std::int64_t> integer(std::string_view key) const {
    const toml::node* n = node(key);
    if (n == nullptr) return std::nullopt;
    if (const auto* i = n->as_integer()) return i->get();
    throw InputError(dotted(key), node_text(*n),
                     "must be an integer (written without a decimal point), not " + type_name(*n));
  }

  std::optional<std::string> string(std::string_view key) const {
    const toml::node* n = node(key);
    if (n == nullptr) return std::nullopt;
    if (const auto* s = n->as_string()) return std::string(s->get());
    throw InputError(dotted(key), node_text(*n),
                     "must be a string in double quotes, not " + type_name(*n));
  }

  std::optional<bool> boolean(std::string_view key) const {
    const toml::node* n = node(key);
    if (n == nullptr) return std::nullopt;
    if (const auto* b = n->as_boolean()) return b->get();
    throw InputError(dotted(key), node_text(*n), "must be true or false, not " + type_name(*n));
  }

  /// A number that must be given and be > 0.
  double positive(std::string_view key, const std::string& meaning) const {
    const auto value = number(key);
    if (!value) {
      throw InputError(dotted(key), "(missing)", "required: " + meaning + ", a number > 0");
    }
    if (*value <= 0.0) throw InputError(dotted(key), text(key), "must be > 0 (" + meaning + ")");
    return *value;
  }

  /// A string that must be one of `choices`.
  std::string choice(std::string_view key, const std::vector<std::string>& choices,
                     const std::optional<std::string>& fallback = std::nullopt) const {
    auto value = string(key);
    if (!value) {
      if (fallback) return *fallback;
      throw InputError(dotted(key), "(missing)", "required: one of " + join(choices));
    }
    if (std::find(choices.begin(), choices.end(), *value) == choices.end()) {
      throw InputError(dotted(key), in_quotes(*value),
                       did_you_mean(*value, choices) + "allowed: " + join(choices));
    }
    return *value;
  }

  /// A pair of integers [nx, ny], each in [lo, hi]; `allowed` says so in the message.
  std::array<std::int64_t, 2> integer_pair(std::string_view key, std::int64_t lo, std::int64_t hi,
                                           const std::string& allowed) const {
    const toml::node* n = node(key);
    const auto* array = n->as_array();
    if (array == nullptr || array->size() != 2 || !(*array)[0].is_integer() ||
        !(*array)[1].is_integer())
      throw InputError(dotted(key), node_text(*n), allowed);
    const std::array<std::int64_t, 2> pair{(*array)[0].as_integer()->get(),
                                           (*array)[1].as_integer()->get()};
    for (const auto v : pair)
      if (v < lo || v > hi) throw InputError(dotted(key), node_text(*n), allowed);
    return pair;
  }

  /// Rejects any of `keys` that is present: they do not apply in this context.
  void forbid(const std::vector<std::string>& keys, const std::string& reason) const {
    for (const auto& key : keys) {
      if (has(key)) throw InputError(dotted(key), text(key), reason);
    }
  }

 private:
  const toml::table* table_;
  std::string name_;
};

/// The table `name` at the top level, or nullptr; a non-table under that name is an error.
const toml::table* sub_table(const toml::table& root, const std::string& name) {
  const toml::node* n = root.get(name);
  if (n == nullptr) return nullptr;
  if (const auto* table = n->as_table()) return table;
  throw InputError(name, node_text(*n), "must be a table, written [" + name + "]");
}

void check_top_level(const toml::table& root) {
  for (auto&& [key, value] : root) {
    const std::string name(key.str());
    if (std::find(kTables.begin(), kTables.end(), name) != kTables.end()) continue;
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), name) != kTopLevelKeys.end()) {
      continue;
    }
    std::vector<std::string> known = kTables;
    known.insert(known.end(), kTopLevelKeys.begin(), kTopLevelKeys.end());
    throw InputError(name, node_text(value),
                     std::string("unknown ") + (value.is_table() ? "table" : "key") +
                         " at the top level; " + did_you_mean(name, known) + "allowed tables: " +
                         join(kTables) + "; allowed keys: " + join(kTopLevelKeys));
  }
}

/// Calls a core factory; an InputError it raises is given the table's prefix if it lacks one.
template <class Factory>
auto with_prefix(const std::string& table, Factory&& factory) {
  try {
    return factory();
  } catch (const InputError& error) {
    if (error.key().rfind(table + ".", 0) == 0) throw;
    throw InputError(table + "." + error.key(), error.value(), error.allowed());
  }
}

/// Runs a library check; an InputError it raises is given the case file's `key` and `text`
/// (the value as written) and keeps what is allowed.
template <class Check>
auto keyed(const std::string& key, const std::string& text, Check&& check) {
  try {
    return check();
  } catch (const InputError& error) {
    throw InputError(key, text, error.allowed());
  }
}

/// An integer of the file as an int, saturated (so that a range check still rejects it).
int clamped(std::int64_t value) {
  return static_cast<int>(std::clamp<std::int64_t>(value, std::numeric_limits<int>::min(),
                                                   std::numeric_limits<int>::max()));
}

/// Runs an options struct's own check; its InputError, which names a field, is given the key of
/// the section (`key_of` maps a field to its key where the two differ) and the value as written.
template <class Validate>
void validated(const Section& section, Validate&& validate,
               const std::function<std::string(const std::string&)>& key_of = {}) {
  try {
    validate();
  } catch (const InputError& error) {
    const std::string key = key_of ? key_of(error.key()) : error.key();
    throw InputError(section.dotted(key), section.has(key) ? section.text(key) : error.value(),
                     error.allowed());
  }
}

// ---------------------------------------------------------------------------------------------
// [material]

/// Poisson ratio in (-1, 0.5].
double poisson(const Section& section, std::string_view key, std::optional<double> fallback) {
  const auto value = section.number(key);
  if (!value) {
    if (fallback) return *fallback;
    throw InputError(section.dotted(key), "(missing)", "required: a Poisson ratio in (-1, 0.5]");
  }
  if (!(*value > -1.0 && *value <= 0.5)) {
    throw InputError(section.dotted(key), section.text(key),
                     "a Poisson ratio must lie in (-1, 0.5]");
  }
  return *value;
}

/// indenter_E: a number > 0, inf (TOML float) or the strings "inf", "infinity", "rigid".
/// Omitted means a rigid indenter.
double indenter_modulus(const Section& section) {
  const toml::node* n = section.node("indenter_E");
  if (n == nullptr) return std::numeric_limits<double>::infinity();
  const std::string allowed = "must be > 0, or inf / \"inf\" / \"rigid\" for a rigid indenter";
  if (const auto* s = n->as_string()) {
    const std::string word = lower(s->get());
    if (word == "inf" || word == "infinity" || word == "rigid") {
      return std::numeric_limits<double>::infinity();
    }
    throw InputError(section.dotted("indenter_E"), node_text(*n), allowed);
  }
  if (!n->is_number()) throw InputError(section.dotted("indenter_E"), node_text(*n), allowed);
  const double value = *section.number("indenter_E", /*allow_infinity=*/true);
  if (!(value > 0.0)) throw InputError(section.dotted("indenter_E"), node_text(*n), allowed);
  return value;
}

Material read_material(const Section& section, Json& resolved) {
  if (!section.present()) {
    throw InputError("material", "(missing)",
                     "required: a [material] table with contact_modulus, or with halfspace_E and "
                     "halfspace_nu (and indenter_E, indenter_nu for an elastic indenter)");
  }
  section.check_keys(kMaterialKeys);
  const bool young = std::any_of(kYoungKeys.begin(), kYoungKeys.end(),
                                 [&](const std::string& key) { return section.has(key); });
  // The half-space's Poisson ratio is halfspace_nu; halfspace_poisson is its old name.
  if (section.has("halfspace_nu") && section.has("halfspace_poisson"))
    throw InputError("material.halfspace_poisson", section.text("halfspace_poisson"),
                     "is the old name of material.halfspace_nu, which is also given: give the "
                     "half-space's Poisson ratio once");
  const std::string nu_key =
      section.has("halfspace_poisson") ? "halfspace_poisson" : "halfspace_nu";
  if (section.has("contact_modulus")) {
    section.forbid({"indenter_E", "indenter_nu", "halfspace_E"},
                   "give either material.contact_modulus or the Young moduli and Poisson ratios "
                   "(indenter_E, indenter_nu, halfspace_E, halfspace_nu), not both; "
                   "contact_modulus is also given");
    const double modulus = section.positive("contact_modulus", "the contact modulus E*");
    const double nu = poisson(section, nu_key, 0.3);
    resolved = {{"contact_modulus", modulus}, {"halfspace_nu", nu}};
    return with_prefix("material", [&] { return Material::from_contact_modulus(modulus, nu); });
  }
  if (!young && !section.has("halfspace_poisson")) {
    throw InputError("material.contact_modulus", "(missing)",
                     "required: contact_modulus, or halfspace_E and halfspace_nu (with indenter_E "
                     "and indenter_nu for an elastic indenter)");
  }
  const double indenter_E = indenter_modulus(section);
  const bool rigid = std::isinf(indenter_E);
  // A rigid indenter's Poisson ratio does not enter E*; it is checked if given, else 0.
  const double indenter_nu =
      poisson(section, "indenter_nu", rigid ? std::optional<double>(0.0) : std::nullopt);
  const double halfspace_E = section.positive("halfspace_E", "Young's modulus of the half-space");
  const double halfspace_nu = poisson(section, nu_key, std::nullopt);
  Material material = with_prefix("material", [&] {
    return Material::from_young(indenter_E, indenter_nu, halfspace_E, halfspace_nu);
  });
  resolved = {{"contact_modulus", material.contact_modulus},
              {"indenter_E", rigid ? Json("inf") : Json(indenter_E)},
              {"indenter_nu", indenter_nu},
              {"rigid_indenter", rigid},
              {"halfspace_E", halfspace_E},
              {"halfspace_nu", halfspace_nu}};
  return material;
}

// ---------------------------------------------------------------------------------------------
// [lattice]

Vec2 read_vector(const toml::array& vectors, std::size_t index) {
  const toml::node& n = *vectors.get(index);
  const std::string allowed =
      "must be two vectors of two numbers, e.g. vectors = [[1.0, 0.0], [0.5, 0.866]]";
  const auto* pair = n.as_array();
  if (pair == nullptr || pair->size() != 2) {
    throw InputError("lattice.vectors",
                     node_text(*vectors.get(0)) + ", " + node_text(*vectors.get(1)),
                     allowed + "; vector " + std::to_string(index + 1) + " is " + node_text(n));
  }
  Vec2 v{};
  for (std::size_t k = 0; k < 2; ++k) {
    const toml::node& component = *pair->get(k);
    if (const auto* i = component.as_integer()) {
      v[k] = static_cast<double>(i->get());
    } else if (const auto* f = component.as_floating_point(); f && std::isfinite(f->get())) {
      v[k] = f->get();
    } else {
      throw InputError("lattice.vectors", node_text(n),
                       allowed + "; component " + node_text(component) + " is not a finite number");
    }
  }
  return v;
}

Lattice read_lattice(const Section& section, Json& resolved) {
  if (!section.present()) {
    throw InputError("lattice", "(missing)",
                     "required: a [lattice] table with kind and pitch (or kind = \"custom\" and "
                     "vectors)");
  }
  section.check_keys(kLatticeKeys);
  const std::string kind = section.choice("kind", kLatticeKinds);
  std::optional<Lattice> lattice;
  resolved = {{"kind", kind}};
  if (kind == "custom") {
    section.forbid({"pitch"},
                   "a custom lattice is given by lattice.vectors alone; pitch is for "
                   "\"hexagonal\" and \"square\"");
    const toml::node* n = section.node("vectors");
    if (n == nullptr) {
      throw InputError("lattice.vectors", "(missing)",
                       "required for kind = \"custom\": two primitive vectors, e.g. "
                       "[[1.0, 0.0], [0.5, 0.866]]");
    }
    const auto* vectors = n->as_array();
    if (vectors == nullptr || vectors->size() != 2) {
      throw InputError("lattice.vectors", node_text(*n),
                       "must be two vectors of two numbers, e.g. [[1.0, 0.0], [0.5, 0.866]]");
    }
    const Vec2 a = read_vector(*vectors, 0);
    const Vec2 b = read_vector(*vectors, 1);
    lattice = keyed("lattice.vectors", node_text(*n), [&] { return Lattice::custom(a, b); });
  } else {
    section.forbid({"vectors"}, "vectors are only for kind = \"custom\"; \"" + kind +
                                    "\" is given by lattice.pitch");
    const double pitch = section.positive("pitch", "the nearest-neighbour distance l");
    lattice = with_prefix("lattice", [&] {
      return kind == "hexagonal" ? Lattice::hexagonal(pitch) : Lattice::square(pitch);
    });
    resolved["pitch"] = pitch;
  }
  resolved["vectors"] = {{lattice->first()[0], lattice->first()[1]},
                         {lattice->second()[0], lattice->second()[1]}};
  resolved["nearest_distance"] = lattice->nearest_distance();
  resolved["cell_area"] = lattice->cell_area();
  resolved["density"] = lattice->density();
  return *lattice;
}

// ---------------------------------------------------------------------------------------------
// [indenter]

struct Profile {
  std::vector<double> radius;
  std::vector<double> height;
};

/// Reads a two-column profile r, f: an optional header line, then at least 4 numeric rows with
/// radii strictly increasing from 0. Blank lines and lines starting with '#' are skipped.
Profile read_profile(const fs::path& path, const std::string& given, const std::string& key) {
  Profile profile;
  for (const NumericRow& row : read_numeric_rows(path, key, in_quotes(given), true)) {
    const std::string where = "line " + std::to_string(row.line) + " of " + path.string();
    const std::vector<double>& numbers = row.values;
    if (numbers.size() != 2) {
      throw InputError(
          key, in_quotes(given),
          where + ": expected two columns r, f, found " + std::to_string(numbers.size()));
    }
    const std::size_t index = profile.radius.size() + 1;
    if (index == 1 && numbers[0] != 0.0) {
      throw InputError(
          key, in_quotes(given),
          where + " (row 1): the radii must start at r = 0, found r = " + format_value(numbers[0]));
    }
    if (index > 1 && !(numbers[0] > profile.radius.back())) {
      throw InputError(
          key, in_quotes(given),
          where + " (row " + std::to_string(index) +
              "): the radii must increase strictly, found r = " + format_value(numbers[0]) +
              " after " + format_value(profile.radius.back()));
    }
    profile.radius.push_back(numbers[0]);
    profile.height.push_back(numbers[1]);
  }
  if (profile.radius.size() < 4) {
    throw InputError(key, in_quotes(given),
                     path.string() + " has " + std::to_string(profile.radius.size()) +
                         " data rows; a profile needs at least 4 rows r, f");
  }
  return profile;
}

Indenter read_indenter(const Section& section, const std::string& base_dir, Json& resolved) {
  if (!section.present()) {
    throw InputError("indenter", "(missing)",
                     "required: an [indenter] table with shape = one of " + join(kShapes));
  }
  section.check_keys(kIndenterKeys);
  const std::string shape = section.choice("shape", kShapes);
  std::vector<std::string> used;
  if (shape == "sphere" || shape == "flat") used = {"radius"};
  if (shape == "cone") used = {"slope"};
  if (shape == "power") used = {"coefficient", "exponent"};
  if (shape == "table") used = {"file"};
  for (const auto& key : kIndenterKeys) {
    if (key == "shape" || std::find(used.begin(), used.end(), key) != used.end()) continue;
    section.forbid({key}, "not used by shape = \"" + shape + "\", which takes " + join(used));
  }
  resolved = {{"shape", shape}};
  if (shape == "sphere") {
    const double radius = section.positive("radius", "the radius of curvature R");
    resolved["radius"] = radius;
    return with_prefix(section.name(), [&] { return Indenter::sphere(radius); });
  }
  if (shape == "flat") {
    const double radius = section.positive("radius", "the punch radius");
    resolved["radius"] = radius;
    return with_prefix(section.name(), [&] { return Indenter::flat(radius); });
  }
  if (shape == "cone") {
    const double slope = section.positive("slope", "tan(alpha) of the cone's flank");
    resolved["slope"] = slope;
    return with_prefix(section.name(), [&] { return Indenter::cone(slope); });
  }
  if (shape == "power") {
    const double coefficient = section.positive("coefficient", "C in f = C r^k");
    const auto exponent = section.number("exponent");
    if (!exponent) {
      throw InputError(section.dotted("exponent"), "(missing)", "required: k >= 1 in f = C r^k");
    }
    if (*exponent < 1.0) {
      throw InputError(section.dotted("exponent"), section.text("exponent"),
                       "must be >= 1 (k in f = C r^k)");
    }
    resolved["coefficient"] = coefficient;
    resolved["exponent"] = *exponent;
    return with_prefix(section.name(), [&] { return Indenter::power(coefficient, *exponent); });
  }
  // shape == "table"
  const auto file = section.string("file");
  if (!file || file->empty()) {
    throw InputError(section.dotted("file"), file ? in_quotes(*file) : "(missing)",
                     "required for shape = \"table\": a CSV file with columns r, f");
  }
  fs::path path(*file);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  path = path.lexically_normal();
  Profile profile = read_profile(path, *file, section.dotted("file"));
  resolved["file"] = *file;
  resolved["path"] = path.string();
  resolved["rows"] = profile.radius.size();
  resolved["max_radius"] = profile.radius.back();
  return with_prefix(section.name(), [&] {
    return Indenter::table(std::move(profile.radius), std::move(profile.height), path.string());
  });
}

// ---------------------------------------------------------------------------------------------
// [[level]]

/// The level's `offset = [x, y]`.
Vec2 read_offset(const Section& section) {
  const toml::node* n = section.node("offset");
  const std::string allowed = "must be two numbers [x, y], the level's position in the cell";
  const auto* pair = n->as_array();
  if (pair == nullptr || pair->size() != 2)
    throw InputError(section.dotted("offset"), node_text(*n), allowed);
  Vec2 v{};
  for (std::size_t k = 0; k < 2; ++k) {
    const toml::node& c = *pair->get(k);
    if (const auto* i = c.as_integer()) {
      v[k] = static_cast<double>(i->get());
    } else if (const auto* f = c.as_floating_point(); f && std::isfinite(f->get())) {
      v[k] = f->get();
    } else {
      throw InputError(section.dotted("offset"), node_text(*n), allowed);
    }
  }
  return v;
}

/// The default positions of k levels: the seed's Fig. 2a on a hexagonal lattice (k <= 3: the
/// sublattices interleave into a triangular lattice of pitch l / sqrt 3), the checkerboard on a
/// square lattice (k = 2). Empty where there is none.
std::vector<Vec2> default_offsets(const Lattice& lattice, std::size_t k) {
  const Vec2 a = lattice.first(), b = lattice.second();
  if (k == 1) return {{0.0, 0.0}};
  if (lattice.kind() == "hexagonal" && k <= 3) {
    const Vec2 third{(a[0] + b[0]) / 3.0, (a[1] + b[1]) / 3.0};
    std::vector<Vec2> out{{0.0, 0.0}, third, {2.0 * third[0], 2.0 * third[1]}};
    out.resize(k);
    return out;
  }
  if (lattice.kind() == "square" && k == 2)
    return {{0.0, 0.0}, {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])}};
  return {};
}

/// The [[level]] array: one site of the basis per level, its indenter the [indenter] table's
/// unless the level gives its own keys (with `shape`, the level's keys alone describe it).
std::vector<Site> read_levels(const toml::node& node, const toml::table* indenter_table,
                              const Lattice& lattice, const std::string& base_dir, Json& resolved) {
  const auto* array = node.as_array();
  const std::string written = "must be an array of tables, written [[level]] (one per level)";
  if (array == nullptr || array->empty() || !array->is_array_of_tables())
    throw InputError("level", node_text(node), written);
  if (array->size() > kMaxLevels)
    throw InputError("level", std::to_string(array->size()) + " levels",
                     "at most " + std::to_string(kMaxLevels) + " levels");
  std::vector<Site> sites;
  std::vector<bool> has_offset;
  resolved = Json::array();
  for (std::size_t m = 0; m < array->size(); ++m) {
    const toml::table& table = *array->get(m)->as_table();
    const std::string name = "level[" + std::to_string(m + 1) + "]";
    const Section section(&table, name);
    section.check_keys(kLevelKeys);
    const double height = section.number("height").value_or(0.0);
    // The level's indenter: its own keys over the [indenter] table's (or alone, with shape).
    toml::table merged;
    bool own = false;
    if (indenter_table != nullptr && !section.has("shape"))
      for (auto&& [key, value] : *indenter_table) merged.insert_or_assign(key, value);
    for (auto&& [key, value] : table) {
      const std::string k(key.str());
      if (k == "height" || k == "offset") continue;
      merged.insert_or_assign(key, value);
      own = true;
    }
    if (merged.empty())
      throw InputError(name + ".shape", "(missing)",
                       "no [indenter] table to share: give the level's shape and its keys, or an "
                       "[indenter] table");
    Json indenter_json;
    Site site{{0.0, 0.0},
              read_indenter(Section(&merged, own ? name : std::string("indenter")), base_dir,
                            indenter_json),
              height};
    indenter_json["description"] = site.indenter.describe();
    has_offset.push_back(section.has("offset"));
    if (section.has("offset")) site.position = read_offset(section);
    sites.push_back(site);
    resolved.push_back({{"height", site.height}, {"indenter", indenter_json}});
  }
  const bool any = std::find(has_offset.begin(), has_offset.end(), true) != has_offset.end();
  if (!any) {
    const std::vector<Vec2> offsets = default_offsets(lattice, sites.size());
    if (offsets.empty())
      throw InputError("level[2].offset", "(missing)",
                       "required: without offsets, levels are placed for a hexagonal lattice "
                       "(up to 3 levels, the seed's Fig. 2a) or a square lattice (2 levels, the "
                       "checkerboard); give every level's offset = [x, y] for " +
                           std::to_string(sites.size()) + " levels on a " + lattice.kind() +
                           " lattice");
    for (std::size_t m = 0; m < sites.size(); ++m) sites[m].position = offsets[m];
  } else {
    for (std::size_t m = 0; m < sites.size(); ++m)
      if (!has_offset[m])
        throw InputError("level[" + std::to_string(m + 1) + "].offset", "(missing)",
                         "required once any level gives an offset: every level's position in "
                         "the cell, [x, y]");
  }
  for (std::size_t m = 0; m < sites.size(); ++m)
    resolved[m]["offset"] = {sites[m].position[0], sites[m].position[1]};
  return sites;
}

// ---------------------------------------------------------------------------------------------
// [load] and load quantities

/// Checks that `quantity` names a load and suits the problem; errors carry `key` and `value`.
void check_quantity(const Problem& problem, const std::string& quantity, const std::string& key,
                    const std::string& value) {
  keyed(key, value, [&] { check_load_quantity(problem, load_quantity(quantity)); });
}

/// A value of the load `quantity`, given under `key`.
void check_load_value(const std::string& quantity, const std::string& key, const std::string& text,
                      double value) {
  keyed(key, text, [&] { check_load_value(load_quantity(quantity), value); });
}

std::optional<CaseLoad> read_load(const Section& section, const Problem& problem, Json& resolved) {
  if (!section.present()) return std::nullopt;
  section.check_keys(kLoadKeys);
  std::optional<std::string> quantity;
  for (const auto& key : kLoadKeys) {
    if (!section.has(key)) continue;
    if (quantity) {
      throw InputError(section.dotted(key), section.text(key),
                       "give only one load; load." + *quantity + " = " + section.text(*quantity) +
                           " is also given");
    }
    quantity = key;
  }
  if (!quantity) {
    throw InputError("load", "(empty)",
                     "[load] must give one of " + join(kLoadKeys) + " (or leave out [load])");
  }
  const double value = *section.number(*quantity);
  const LoadSpec spec = keyed(section.dotted(*quantity), section.text(*quantity),
                              [&] { return to_load(problem, load_quantity(*quantity), value); });
  resolved = {
      {"given", {{*quantity, value}}}, {"kind", to_string(spec.kind)}, {"value", spec.value}};
  return CaseLoad{load_quantity(*quantity), value, spec};
}

// ---------------------------------------------------------------------------------------------
// [solver]

SolverOptions read_solver(const Section& section, Json& resolved, bool surface) {
  section.check_keys(kSolverKeys);
  SolverOptions solver;
  LocalizationOptions& options = solver.localization;
  FftMethodOptions& fft = solver.fft;
  const std::string method =
      section.choice("method", kMethods, std::string(surface ? "fft" : "localization"));
  solver.method = method_from_string(method);
  if (surface && method != "fft") {
    throw InputError("solver.method", in_quotes(method),
                     "a [surface] height map is solved by the FFT method only: method = \"fft\"");
  }
  if (section.has("grid")) {
    const std::string allowed =
        "must be [nx, ny], two integers in [2, 16384] (pixels along x and y)";
    const auto [nx, ny] = section.integer_pair("grid", 2, kMaxGridSide, allowed);
    if (!grid_shape_allowed(nx, ny)) {
      throw InputError("solver.grid", section.text("grid"),
                       allowed + ", at most 2^28 = 268435456 in all");
    }
    if (section.has("points_per_radius")) {
      throw InputError("solver.points_per_radius", section.text("points_per_radius"),
                       "give either solver.grid or solver.points_per_radius, not both");
    }
    if (surface) {
      throw InputError("solver.grid", section.text("grid"),
                       "a [surface] height map defines its own grid (the array's shape)");
    }
    fft.nx = static_cast<int>(nx);
    fft.ny = static_cast<int>(ny);
  }
  if (auto ppr = section.number("points_per_radius")) {
    if (surface) {
      throw InputError("solver.points_per_radius", section.text("points_per_radius"),
                       "a [surface] height map defines its own grid (the array's shape)");
    }
    fft.points_per_radius = *ppr;
  }
  const std::string kernel =
      section.choice("kernel", {"spectral", "pixel"}, std::string("spectral"));
  fft.solver.kernel = kernel == "pixel" ? FftKernel::pixel : FftKernel::spectral;
  if (auto tolerance = section.number("tolerance")) fft.solver.tolerance = *tolerance;
  if (auto n = section.integer("fft_max_iterations")) fft.solver.max_iterations = clamped(*n);
  if (auto n = section.integer("threads")) fft.solver.threads = clamped(*n);
  if (auto estimate = section.boolean("error_estimate")) fft.error_estimate = *estimate;
  if (auto target = section.number("target_error")) fft.target_error = *target;
  if (auto preconditioner = section.boolean("preconditioner"))
    fft.solver.preconditioner = *preconditioner;
  if (auto entry = section.boolean("entry_loads")) solver.entry_loads = *entry;
  if (auto n = section.integer("rings")) options.rings = clamped(*n);
  {
    const std::string far =
        section.choice("far_field", {"auto", "nominal", "lattice"}, std::string("auto"));
    options.far_field = far == "lattice"   ? FarField::lattice
                        : far == "nominal" ? FarField::nominal
                                           : FarField::automatic;
  }
  if (auto r = section.number("far_radius")) options.far_radius = *r;
  if (auto n = section.integer("radial_nodes")) options.radial_nodes = clamped(*n);
  if (auto n = section.integer("angular_nodes")) options.angular_nodes = clamped(*n);
  if (auto symmetry = section.boolean("use_symmetry")) options.use_symmetry = *symmetry;
  if (auto tolerance = section.number("load_tolerance")) options.load_tolerance = *tolerance;
  if (auto n = section.integer("max_iterations")) options.max_iterations = clamped(*n);
  // The ranges are the options' own: their errors name the field, given here the key.
  validated(section, [&] { options.validate(); });
  validated(
      section, [&] { fft.validate(); },
      [](const std::string& field) {
        return field == "max_iterations" ? std::string("fft_max_iterations") : field;
      });
  resolved = {
      {"method", method},
      {"rings", options.rings},
      {"far_field", to_string(options.far_field)},
      {"far_radius", options.far_radius},
      {"radial_nodes", options.radial_nodes},
      {"angular_nodes", options.angular_nodes},
      {"use_symmetry", options.use_symmetry},
      {"load_tolerance", options.load_tolerance},
      {"max_iterations", options.max_iterations},
      {"grid", fft.nx > 0 ? Json::array({fft.nx, fft.ny}) : Json(nullptr)},
      {"points_per_radius", fft.nx > 0 || surface ? Json(nullptr) : Json(fft.points_per_radius)},
      {"kernel", kernel},
      {"tolerance", fft.solver.tolerance},
      {"fft_max_iterations", fft.solver.max_iterations},
      {"threads", fft.solver.threads},
      {"error_estimate", fft.error_estimate},
      {"target_error", fft.target_error},
      {"preconditioner", fft.solver.preconditioner},
      {"entry_loads", solver.entry_loads}};
  return solver;
}

// ---------------------------------------------------------------------------------------------
// [stress]

/// A finite number from an array element, or an InputError for the whole key.
double array_number(const toml::node& element, const std::string& key, const std::string& whole,
                    const std::string& allowed) {
  if (const auto* i = element.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = element.as_floating_point(); f && std::isfinite(f->get())) return f->get();
  throw InputError(key, whole, allowed + "; " + node_text(element) + " is not a finite number");
}

/// A list of distinct strings, each one of `choices` (an empty list is allowed).
std::vector<std::string> string_list(const Section& section, const std::string& key,
                                     const std::vector<std::string>& choices,
                                     const std::vector<std::string>& fallback) {
  const toml::node* n = section.node(key);
  if (n == nullptr) return fallback;
  const std::string allowed = "must be a list of distinct names from " + join(choices) + ", e.g. " +
                              key + " = [\"" + choices.front() + "\"]";
  const auto* array = n->as_array();
  if (array == nullptr) throw InputError(section.dotted(key), node_text(*n), allowed);
  std::vector<std::string> out;
  for (const auto& element : *array) {
    const auto* text = element.as_string();
    if (text == nullptr) throw InputError(section.dotted(key), node_text(*n), allowed);
    const std::string name(text->get());
    if (std::find(choices.begin(), choices.end(), name) == choices.end())
      throw InputError(
          section.dotted(key), node_text(*n),
          in_quotes(name) + " is not allowed; " + did_you_mean(name, choices) + allowed);
    if (std::find(out.begin(), out.end(), name) != out.end())
      throw InputError(section.dotted(key), node_text(*n),
                       in_quotes(name) + " is given twice; " + allowed);
    out.push_back(name);
  }
  return out;
}

/// [friction]: full sliding with Coulomb friction (the coefficient, the sliding direction in
/// degrees from x).
Friction read_friction(const Section& section, const Material& material, Json& resolved) {
  Friction out;
  if (!section.present()) return out;
  section.check_keys(kFrictionKeys);
  out.coefficient = section.number("coefficient").value_or(0.0);
  const double degrees = section.number("direction").value_or(0.0);
  out.direction = degrees * std::numbers::pi / 180.0;
  if (!(out.coefficient >= 0.0 && out.coefficient <= 1.0))
    throw InputError("friction.coefficient", section.text("coefficient"),
                     "the Coulomb coefficient mu of full sliding, 0 ... 1");
  if (!(std::abs(degrees) <= 3600.0))
    throw InputError("friction.direction", section.text("direction"),
                     "the sliding direction in degrees from the x axis, -3600 ... 3600");
  resolved = {{"coefficient", out.coefficient},
              {"direction", degrees},
              {"dundurs_beta", material.dundurs_beta ? Json(*material.dundurs_beta) : Json()}};
  return out;
}

/// [output]: which grid fields are written, in which formats.
OutputOptions read_output(const Section& section, Json& resolved) {
  section.check_keys(kOutputKeys);
  OutputOptions out;
  out.fields = string_list(section, "fields", output_field_names(), out.fields);
  out.formats = string_list(section, "formats", output_format_names(), out.formats);
  resolved = {{"fields", out.fields}, {"formats", out.formats}};
  return out;
}

/// [stress]; `poisson_ratio` receives the half-space's Poisson ratio: the material's, or
/// stress.poisson_ratio (the old name of material.halfspace_nu), which must then agree with it.
StressReportOptions read_stress(const Section& section, const Section& material_section,
                                const Problem& problem, double& poisson_ratio, Json& resolved) {
  section.check_keys(kStressKeys);
  StressReportOptions out;
  const double material_nu = problem.material.halfspace_nu;
  const bool material_gives_nu =
      material_section.has("halfspace_poisson") || material_section.has("halfspace_nu");
  poisson_ratio = poisson(section, "poisson_ratio", material_nu);
  if (section.has("poisson_ratio") && material_gives_nu &&
      std::abs(poisson_ratio - material_nu) > 1e-12)
    throw InputError("stress.poisson_ratio", section.text("poisson_ratio"),
                     "differs from the material's half-space Poisson ratio " +
                         format_value(material_nu) +
                         "; the stresses are the half-space's own: give it once");
  // Depths and points against the cell: beyond these bounds the stresses are those of the
  // nominal pressure long before, and squares of the coordinates overflow.
  const double l = problem.lattice.nearest_distance();
  const double deepest = 1e4 * l, farthest = 1e6 * l;
  const std::string depths = "at most 1e4 nearest-neighbour distances, " + format_value(deepest);
  if (section.has("max_depth")) {
    out.max_depth = section.positive("max_depth", "the depth the profiles reach");
    if (!(out.max_depth <= deepest))
      throw InputError("stress.max_depth", section.text("max_depth"), "must be " + depths);
  }
  if (const auto n = section.integer("points")) out.points = clamped(*n);
  const std::string criterion = section.choice("criterion", kCriteria, std::string("von_mises"));
  out.criterion = criterion == "tresca" ? YieldCriterion::tresca : YieldCriterion::von_mises;
  if (section.has("yield_stress"))
    out.yield_stress = section.positive("yield_stress", "the yield stress Y");
  const std::string mean = section.choice("mean_stress", kMeanStress, std::string("seed"));
  out.field.mean_stress = mean == "seed"              ? MeanStress::seed
                          : mean == "uniaxial_strain" ? MeanStress::uniaxial_strain
                                                      : MeanStress::zero;
  if (section.has("planes")) {
    const toml::node* n = section.node("planes");
    const std::string allowed = "must be a list of depths >= 0, e.g. planes = [0.0, 0.08]";
    const auto* array = n->as_array();
    if (array == nullptr || array->empty() || array->size() > 1000)
      throw InputError("stress.planes", node_text(*n), allowed + " (1 to 1000 of them)");
    for (const auto& element : *array) {
      const double z = array_number(element, "stress.planes", node_text(*n), allowed);
      if (z < 0.0) throw InputError("stress.planes", node_text(*n), allowed);
      if (!(z <= deepest))
        throw InputError("stress.planes", node_text(*n), "each depth must be " + depths);
      out.planes.push_back(z);
    }
  }
  if (section.has("profile_points")) {
    const toml::node* n = section.node("profile_points");
    const std::string allowed =
        "must be a list of [x, y] points, e.g. profile_points = [[0.1, 0.0], [0.2, 0.05]]";
    const auto* array = n->as_array();
    if (array == nullptr || array->empty() || array->size() > 1000)
      throw InputError("stress.profile_points", node_text(*n), allowed + " (1 to 1000 of them)");
    for (const auto& element : *array) {
      const auto* pair = element.as_array();
      if (pair == nullptr || pair->size() != 2)
        throw InputError("stress.profile_points", node_text(*n),
                         allowed + "; " + node_text(element) + " is not [x, y]");
      out.profile_points.push_back(
          {array_number(*pair->get(0), "stress.profile_points", node_text(*n), allowed),
           array_number(*pair->get(1), "stress.profile_points", node_text(*n), allowed)});
      for (const double x : out.profile_points.back())
        if (!(std::abs(x) <= farthest))
          throw InputError("stress.profile_points", node_text(*n),
                           "each coordinate must be at most 1e6 nearest-neighbour distances, " +
                               format_value(farthest) +
                               " (the stresses are periodic: give a point of the cell)");
    }
  }
  if (const auto v = section.boolean("volume")) out.volume = *v;
  if (const auto n = section.integer("volume_depths")) out.volume_depths = clamped(*n);
  if (section.has("map_grid")) {
    const auto [nx, ny] =
        section.integer_pair("map_grid", 2, 4096, "must be [nx, ny], two integers in [2, 4096]");
    out.field.map_nx = static_cast<int>(nx);
    out.field.map_ny = static_cast<int>(ny);
  }
  if (section.has("near_radius"))
    out.field.spot.near_radius = section.positive("near_radius", "the exact spots' radius");
  if (const auto w = section.number("blend_width")) {
    if (*w < 0.0)
      throw InputError("stress.blend_width", section.text("blend_width"),
                       "must be >= 0 (0 = the seed's sharp circle)");
    out.field.spot.blend_width = *w;
  }
  validated(section, [&] { out.validate(); });
  SpotStressOptions spot;
  validated(section, [&] { spot = resolve_spot_options(problem.lattice, out.field.spot); });
  resolved = {{"max_depth", out.max_depth > 0.0 ? Json(out.max_depth) : Json("from the spots")},
              {"points", out.points},
              {"criterion", criterion},
              {"mean_stress", mean},
              {"planes", out.planes},
              {"volume", out.volume},
              {"volume_depths", out.volume_depths},
              {"near_radius", spot.near_radius},
              {"blend_width", spot.blend_width}};
  resolved["yield_stress"] = out.yield_stress ? Json(*out.yield_stress) : Json(nullptr);
  Json points = Json::array();
  for (const auto& p : out.profile_points) points.push_back({p[0], p[1]});
  resolved["profile_points"] = points;
  if (out.field.map_nx > 0) resolved["map_grid"] = {out.field.map_nx, out.field.map_ny};
  return out;
}

// ---------------------------------------------------------------------------------------------
// [sweep]

std::optional<SweepSpec> read_sweep(const Section& section, const Problem& problem,
                                    Json& resolved) {
  if (!section.present()) return std::nullopt;
  section.check_keys(kSweepKeys);
  SweepSpec sweep;
  const auto quantity = section.string("quantity");
  if (!quantity) {
    throw InputError("sweep.quantity", "(missing)", "required: one of " + join(kLoadKeys));
  }
  check_quantity(problem, *quantity, "sweep.quantity", in_quotes(*quantity));
  sweep.quantity = load_quantity(*quantity);
  const std::string name = *quantity;
  resolved = {{"quantity", name}};

  if (section.has("values")) {
    for (const auto& key : {"from", "to", "points", "spacing"}) {
      section.forbid({key},
                     "give either sweep.values or sweep.from, to, points (and spacing), "
                     "not both; values is also given");
    }
    const toml::node* n = section.node("values");
    const auto* array = n->as_array();
    if (array == nullptr || array->empty()) {
      throw InputError("sweep.values", node_text(*n),
                       "must be a non-empty array of loads, e.g. [0.01, 0.02, 0.05]");
    }
    if (array->size() > kMaxSweepPoints)
      throw InputError("sweep.values", std::to_string(array->size()) + " values",
                       "at most " + std::to_string(kMaxSweepPoints) + " points in one sweep");
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& item = *array->get(i);
      const std::string allowed = "value " + std::to_string(i + 1) + " is " + node_text(item);
      const double value = array_number(item, "sweep.values", node_text(*n), allowed);
      check_load_value(name, "sweep.values", node_text(*n), value);
      sweep.values.push_back(value);
    }
    resolved["values"] = sweep.values;
    resolved["points"] = sweep.values.size();
    return sweep;
  }

  const auto from = section.number("from");
  const auto to = section.number("to");
  if (!from || !to) {
    throw InputError(section.dotted(from ? "to" : "from"), "(missing)",
                     "required: sweep.from and sweep.to (with points), or sweep.values");
  }
  const auto points = section.integer("points");
  if (!points) {
    throw InputError("sweep.points", "(missing)", "required with from and to: an integer >= 2");
  }
  if (*points < 2 || *points > static_cast<std::int64_t>(kMaxSweepPoints)) {
    throw InputError("sweep.points", section.text("points"),
                     "must be an integer in [2, " + std::to_string(kMaxSweepPoints) + "]");
  }
  const std::string spacing = section.choice("spacing", {"linear", "log"}, std::string("linear"));
  for (const auto& key : {"from", "to"}) {
    const double value = *section.number(key);
    if (spacing == "log" && !(value > 0.0))
      throw InputError(section.dotted(key), section.text(key), "log spacing needs bounds > 0");
    check_load_value(name, section.dotted(key), section.text(key), value);
  }
  const auto n = static_cast<std::size_t>(*points);
  sweep.values.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    sweep.values[i] = spacing == "log" ? std::exp(std::log(*from) + t * std::log(*to / *from))
                                       : *from + t * (*to - *from);
  }
  sweep.values.front() = *from;  // exact end points, free of rounding
  sweep.values.back() = *to;
  resolved["from"] = *from;
  resolved["to"] = *to;
  resolved["points"] = n;
  resolved["spacing"] = spacing;
  resolved["values"] = sweep.values;
  return sweep;
}

/// [surface]: a periodic height map file and the cell size.
SurfaceInput read_surface(const Section& section, const std::string& base_dir, Json& resolved) {
  section.check_keys(kSurfaceKeys);
  SurfaceInput surface;
  const auto file = section.string("file");
  const bool generated = section.has("generate");
  if (generated && file) {
    throw InputError("surface.generate", section.text("generate"),
                     "a surface is read from surface.file or generated, not both: remove one");
  }
  if (!generated && (!file || file->empty())) {
    throw InputError("surface.file", file ? "\"\"" : "(missing)",
                     "required: the height map, a .npy file or a CSV file (one row per x index), "
                     "or surface.generate = {hurst = ..., rms_slope = ..., grid = [nx, ny], "
                     "seed = ...} for a random self-affine surface");
  }
  if (file) {
    fs::path path(*file);
    if (path.is_relative()) path = fs::path(base_dir) / path;
    surface.path = path.string();
  }
  const toml::node* n = section.node("size");
  const std::string allowed = "required: [lx, ly], the cell's size along x and y, two numbers > 0";
  if (n == nullptr) throw InputError("surface.size", "(missing)", allowed);
  const auto* array = n->as_array();
  if (array == nullptr || array->size() != 2 || !(*array)[0].is_number() ||
      !(*array)[1].is_number()) {
    throw InputError("surface.size", node_text(*n), allowed);
  }
  const auto value = [&](std::size_t k) {
    const toml::node& item = (*array)[k];
    return item.is_integer() ? static_cast<double>(item.as_integer()->get())
                             : item.as_floating_point()->get();
  };
  surface.lx = value(0);
  surface.ly = value(1);
  if (!(surface.lx > 0.0) || !(surface.ly > 0.0) || !std::isfinite(surface.lx) ||
      !std::isfinite(surface.ly)) {
    throw InputError("surface.size", node_text(*n), allowed);
  }
  // The cell is the map's lattice: its sides within the lattice's bounds of length and shape.
  for (const double side : {surface.lx, surface.ly})
    if (!(side >= kMinLength && side <= kMaxLength))
      throw InputError("surface.size", node_text(*n),
                       "each side must lie in [" + format_value(kMinLength) + ", " +
                           format_value(kMaxLength) +
                           "] (beyond it areas under- or overflow; choose the length unit so "
                           "that the cell is of order one)");
  if (!(std::max(surface.lx, surface.ly) <= kMaxAspect * std::min(surface.lx, surface.ly)))
    throw InputError(
        "surface.size", node_text(*n),
        "the cell may be at most " + format_value(kMaxAspect) + " times longer than wide");
  if (!generated) {
    resolved = {{"file", *file}, {"path", surface.path}, {"size", {surface.lx, surface.ly}}};
    return surface;
  }
  const toml::node* g = section.node("generate");
  const toml::table* table = g->as_table();
  if (table == nullptr)
    throw InputError("surface.generate", node_text(*g),
                     "must be a table, e.g. generate = {hurst = 0.8, rms_slope = 0.1, grid = "
                     "[1024, 1024], seed = 1}");
  const Section gen(table, "surface.generate");
  gen.check_keys(kGenerateKeys);
  SelfAffineSurface spec;
  spec.lx = surface.lx;
  spec.ly = surface.ly;
  if (!gen.has("grid"))
    throw InputError("surface.generate.grid", "(missing)",
                     "required: [nx, ny], the pixels of the generated map");
  const auto grid =
      gen.integer_pair("grid", 8, kMaxGridSide, "must be [nx, ny], two integers in [8, 16384]");
  spec.nx = static_cast<int>(grid[0]);
  spec.ny = static_cast<int>(grid[1]);
  if (auto v = gen.number("hurst")) spec.hurst = *v;
  if (auto v = gen.number("rms_slope")) spec.rms_slope = *v;
  if (auto v = gen.number("k_low")) spec.k_low = *v;
  spec.roll_off = spec.k_low;
  if (auto v = gen.number("roll_off")) spec.roll_off = *v;
  if (auto v = gen.number("k_high")) spec.k_high = *v;
  if (auto v = gen.integer("seed")) {
    if (*v < 0) throw InputError("surface.generate.seed", gen.text("seed"), "an integer >= 0");
    spec.seed = static_cast<std::uint64_t>(*v);
  }
  validated(gen, [&] { spec.validate(); });
  if (spec.k_high == 0.0) spec.k_high = 0.25 * std::min(spec.nx, spec.ny);
  // The map is made when the case is read, and solved afterwards: both must fit.
  const double pixels = static_cast<double>(spec.nx) * static_cast<double>(spec.ny);
  check_resources("surface.generate.grid",
                  "[" + std::to_string(spec.nx) + ", " + std::to_string(spec.ny) + "]",
                  kFftBytesPerPixel * pixels, 0.0,
                  "a generated " + std::to_string(spec.nx) + " x " + std::to_string(spec.ny) +
                      " surface and its FFT solve");
  surface.generate = spec;
  resolved = {{"generate",
               {{"hurst", spec.hurst},
                {"rms_slope", spec.rms_slope},
                {"grid", {spec.nx, spec.ny}},
                {"seed", spec.seed},
                {"k_low", spec.k_low},
                {"roll_off", spec.roll_off},
                {"k_high", spec.k_high}}},
              {"size", {surface.lx, surface.ly}}};
  return surface;
}

/// The loads each method takes (what the problem takes is the library's check); `where` names
/// the key for the message.
void check_method_load(const std::string& method, const std::string& quantity,
                       const std::string& where, const std::string& value) {
  if (quantity == "approach" && method != "fft") {
    throw InputError(where, value,
                     "the rigid approach is a load of the FFT method only: set solver.method = "
                     "\"fft\"");
  }
  if (quantity == "contact_radius" && method != "localization") {
    throw InputError(where, value,
                     "a prescribed contact radius is a load of the localization method only; "
                     "with solver.method = \"" +
                         method + "\" give load_per_indenter, nominal_pressure or a primed load");
  }
}

/// The lengths of an indenter array against its pitch l: numbers that no arithmetic in double
/// precision could carry, refused naming the key (the loads have their own bounds, in E*).
/// - each indenter's own length: a sphere's R, a flat punch's radius, a table's last radius
///   within [kMinRelative, kMaxRelative] l; a cone's slope and a power law's C l^(k-1) (its rise
///   over one pitch, over the pitch) within the same bounds; a flat punch below half the nearest
///   indenter distance (the punches would overlap);
/// - a level's height and offset: at most kMaxRelative l.
void check_scales(const Problem& problem, const toml::table& root) {
  constexpr double kMinRelative = 1e-6, kMaxRelative = 1e6;
  const double l = problem.lattice.nearest_distance();
  const toml::array* levels = root.get("level") ? root.get("level")->as_array() : nullptr;
  const std::string range = "[" + format_value(kMinRelative) + ", " + format_value(kMaxRelative) +
                            "] times the nearest-neighbour distance l = " + format_value(l);
  for (std::size_t m = 0; m < problem.basis.size(); ++m) {
    const Site& site = problem.basis[m];
    const std::string level = "level[" + std::to_string(m + 1) + "]";
    const toml::table* own =
        levels != nullptr && levels->get(m) != nullptr ? levels->get(m)->as_table() : nullptr;
    const auto key = [&](const std::string& name) {
      const bool own_key = own != nullptr && (own->contains(name) || own->contains("shape"));
      return (own_key ? level : std::string("indenter")) + "." + name;
    };
    const Indenter& indenter = site.indenter;
    const auto bounded = [&](const std::string& name, double value, double relative,
                             const std::string& what) {
      if (!(relative >= kMinRelative && relative <= kMaxRelative))
        throw InputError(key(name), format_value(value),
                         what + " must lie within " + range + " (it is " +
                             format_value(relative, 3) +
                             " l): so different a length makes the arithmetic meaningless");
    };
    switch (indenter.kind()) {
      case ShapeKind::sphere:
        bounded("radius", indenter.radius(), indenter.radius() / l, "the sphere's radius R");
        break;
      case ShapeKind::flat: {
        bounded("radius", indenter.radius(), indenter.radius() / l, "the punch radius");
        const double half = 0.5 * problem.nearest_indenter_distance();
        if (!(indenter.radius() < half))
          throw InputError(key("radius"), format_value(indenter.radius()),
                           "the punch radius must stay below half the nearest indenter "
                           "distance, " +
                               format_value(half) + ": wider punches would overlap");
        break;
      }
      case ShapeKind::cone:
        bounded("slope", indenter.slope(), indenter.slope(), "the cone's slope tan(alpha)");
        break;
      case ShapeKind::power:
        bounded("coefficient", indenter.coefficient(),
                indenter.coefficient() * std::pow(l, indenter.exponent() - 1.0),
                "C l^(k-1), the profile's rise over one pitch divided by the pitch,");
        break;
      case ShapeKind::table:
        bounded("file", indenter.max_radius(), indenter.max_radius() / l,
                "the table's last radius");
        break;
    }
    if (!(std::abs(site.height) <= kMaxRelative * l))
      throw InputError(level + ".height", format_value(site.height),
                       "a level's height must lie within +-" + format_value(kMaxRelative) +
                           " l = " + format_value(kMaxRelative * l) +
                           " (the differences between levels are what counts; a level that far "
                           "below the others can never touch)");
    for (const double x : site.position)
      if (!(std::abs(x) <= kMaxRelative * l))
        throw InputError(level + ".offset", format_value(x),
                         "the offset's components must be at most " + format_value(kMaxRelative) +
                             " l = " + format_value(kMaxRelative * l) +
                             " (it is taken modulo the lattice: give it within the cell)");
  }
}

Case read_case_table(const toml::table& root, const std::string& base_dir, std::string source) {
  check_top_level(root);
  Json resolved = Json::object();
  if (const toml::node* title = root.get("title")) {
    if (!title->is_string()) {
      throw InputError("title", node_text(*title), "must be a string in double quotes");
    }
    resolved["title"] = title->as_string()->get();
  }
  Json material_json;
  Json lattice_json;
  Json indenter_json;
  Json load_json = nullptr;
  Json solver_json;
  Json sweep_json = nullptr;
  Json surface_json = nullptr;
  Json levels_json = nullptr;
  Material material =
      read_material(Section(sub_table(root, "material"), "material"), material_json);
  std::optional<SurfaceInput> surface;
  const Section surface_section(sub_table(root, "surface"), "surface");
  std::optional<Problem> built;
  if (surface_section.present()) {
    for (const char* table : {"lattice", "indenter", "level"}) {
      if (root.get(table) != nullptr) {
        throw InputError(table, "(given)",
                         std::string("a case has either [surface] (a height map) or [lattice] "
                                     "and [indenter], not both; remove [") +
                             table + "] or [surface]");
      }
    }
    surface = read_surface(surface_section, base_dir, surface_json);
    // The height map is periodic on its cell: the cell is its lattice.
    built = Problem(material, surface->generate
                                  ? generate_surface(*surface->generate)
                                  : read_height_map(surface->path, surface->lx, surface->ly));
    lattice_json = nullptr;
    indenter_json = nullptr;
  } else if (const toml::node* levels = root.get("level")) {
    Lattice lattice = read_lattice(Section(sub_table(root, "lattice"), "lattice"), lattice_json);
    const toml::table* indenter_table = sub_table(root, "indenter");
    if (indenter_table != nullptr) {
      read_indenter(Section(indenter_table, "indenter"), base_dir, indenter_json);
    } else {
      indenter_json = nullptr;
    }
    std::vector<Site> sites = read_levels(*levels, indenter_table, lattice, base_dir, levels_json);
    try {
      built = Problem(material, lattice, std::move(sites));
    } catch (const InputError& error) {
      // Two levels at one position: name the second one's offset.
      const std::string text = error.allowed();
      std::string key = "level";
      const auto at = text.rfind(" and ");
      if (at != std::string::npos)
        key = "level[" + std::to_string(std::atoi(text.c_str() + at + 5)) + "].offset";
      throw InputError(key, error.value(), text);
    }
  } else {
    Lattice lattice = read_lattice(Section(sub_table(root, "lattice"), "lattice"), lattice_json);
    Indenter indenter =
        read_indenter(Section(sub_table(root, "indenter"), "indenter"), base_dir, indenter_json);
    built = Problem(material, lattice, indenter);
    indenter_json["description"] = built->indenter().describe();
  }
  Problem problem = *built;
  if (problem.has_indenters()) check_scales(problem, root);
  SolverOptions solver =
      read_solver(Section(sub_table(root, "solver"), "solver"), solver_json, surface.has_value());
  {
    // [material] hardness: the surface's bound on the pressure (the FFT method's)
    const Section material_section(sub_table(root, "material"), "material");
    if (material_section.has("hardness")) {
      const double H = material_section.positive("hardness", "the surface's hardness H");
      if (!(H <= kMaxModulus))
        throw InputError("material.hardness", material_section.text("hardness"),
                         "a pressure in (0, 1e100]");
      solver.fft.solver.hardness = H;
      material_json["hardness"] = H;
      if (solver.method != Method::fft)
        throw InputError("material.hardness", material_section.text("hardness"),
                         "a hardness limit (p <= H) is solved by the FFT method only: set "
                         "solver.method = \"fft\" (the localization method's spots are elastic)");
    }
  }
  Json coating_json = nullptr;
  {
    // [coating]: one elastic layer bonded on the half-space (the FFT method's)
    const Section coating(sub_table(root, "coating"), "coating");
    if (coating.present()) {
      coating.check_keys(kCoatingKeys);
      Layer layer;
      layer.thickness = coating.positive("thickness", "the layer's thickness");
      layer.E = coating.positive("E", "the layer's Young's modulus");
      const std::optional<double> nu = coating.number("nu");
      if (!nu)
        throw InputError("coating.nu", "(missing)",
                         "the layer's Poisson's ratio, in (-1, 0.5], is required");
      layer.nu = *nu;
      problem.material.coating.layers = {layer};
      problem.material.coating.validate();
      if (!problem.material.halfspace_E)
        throw InputError("coating", "[coating]",
                         "a coated half-space needs the substrate's own modulus: give "
                         "material.halfspace_E and halfspace_nu (and indenter_E, indenter_nu; "
                         "omitted: rigid indenters) in place of material.contact_modulus");
      if (solver.method != Method::fft)
        throw InputError("coating.thickness", coating.text("thickness"),
                         "a coated half-space is solved by the FFT method: set solver.method = "
                         "\"fft\" (the localization method takes the homogeneous half-space)");
      coating_json = {{"thickness", layer.thickness}, {"E", layer.E}, {"nu", layer.nu}};
    }
  }
  const std::string method = to_string(solver.method);
  auto load = read_load(Section(sub_table(root, "load"), "load"), problem, load_json);
  if (load) {
    const std::string quantity = to_string(load->quantity);
    check_method_load(method, quantity, "load." + quantity, format_value(load->value));
    if (problem.basis.size() > 1 && load->quantity == LoadQuantity::contact_radius)
      throw InputError("load.contact_radius", format_value(load->value),
                       "the levels' radii follow from the load and their heights: give "
                       "nominal_pressure, pbar_prime, load_per_cell, P_prime (per cell) or "
                       "load_per_indenter (the mean over the levels)");
  }
  auto sweep = read_sweep(Section(sub_table(root, "sweep"), "sweep"), problem, sweep_json);
  if (sweep) {
    const std::string quantity = to_string(sweep->quantity);
    check_method_load(method, quantity, "sweep.quantity", in_quotes(quantity));
    if (problem.basis.size() > 1 && sweep->quantity == LoadQuantity::contact_radius)
      throw InputError("sweep.quantity", in_quotes(quantity),
                       "the levels' radii follow from the load and their heights: sweep "
                       "nominal_pressure, pbar_prime, load_per_cell, P_prime (per cell) or "
                       "load_per_indenter (the mean over the levels)");
  }
  // The localization method of several levels takes smooth indenters: name the key that made
  // a level a flat punch, its own or the shared [indenter]'s.
  if (problem.basis.size() > 1 && solver.method != Method::fft) {
    for (std::size_t m = 0; m < problem.basis.size(); ++m) {
      if (problem.basis[m].indenter.smooth()) continue;
      const toml::array* levels = root.get("level") ? root.get("level")->as_array() : nullptr;
      const bool own = levels != nullptr && levels->get(m) != nullptr &&
                       levels->get(m)->as_table() != nullptr &&
                       levels->get(m)->as_table()->contains("shape");
      throw InputError(own ? "level[" + std::to_string(m + 1) + "].shape" : "indenter.shape",
                       "\"flat\"",
                       "the localization method for several levels takes smooth indenters "
                       "(sphere, cone, power, table); flat punches at several levels are solved "
                       "by the FFT method (solver.method = \"fft\")");
    }
  }

  Json stress_json;
  double poisson_ratio = 0.0;
  StressReportOptions stress = read_stress(Section(sub_table(root, "stress"), "stress"),
                                           Section(sub_table(root, "material"), "material"),
                                           problem, poisson_ratio, stress_json);
  // One Poisson ratio for the half-space: a [stress] value stands for the material's default.
  problem.material.halfspace_nu = poisson_ratio;
  material_json["halfspace_nu"] = poisson_ratio;

  Json output_json;
  OutputOptions output = read_output(Section(sub_table(root, "output"), "output"), output_json);
  Json friction_json;
  const Friction friction = read_friction(Section(sub_table(root, "friction"), "friction"),
                                          problem.material, friction_json);
  stress.field.friction = friction;
  // Dissimilar bodies: the FFT method solves the pressure with the traction's coupling.
  if (friction.active() && problem.material.dundurs_beta) {
    solver.fft.friction_coupling = friction.coefficient * *problem.material.dundurs_beta;
    solver.fft.friction_direction = friction.direction;
  }
  if (friction.active() && !problem.material.coating.empty())
    throw InputError("friction.coefficient", format_value(friction.coefficient),
                     "sliding friction is solved on a bare half-space only: with a [coating] "
                     "neither its stresses nor its coupling to the pressure are computed");

  resolved["material"] = material_json;
  resolved["lattice"] = lattice_json;
  resolved["indenter"] = indenter_json;
  if (!levels_json.is_null()) resolved["levels"] = levels_json;
  if (surface) resolved["surface"] = surface_json;
  resolved["load"] = load_json;
  resolved["solver"] = solver_json;
  resolved["sweep"] = sweep_json;
  if (sub_table(root, "stress") != nullptr) resolved["stress"] = stress_json;
  if (sub_table(root, "output") != nullptr) resolved["output"] = output_json;
  if (sub_table(root, "friction") != nullptr) resolved["friction"] = friction_json;
  if (!coating_json.is_null()) resolved["coating"] = coating_json;
  resolved["source"] = source;
  Case result{std::move(problem),
              load,
              solver,
              surface,
              std::move(sweep),
              std::move(stress),
              std::move(output),
              friction,
              std::move(resolved),
              std::move(source)};
  return result;
}

// ---------------------------------------------------------------------------------------------
// The case's tables as JSON (for front ends that build or change a case: --set, Python)

/// A TOML node as JSON: tables become objects (in the file's order), arrays arrays, dates and
/// times their TOML text.
CaseTables to_json(const toml::node& node) {
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* i = node.as_integer()) return i->get();
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* b = node.as_boolean()) return b->get();
  if (const auto* array = node.as_array()) {
    CaseTables out = CaseTables::array();
    for (const toml::node& element : *array) out.push_back(to_json(element));
    return out;
  }
  if (const auto* table = node.as_table()) {
    CaseTables out = CaseTables::object();
    for (auto&& [key, value] : *table) out[std::string(key.str())] = to_json(value);
    return out;
  }
  std::ostringstream text;
  node.visit([&text](const auto& leaf) {
    if constexpr (toml::is_date<decltype(leaf)> || toml::is_time<decltype(leaf)> ||
                  toml::is_date_time<decltype(leaf)>)
      text << leaf;
  });
  return text.str();
}

/// A JSON value as a TOML node; `key` names it in errors (null has no TOML form).
std::unique_ptr<toml::node> to_toml(const CaseTables& value, const std::string& key) {
  switch (value.type()) {
    case CaseTables::value_t::object: {
      auto table = std::make_unique<toml::table>();
      for (const auto& [name, element] : value.items()) {
        const std::string inner = key.empty() ? name : key + "." + name;
        table->insert_or_assign(name, std::move(*to_toml(element, inner)));
      }
      return table;
    }
    case CaseTables::value_t::array: {
      auto array = std::make_unique<toml::array>();
      for (std::size_t i = 0; i < value.size(); ++i) {
        auto element = to_toml(value[i], key + "[" + std::to_string(i + 1) + "]");
        if (element->is_table()) {
          array->push_back(std::move(*element->as_table()));
        } else if (element->is_array()) {
          array->push_back(std::move(*element->as_array()));
        } else if (element->is_string()) {
          array->push_back(element->as_string()->get());
        } else if (element->is_integer()) {
          array->push_back(element->as_integer()->get());
        } else if (element->is_floating_point()) {
          array->push_back(element->as_floating_point()->get());
        } else {
          array->push_back(element->as_boolean()->get());
        }
      }
      return array;
    }
    case CaseTables::value_t::string:
      return std::make_unique<toml::value<std::string>>(value.get<std::string>());
    case CaseTables::value_t::boolean:
      return std::make_unique<toml::value<bool>>(value.get<bool>());
    case CaseTables::value_t::number_integer:
      return std::make_unique<toml::value<std::int64_t>>(value.get<std::int64_t>());
    case CaseTables::value_t::number_unsigned: {
      const auto v = value.get<std::uint64_t>();
      if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        throw InputError(key, std::to_string(v), "an integer must be below 2^63");
      return std::make_unique<toml::value<std::int64_t>>(static_cast<std::int64_t>(v));
    }
    case CaseTables::value_t::number_float:
      return std::make_unique<toml::value<double>>(value.get<double>());
    default:
      throw InputError(key.empty() ? "case" : key, "null",
                       "a value is needed: a number, a string, true/false, an array or a table");
  }
}

/// One step of a dotted key: a name and, for an array of tables, the 1-based element.
struct KeyStep {
  std::string name;
  std::size_t element = 0;  ///< 0 = none
};

std::vector<KeyStep> key_steps(const std::string& key) {
  const std::string allowed =
      "a dotted key: table.key (\"lattice.pitch\"), level[m].key for the m-th [[level]] "
      "(\"level[2].height\"), or a top-level key (\"title\")";
  std::vector<KeyStep> steps;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    std::size_t end = key.find('.', begin);
    if (end == std::string::npos) end = key.size();
    std::string part = key.substr(begin, end - begin);
    KeyStep step;
    if (const auto open = part.find('['); open != std::string::npos) {
      const auto close = part.find(']', open);
      const std::string index =
          close == std::string::npos ? std::string() : part.substr(open + 1, close - open - 1);
      const bool digits =
          !index.empty() && index.size() < 6 && std::all_of(index.begin(), index.end(), [](char c) {
            return std::isdigit(static_cast<unsigned char>(c));
          });
      if (close != part.size() - 1 || !digits || std::stoul(index) == 0)
        throw InputError(key, "(the key)", allowed + "; elements count from 1");
      step.element = std::stoul(index);
      part.resize(open);
    }
    if (part.empty()) throw InputError(key.empty() ? "(empty key)" : key, "(the key)", allowed);
    step.name = part;
    steps.push_back(step);
    begin = end + 1;
  }
  return steps;
}

/// Parses TOML, turning a syntax error into an InputError keyed by the source name.
toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& error) {
    const auto& where = error.source().begin;
    throw InputError(source,
                     "line " + std::to_string(where.line) + ", column " +
                         std::to_string(where.column) + ": " + std::string(error.description()),
                     "the file must be valid TOML (https://toml.io); keys are listed in "
                     "docs/input.md");
  }
}

}  // namespace

LoadSpec load_from_key(const Problem& problem, const std::string& key, double value) {
  return keyed("load." + key, format_value(value),
               [&] { return to_load(problem, load_quantity(key, "load"), value); });
}

const std::vector<std::string>& output_field_names() {
  static const std::vector<std::string> names = {"pressure", "gap", "displacement", "height"};
  return names;
}

const std::vector<std::string>& output_format_names() {
  static const std::vector<std::string> names = {"npy", "vti"};
  return names;
}

bool OutputOptions::writes_field(const std::string& name) const {
  return std::find(fields.begin(), fields.end(), name) != fields.end();
}

bool OutputOptions::writes_format(const std::string& name) const {
  return std::find(formats.begin(), formats.end(), name) != formats.end();
}

InputError in_case_terms(const InputError& error) {
  const std::string& key = error.key();
  if (key.find('.') != std::string::npos) return error;
  static const std::vector<std::string> solver_fields = {
      "method",         "rings",     "radial_nodes",      "angular_nodes",
      "use_symmetry",   "far_field", "far_radius",        "load_tolerance",
      "max_iterations", "grid",      "points_per_radius", "kernel",
      "tolerance",      "threads",   "error_estimate",    "target_error",
      "preconditioner"};
  const auto in = [&](const std::vector<std::string>& keys) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  };
  if (in(solver_fields)) return InputError("solver." + key, error.value(), error.allowed());
  if (in(kStressKeys)) return InputError("stress." + key, error.value(), error.allowed());
  if (in(kLoadKeys)) return InputError("load." + key, error.value(), error.allowed());
  return error;
}

ModelLimitError in_case_terms(const ModelLimitError& error, const Case& input) {
  std::vector<std::pair<std::string, double>> largest;
  for (const std::string& name : load_quantity_names())
    if (std::isfinite(error.largest(name))) largest.emplace_back(name, error.largest(name));
  if (!input.load) return ModelLimitError(error.what(), std::move(largest));
  const std::string name = to_string(input.load->quantity);
  std::string message =
      "load." + name + " = " + format_value(input.load->value) + ": " + error.what();
  if (const double most = error.largest(name); std::isfinite(most))
    message +=
        "; the largest load." + name + " the model carries is about " + format_value(most, 3);
  return ModelLimitError(message, std::move(largest));
}

CaseTables parse_case_tables(const std::string& text, const std::string& source) {
  return to_json(parse_toml(text, source));
}

CaseTables read_case_tables(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path)) {
    throw InputError("case file", "\"" + path + "\"",
                     std::string(fs::is_directory(path) ? "is a folder" : "cannot be read") +
                         ": give the path of a readable case file (TOML)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case_tables(text.str(), path);
}

std::string case_folder(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  return folder.empty() ? std::string(".") : folder.string();
}

CaseTables parse_case_value(const std::string& text) {
  // A TOML value as written on the right of "key = ..."; anything else is a bare string.
  try {
    const toml::table parsed = toml::parse("value = " + text);
    if (const toml::node* node = parsed.get("value"); node != nullptr && parsed.size() == 1)
      return to_json(*node);
  } catch (const toml::parse_error&) {
  }
  return text;
}

std::string canonical_case_key(const std::string& key) {
  std::string out;
  for (const KeyStep& step : key_steps(key)) {
    if (!out.empty()) out.push_back('.');
    out.append(step.name);
    if (step.element > 0) out.append("[" + std::to_string(step.element) + "]");
  }
  return out;
}

void set_case_key(CaseTables& tables, const std::string& key, const CaseTables& value) {
  if (!tables.is_object()) tables = CaseTables::object();
  const std::vector<KeyStep> steps = key_steps(key);
  CaseTables* at = &tables;
  std::string walked;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const KeyStep& step = steps[k];
    const bool last = k + 1 == steps.size();
    if (!walked.empty()) walked.push_back('.');
    walked.append(step.name);
    if (!at->is_object())
      throw InputError(key, value.dump(-1, ' ', false, CaseTables::error_handler_t::replace),
                       "'" + walked + "' is inside a value that is not a table");
    CaseTables& slot = (*at)[step.name];
    if (step.element > 0) {
      if (slot.is_null()) slot = CaseTables::array();
      if (!slot.is_array())
        throw InputError(key, value.dump(-1, ' ', false, CaseTables::error_handler_t::replace),
                         "'" + step.name + "' is not an array of tables ([[" + step.name + "]])");
      if (step.element > slot.size() + 1)
        throw InputError(key, value.dump(-1, ' ', false, CaseTables::error_handler_t::replace),
                         "the case has " + std::to_string(slot.size()) + " [[" + step.name +
                             "]] tables: elements 1 ... " + std::to_string(slot.size() + 1) +
                             " (the next one adds a table)");
      if (last && !value.is_object())
        throw InputError(key, value.dump(-1, ' ', false, CaseTables::error_handler_t::replace),
                         "an element of [[" + step.name +
                             "]] is a table: set its keys one by "
                             "one (" +
                             step.name + "[" + std::to_string(step.element) +
                             "].height = ...), or give the whole table");
      if (step.element == slot.size() + 1) slot.push_back(CaseTables::object());
      walked.push_back('[');
      walked.append(std::to_string(step.element));
      walked.push_back(']');
      at = &slot[step.element - 1];
      if (last) *at = value;
      continue;
    }
    if (last) {
      // [load] holds one quantity: a new one replaces the one given.
      if (k == 1 && steps[0].name == "load" && steps[0].element == 0 && !value.is_null() &&
          std::find(kLoadKeys.begin(), kLoadKeys.end(), step.name) != kLoadKeys.end())
        for (const std::string& other : kLoadKeys)
          if (other != step.name) at->erase(other);
      if (value.is_null()) {
        at->erase(step.name);  // null removes the key (its default applies)
      } else {
        (*at)[step.name] = value;
      }
      return;
    }
    if (slot.is_null()) slot = CaseTables::object();
    at = &slot;
  }
}

Case read_case(const CaseTables& tables, const std::string& base_dir, const std::string& source) {
  if (!tables.is_object())
    throw InputError(source, tables.dump(-1, ' ', false, CaseTables::error_handler_t::replace),
                     "a case is a table of tables ([material], ...)");
  const std::unique_ptr<toml::node> root = to_toml(tables, "");
  return read_case_table(*root->as_table(), base_dir, source);
}

Case read_case_file(const std::string& path) {
  return read_case(read_case_tables(path), case_folder(path), path);
}

Case read_case_string(const std::string& text, const std::string& base_dir) {
  const std::string source = "<string>";
  return read_case(parse_case_tables(text, source), base_dir, source);
}

}  // namespace pericontact
