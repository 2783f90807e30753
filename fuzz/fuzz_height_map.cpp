/// The height-map readers (.npy and CSV) on arbitrary bytes: a map or an InputError.
#include <cstdint>

#include "fuzz_common.hpp"
#include "pericontact/error.hpp"
#include "pericontact/io/height_map_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The first byte chooses the format, the rest is the file.
  if (size == 0) return 0;
  const char* name = (data[0] & 1) != 0 ? "map.npy" : "map.csv";
  const auto path = fuzz::write(name, data + 1, size - 1);
  try {
    pericontact::read_height_map(path.string(), 1.0, 1.0);
  } catch (const pericontact::InputError&) {
  }
  return 0;
}
