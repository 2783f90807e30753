#pragma once
/// Resources a request may take, checked before it is computed: the memory limit (by default
/// half of the machine's memory; the command line's --max-memory) and a bound on the work of
/// one request (elementary operations: far beyond it a request would run for hours).
#include <cstddef>
#include <string>

namespace pericontact {

/// The memory a request may take  [bytes]: set_memory_limit()'s, else half the machine's.
double memory_limit();
/// Sets the memory limit (> 0) for the rest of the process; 0 restores the default.
void set_memory_limit(double bytes);

/// The work one request may take: about 1e11 elementary operations, a minute or two on one
/// core of this class of machine.
inline constexpr double kMaxWork = 1e11;

/// The cores this process may run on: the CPUs of its affinity mask (taskset, a scheduler's
/// cpuset), fewer where a cgroup CPU quota (cpu.max, or cpu.cfs_quota_us) allows less (its
/// quota over its period, rounded up); at least 1. Read once.
int available_cores();
/// The threads a parallel part of pericontact runs by default: OMP_NUM_THREADS where it is
/// set (OpenMP's own reading of it), else available_cores().
int default_threads();

/// "1.5 GB", "380 MB", "12 kB": a size for messages.
std::string format_bytes(double bytes);

/// Throws InputError(key, value, ...) where `bytes` exceeds memory_limit() or `work` exceeds
/// kMaxWork, saying what `what` would need and what to change.
void check_resources(const std::string& key, const std::string& value, double bytes, double work,
                     const std::string& what);

}  // namespace pericontact
