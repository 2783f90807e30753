#include "pericontact/error.hpp"

#include <cstdio>

namespace pericontact {

std::string format_value(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

}  // namespace pericontact
