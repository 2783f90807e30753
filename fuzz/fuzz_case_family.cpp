/// The `--set` settings and the family they expand to, on arbitrary text: a case file, a line
/// "--set", then one setting per line ("lattice.pitch=0.25,0.5"). It must answer with a family
/// or an InputError / ModelLimitError, and a family must keep its promises: at most
/// kMaxFamilyRuns runs, each in a folder of its own, every setting applied to every run. Each
/// setting line is also read as a design's target and as a design map's axis: a target or an
/// axis, or an InputError.
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_common.hpp"
#include "pericontact/error.hpp"
#include "pericontact/io/case_design.hpp"
#include "pericontact/io/case_family.hpp"

namespace {

/// A broken promise is a finding.
void require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace pc = pericontact;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto split = text.find("\n--set\n");
  const std::string case_text = text.substr(0, split);
  std::vector<std::string> sets;
  if (split != std::string::npos) {
    std::istringstream lines(text.substr(split + 7));
    for (std::string line; std::getline(lines, line);) sets.push_back(line);
  }
  for (const std::string& setting : sets) {
    try {
      const pc::DesignTarget target = pc::parse_design_target(setting);
      require(!target.result.empty() && std::isfinite(target.value));
    } catch (const pc::InputError&) {
    }
    try {
      const pc::DesignAxis axis = pc::parse_design_axis(setting);
      require(axis.values.size() >= 2 && axis.values.size() <= 1000);
      for (const double v : axis.values) require(std::isfinite(v));
    } catch (const pc::InputError&) {
    }
  }
  try {
    // Each run is read in full (a generated surface made anew): families of a few hundred runs
    // are enough to reach every branch and keep an input's time bounded.
    double runs = 1.0;
    for (const std::string& setting : sets) runs *= pc::parse_case_setting(setting).values.size();
    if (runs > 256.0) return 0;
    const pc::CaseFamily family = pc::case_family(pc::parse_case_tables(case_text, "<fuzz>"), sets,
                                                  fuzz::folder().string(), "<fuzz>");
    require(!family.runs.empty() && family.runs.size() <= pc::kMaxFamilyRuns);
    require(family.single.has_value() == (family.runs.size() == 1));
    std::set<std::string> folders;
    for (const pc::CaseRun& run : family.runs) {
      require(run.assignments.size() == sets.size());
      require(folders.insert(run.folder).second);
      require(run.label.empty() == (family.runs.size() == 1));
    }
  } catch (const pc::InputError&) {
  } catch (const pc::ModelLimitError&) {
  }
  return 0;
}
