#include "pericontact/resources.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>

#include "pericontact/error.hpp"

namespace pericontact {
namespace {

std::atomic<double>& limit_setting() {
  static std::atomic<double> bytes{0.0};
  return bytes;
}

double machine_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long size = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || size <= 0) return 8e9;  // unknown: assume a small machine
  return static_cast<double>(pages) * static_cast<double>(size);
}

}  // namespace

double memory_limit() {
  const double set = limit_setting().load();
  return set > 0.0 ? set : 0.5 * machine_memory();
}

void set_memory_limit(double bytes) {
  if (!(bytes >= 0.0) || !std::isfinite(bytes))
    throw InputError("max_memory", format_value(bytes),
                     "a size in bytes, > 0 (or 0 for the default, half the machine's memory)");
  limit_setting().store(bytes);
}

std::string format_bytes(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  int k = 0;
  while (bytes >= 1000.0 && k < 5) bytes /= 1000.0, ++k;
  char text[48];
  std::snprintf(text, sizeof text, k == 0 ? "%.0f %s" : "%.3g %s", bytes, units[k]);
  return text;
}

void check_resources(const std::string& key, const std::string& value, double bytes, double work,
                     const std::string& what) {
  const double limit = memory_limit();
  if (bytes > limit)
    throw InputError(key, value,
                     what + " would need about " + format_bytes(bytes) + " of memory, above the " +
                         "limit of " + format_bytes(limit) +
                         " (--max-memory; by default half the machine's memory); lower it");
  if (work > kMaxWork)
    throw InputError(key, value,
                     what + " would take about " + format_value(work, 2) +
                         " operations (minutes or more; at most " + format_value(kMaxWork, 2) +
                         " are taken); lower it");
}

}  // namespace pericontact
