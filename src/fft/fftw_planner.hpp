#pragma once
/// FFTW's planner is not thread-safe: every plan of the library is made under this lock.
#include <mutex>

namespace pericontact {
std::mutex& fftw_planner_mutex();
}  // namespace pericontact
