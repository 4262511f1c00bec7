#include "mpcg/common/parse.hpp"

#include <cmath>
#include <exception>

#include "mpcg/common/input_error.hpp"

namespace mpcg {

double parse_number(const std::string& field, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw InputError(field, "expected a number, got '" + text + "'");
  if (!std::isfinite(value)) throw InputError(field, "must be a finite number, got '" + text + "'");
  return value;
}

int parse_integer(const std::string& field, const std::string& text) {
  const double value = parse_number(field, text);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    throw InputError(field, "expected a whole number, got '" + text + "'");
  }
  return static_cast<int>(value);
}

bool parse_bool(const std::string& field, const std::string& text) {
  if (text == "true" || text == "yes" || text == "1") return true;
  if (text == "false" || text == "no" || text == "0") return false;
  throw InputError(field, "expected true or false, got '" + text + "'");
}

}  // namespace mpcg
