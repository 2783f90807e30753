/// The case reader on arbitrary text: it must answer with a Case or an InputError, nothing
/// else (no crash, no other exception, no sanitizer report).
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "pericontact/error.hpp"
#include "pericontact/io/case_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    pericontact::read_case_string(text, fuzz::folder().string());
  } catch (const pericontact::InputError&) {
  } catch (const pericontact::ModelLimitError&) {
  }
  return 0;
}
