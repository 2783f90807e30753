#include "fftw_planner.hpp"

#include <fftw3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

namespace pericontact {
namespace {

struct WisdomState {
  bool loaded = false;
  std::string known;  ///< the wisdom as last read or written
};

WisdomState& state() {
  static WisdomState s;
  return s;
}

std::string exported_wisdom() {
  char* text = fftw_export_wisdom_to_string();
  if (text == nullptr) return {};
  std::string out(text);
  std::free(text);
  return out;
}

}  // namespace

std::mutex& fftw_planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::string fftw_wisdom_path() {
  const char* off = std::getenv("PERICONTACT_FFTW_WISDOM");
  if (off != nullptr && (std::strcmp(off, "off") == 0 || std::strcmp(off, "0") == 0)) return {};
  std::filesystem::path base;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && xdg[0] == '/') {
    base = xdg;
  } else if (const char* home = std::getenv("HOME"); home != nullptr && home[0] == '/') {
    base = std::filesystem::path(home) / ".cache";
  } else {
    return {};
  }
  return (base / "pericontact" / "fftw-wisdom").string();
}

void prepare_fftw_planner() {
  WisdomState& s = state();
  if (s.loaded) return;
  s.loaded = true;
  fftw_init_threads();
  const std::string path = fftw_wisdom_path();
  // A file FFTW cannot parse leaves the wisdom as it was: the cache is then simply cold.
  if (!path.empty()) fftw_import_wisdom_from_filename(path.c_str());
  s.known = exported_wisdom();
}

void save_fftw_wisdom() {
  WisdomState& s = state();
  std::string now = exported_wisdom();
  if (now == s.known) return;
  s.known = now;
  const std::string path = fftw_wisdom_path();
  if (path.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), error);
  if (error) return;
  // What another process wrote meanwhile joins ours (wisdom is a union of plans).
  fftw_import_wisdom_from_filename(path.c_str());
  // a file of our own (mkstemp: unique even across hosts sharing the folder)
  std::string temporary = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return;
  FILE* file = ::fdopen(fd, "w");
  if (file == nullptr) {
    ::close(fd);
    std::remove(temporary.c_str());
    return;
  }
  fftw_export_wisdom_to_file(file);
  if (std::fclose(file) != 0) {
    std::remove(temporary.c_str());
    return;
  }
  ::chmod(temporary.c_str(), 0644);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) std::remove(temporary.c_str());
  s.known = exported_wisdom();
}

}  // namespace pericontact
