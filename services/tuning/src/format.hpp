// Numbers as text for the tuner's files and reports: one printf-style
// formatter, so a number reads the same in report.md, the CSV and the legends.
#pragma once

#include <cstdio>
#include <string>

namespace mpcg::tuning {

/// `value` formatted by the printf format `fmt` (one double conversion).
inline std::string format(const char* fmt, double value) {
  char text[48];
  std::snprintf(text, sizeof text, fmt, value);
  return text;
}

/// The shortest usual form ("%g"): 30, 0.001, 1e-05.
inline std::string g(double value) {
  return format("%g", value);
}

}  // namespace mpcg::tuning
