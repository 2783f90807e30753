/// A tabulated indenter profile (CSV) on arbitrary bytes, read and solved by the localization
/// method: an Indenter and a solution, or an InputError / ModelLimitError.
#include <cstdint>

#include "fuzz_common.hpp"
#include "pericontact/error.hpp"
#include "pericontact/io/case_reader.hpp"
#include "pericontact/study/solve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::write("profile.csv", data, size);
  try {
    const pericontact::Case c = pericontact::read_case_string(
        "[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 1.0\n"
        "[indenter]\nshape = \"table\"\nfile = \"profile.csv\"\n"
        "[load]\nnominal_pressure = 0.01\n",
        fuzz::folder().string());
    pericontact::solve(c.problem, c.load->spec, c.solver);
  } catch (const pericontact::InputError&) {
  } catch (const pericontact::ModelLimitError&) {
  }
  return 0;
}
