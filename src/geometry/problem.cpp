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

}  // namespace pericontact
