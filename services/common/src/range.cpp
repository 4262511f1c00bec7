#include "mpcg/common/range.hpp"

#include <cstdio>

#include "mpcg/common/input_error.hpp"

namespace mpcg {

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

std::string Range::text() const {
  return (low_open ? "(" : "[") + format_number(low) + ", " + format_number(high) + "]";
}

bool Range::contains(double value) const {
  return (low_open ? value > low : value >= low) && value <= high;
}

Range Range::degrees() const {
  return {rad_to_deg(low), rad_to_deg(high), low_open};
}

void require_in(const std::string& field, double value, const Range& range,
                const std::string& unit) {
  if (range.contains(value)) return;
  throw InputError(field, "must be in " + range.text() + (unit.empty() ? "" : " " + unit) +
                              ", got " + format_number(value));
}

}  // namespace mpcg
