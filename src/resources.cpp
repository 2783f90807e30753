#include "pericontact/resources.hpp"

#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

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

namespace {

/// The CPU quota of the process's cgroup in cores (quota / period), or 0 where there is none:
/// cgroup v2's cpu.max ("max 100000" is none) or v1's cpu.cfs_quota_us (-1 is none).
double cgroup_cpu_quota() {
  // The process's own cgroup (v2: the line "0::/path") and every one above it: the smallest
  // quota on the way applies.
  std::string path;
  std::ifstream self("/proc/self/cgroup");
  for (std::string line; std::getline(self, line);)
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  double smallest = 0.0;
  for (;;) {
    std::ifstream v2("/sys/fs/cgroup" + path + "/cpu.max");
    std::string quota;
    double period = 0.0;
    if (v2 >> quota >> period && quota != "max" && period > 0.0) {
      const double q = std::strtod(quota.c_str(), nullptr) / period;
      if (q > 0.0 && (smallest == 0.0 || q < smallest)) smallest = q;
    }
    if (path.empty() || path == "/") break;
    path = path.substr(0, path.find_last_of('/'));
  }
  if (smallest > 0.0) return smallest;
  std::ifstream quota_v1("/sys/fs/cgroup/cpu/cpu.cfs_quota_us");
  std::ifstream period_v1("/sys/fs/cgroup/cpu/cpu.cfs_period_us");
  double quota = 0.0, period = 0.0;
  if ((quota_v1 >> quota) && (period_v1 >> period) && quota > 0.0 && period > 0.0)
    return quota / period;
  return 0.0;
}

int count_available_cores() {
  int cores = 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) cores = CPU_COUNT(&set);
  if (cores <= 0) cores = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  if (const double quota = cgroup_cpu_quota(); quota > 0.0)
    cores = std::min(cores, static_cast<int>(std::ceil(quota - 1e-9)));
  return std::max(cores, 1);
}

}  // namespace

int available_cores() {
  static const int cores = count_available_cores();
  return cores;
}

int default_threads() {
  const char* given = std::getenv("OMP_NUM_THREADS");
  if (given != nullptr && *given != '\0') return std::max(1, omp_get_max_threads());
  return available_cores();
}

}  // namespace pericontact
