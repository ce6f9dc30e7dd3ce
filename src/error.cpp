#include "riskpath/error.hpp"

#include <cmath>

#include <fmt/format.h>

namespace riskpath {

std::string echo(std::string_view text) {
  constexpr std::size_t max_chars = 60;
  if (text.size() <= max_chars) return std::string(text);
  return fmt::format("{}... ({} characters)", text.substr(0, max_chars), text.size());
}

void throw_field_error(std::string_view field, double value, std::string_view requirement) {
  throw Error(fmt::format("{} = {}: {}", field, value, requirement));
}

void require_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) throw_field_error(field, value, "must be a finite number");
}

void require_greater(std::string_view field, double value, double lo) {
  require_finite(field, value);
  if (!(value > lo)) throw_field_error(field, value, fmt::format("must be > {}", lo));
}

void require_at_least(std::string_view field, double value, double lo) {
  require_finite(field, value);
  if (!(value >= lo)) throw_field_error(field, value, fmt::format("must be >= {}", lo));
}

void require_in_range(std::string_view field, double value, double lo, double hi) {
  require_finite(field, value);
  if (!(value >= lo && value <= hi)) throw_field_error(field, value, fmt::format("must be in [{}, {}]", lo, hi));
}

void require_open_interval(std::string_view field, double value, double lo, double hi) {
  require_finite(field, value);
  if (!(value > lo && value < hi)) throw_field_error(field, value, fmt::format("must be in ({}, {})", lo, hi));
}

}  // namespace riskpath
