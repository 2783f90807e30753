#include "fftw_planner.hpp"

namespace pericontact {

std::mutex& fftw_planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace pericontact
