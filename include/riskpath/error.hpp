#pragma once
// The one error type riskpath throws on misuse: bad parameters, bad scenario files, I/O failures.

#include <stdexcept>
#include <string>
#include <string_view>

namespace riskpath {

/// Thrown on misuse. The message is one line naming the field, its value and the bound it breaks.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `text` as a message echoes it: at most 60 characters, a longer text cut and its length given
/// ("aaaa... (10485760 characters)"), so that a huge value cannot flood the error line.
std::string echo(std::string_view text);

/// Throws Error("<field> = <value>: <requirement>"), e.g. "vehicle.speed_mps = -1: must be > 0".
[[noreturn]] void throw_field_error(std::string_view field, double value, std::string_view requirement);

/// Throws unless `value` is finite and lo < value (strict) or lo <= value (inclusive).
void require_greater(std::string_view field, double value, double lo);
void require_at_least(std::string_view field, double value, double lo);
/// Throws unless `value` is finite and lo <= value <= hi.
void require_in_range(std::string_view field, double value, double lo, double hi);
/// Throws unless `value` is finite and lo < value < hi.
void require_open_interval(std::string_view field, double value, double lo, double hi);
/// Throws unless `value` is finite.
void require_finite(std::string_view field, double value);

}  // namespace riskpath
