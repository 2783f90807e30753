#pragma once
/// Errors raised by pericontact for invalid input.
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pericontact {

/// Invalid or contradictory input. The message names the offending key, the value that was
/// given and what is allowed, e.g. "lattice.pitch = -1: must be > 0".
class InputError : public std::invalid_argument {
 public:
  InputError(const std::string& key, const std::string& value, const std::string& allowed)
      : std::invalid_argument(shortened(key) + " = " + shortened(value) + ": " + allowed),
        key_(key),
        value_(value),
        allowed_(allowed) {}
  /// The dotted key, e.g. "lattice.pitch".
  const std::string& key() const { return key_; }
  /// The value as given, printed.
  const std::string& value() const { return value_; }
  /// What would have been accepted.
  const std::string& allowed() const { return allowed_; }
  /// `text` cut to its first 60 characters and its length where it is longer than 80 (a long
  /// bad token is not echoed whole), control characters and bytes that are not UTF-8 written as
  /// \xNN (a NUL would end the message where it is read as a C string, an escape sequence would
  /// reach the terminal, a stray byte would make the message no text).
  static std::string shortened(const std::string& text);

 private:
  std::string key_;
  std::string value_;
  std::string allowed_;
};

/// A load the model cannot carry: the spots would touch (a reaching half the nearest-neighbour
/// distance), where the circular-spot assumption of the localization method no longer holds.
class ModelLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  /// With the largest value of each load quantity (by its name, "load_per_indenter",
  /// "P_prime", ...) that the model carries.
  ModelLimitError(const std::string& what, std::vector<std::pair<std::string, double>> largest)
      : std::runtime_error(what), largest_(std::move(largest)) {}
  /// The largest value of `quantity` the model carries; NaN where it is not known.
  double largest(const std::string& quantity) const {
    for (const auto& [name, value] : largest_)
      if (name == quantity) return value;
    return std::numeric_limits<double>::quiet_NaN();
  }

 private:
  std::vector<std::pair<std::string, double>> largest_;
};

/// A solution that is not a contact (a negative load or pressure on a spot beyond round-off):
/// the method does not hold for this profile and load. Refused like a load beyond the model.
class NotAContactError : public ModelLimitError {
 public:
  using ModelLimitError::ModelLimitError;
};

/// The length of the UTF-8 sequence that starts at text[at], 0 where none does (a stray byte,
/// an overlong form, a surrogate, a sequence cut short).
std::size_t utf8_sequence(const std::string& text, std::size_t at);
/// Whether `text` is UTF-8 throughout (JSON and TOML text must be).
bool valid_utf8(const std::string& text);

/// Formats a double for messages: `digits` significant digits (%g), 10 by default, enough to be
/// recognisable in an error message.
std::string format_value(double value, int digits = 10);

/// "did you mean 'x'? " when one of `candidates` is close enough to `given` (case-insensitive
/// edit distance) to be a plausible typo, else "".
std::string did_you_mean(const std::string& given, const std::vector<std::string>& candidates);

/// The items separated by ", ".
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");

}  // namespace pericontact
