// The one exception type for rejected input: it names the offending field so
// that every front end (command line, config file, DDS message) can report it.
#pragma once

#include <stdexcept>
#include <string>

namespace mpcg {

class InputError : public std::invalid_argument {
 public:
  InputError(std::string field, const std::string& reason);

  /// The name of the rejected field, e.g. "Tp" or "waypoints[2].x".
  const std::string& field() const noexcept { return field_; }
  /// Why it was rejected: what() without the "field: " in front, for
  /// re-reporting under another name.
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string field_;
  std::string reason_;
};

/// Throws InputError unless `value` is finite.
void require_finite(const std::string& field, double value);
/// Throws InputError unless `value` is finite and > 0.
void require_positive(const std::string& field, double value);
/// Throws InputError unless `value` is finite and >= 0.
void require_non_negative(const std::string& field, double value);
/// Throws InputError unless `value` <= `limit` ("must be <= 3600 s, got 1e+300";
/// `unit` follows the limit, e.g. " s").
void require_at_most(const std::string& field, double value, double limit,
                     const std::string& unit = "");

}  // namespace mpcg
