#pragma once
/// Progress of long computations: a callback told, before each step, what is being done
/// ("grid 512 x 882", "sweep 3/50 ..."). Empty = no progress reports.
#include <functional>
#include <string>

namespace pericontact {

using Progress = std::function<void(const std::string&)>;

}  // namespace pericontact
