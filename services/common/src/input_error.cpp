#include "mpcg/common/input_error.hpp"

#include <cmath>
#include <sstream>

namespace mpcg {

InputError::InputError(std::string field, const std::string& reason)
    : std::invalid_argument(field + ": " + reason), field_(std::move(field)), reason_(reason) {}

namespace {
std::string describe(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}
}  // namespace

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value))
    throw InputError(field, "must be a finite number, got " + describe(value));
}

void require_positive(const std::string& field, double value) {
  require_finite(field, value);
  if (value <= 0.0) throw InputError(field, "must be > 0, got " + describe(value));
}

void require_non_negative(const std::string& field, double value) {
  require_finite(field, value);
  if (value < 0.0) throw InputError(field, "must be >= 0, got " + describe(value));
}

void require_at_most(const std::string& field, double value, double limit,
                     const std::string& unit) {
  if (!(value <= limit)) {
    throw InputError(field, "must be <= " + describe(limit) + unit + ", got " + describe(value));
  }
}

}  // namespace mpcg
