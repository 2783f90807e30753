#pragma once
/// Shared by the fuzz targets: a private folder for the files a target writes, and the
/// exceptions that are the readers' documented answers to bad input.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "pericontact/resources.hpp"

namespace fuzz {

/// Requests are checked against a memory limit of 256 MB, well inside the fuzzer's RSS limit:
/// a hostile input asks for a huge grid or map and must be refused, not allocated.
inline const bool limited = [] {
  pericontact::set_memory_limit(256.0 * 1024 * 1024);
  return true;
}();

inline const std::filesystem::path& folder() {
  static const std::filesystem::path dir = [] {
    auto d =
        std::filesystem::temp_directory_path() / ("pericontact_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path write(const std::string& name, const std::uint8_t* data,
                                   std::size_t size) {
  const auto path = folder() / name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace fuzz
