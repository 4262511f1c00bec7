// log.csv read back, for `mpcg evaluate` and the tests: the same rows the
// simulator wrote (printed with %.17g, so every double comes back exact).
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/run_output.hpp"

namespace mpcg::simulation {

namespace {

std::vector<std::string> split_csv_line(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();  // a log written on Windows
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string cell_field(std::size_t row, const std::string& column) {
  return "row " + std::to_string(row) + ", column '" + column + "'";
}

/// A number as strtod reads it; "nan" is allowed only where `allow_nan`.
double parse_cell(const std::string& text, std::size_t row, const std::string& column,
                  bool allow_nan) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw InputError(cell_field(row, column), "expected a number, got '" + text + "'");
  if (!allow_nan && !std::isfinite(value))
    throw InputError(cell_field(row, column), "must be finite, got '" + text + "'");
  return value;
}

/// Column name -> position, for the header of a log.
class Header {
 public:
  explicit Header(const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < names.size(); ++i) index_[names[i]] = i;
  }
  bool has(const std::string& name) const { return index_.count(name) > 0; }
  std::size_t at(const std::string& name) const { return index_.at(name); }

 private:
  std::map<std::string, std::size_t> index_;
};

/// Fills one LogRow from a data line; `row` counts data lines from 1.
LogRow parse_row(const Header& header, const std::vector<std::string>& cells, std::size_t row) {
  const auto number = [&](const char* column, bool required, double fallback) {
    if (!header.has(column)) return fallback;
    const std::size_t i = header.at(column);
    if (i >= cells.size()) throw InputError(cell_field(row, column), "missing");
    if (!required && cells[i].empty()) return fallback;
    return parse_cell(cells[i], row, column, !required);
  };
  // An int column (iterations, fix): a whole number an int holds, not NaN.
  const auto whole = [&](const char* column) {
    const double value = number(column, false, 0.0);
    if (!(std::abs(value) <= 1e9) || value != std::floor(value))
      throw InputError(cell_field(row, column), "expected a whole number");
    return static_cast<int>(value);
  };
  const auto text = [&](const char* column) -> std::string {
    if (!header.has(column) || header.at(column) >= cells.size()) return "";
    return cells[header.at(column)];
  };
  LogRow r;
  r.t = number("t", true, 0.0);
  r.s = number("s", true, 0.0);
  r.d = number("d", true, 0.0);
  r.r_ref = number("r_ref", true, 0.0);
  r.r = number("r", true, 0.0);
  const double line = number("line", true, 0.0);
  if (line < 0.0 || line != std::floor(line) || line > 1e9)
    throw InputError(cell_field(row, "line"), "expected a line index (0, 1, ...)");
  r.line = static_cast<int>(line);
  r.x = number("x", false, 0.0);
  r.y = number("y", false, 0.0);
  r.psi = number("psi", false, 0.0);
  r.u = number("u", false, 0.0);
  r.beta = number("beta", false, 0.0);
  r.d_int = number("d_int", false, 0.0);
  r.solve_ms = number("solve_ms", false, 0.0);
  r.iterations = whole("iterations");
  r.solver_status = header.has("solver_status") ? text("solver_status") : "none";
  r.reference_source = text("reference_source");
  r.psi_ref = number("psi_ref", false, 0.0);
  r.x_nav = number("x_nav", false, r.x);
  r.y_nav = number("y_nav", false, r.y);
  r.fix = whole("fix");
  r.fix_x = number("fix_x", false, std::nan(""));
  r.fix_y = number("fix_y", false, std::nan(""));
  r.note = text("note");  // a recorder's marks (LogRow::note)
  // A log of a run that estimated the current (estimate_log_columns).
  if (header.has("nu_x_hat")) {
    r.estimate = EstimateColumns{number("nu_x_hat", false, std::nan("")),
                                 number("nu_y_hat", false, std::nan("")),
                                 number("nu_x_sigma", false, std::nan("")),
                                 number("nu_y_sigma", false, std::nan("")),
                                 whole("nu_valid") != 0,
                                 whole("nu_samples")};
  }
  return r;
}

}  // namespace

const std::vector<const char*>& required_log_columns() {
  static const std::vector<const char*> columns = {"t", "s", "d", "r_ref", "r", "line"};
  return columns;
}

std::vector<LogRow> read_log_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("log", "cannot read " + file.string());
  std::string line;
  if (!std::getline(in, line)) throw InputError("log", file.string() + " is empty");
  const Header header(split_csv_line(line));
  for (const char* column : required_log_columns()) {
    if (!header.has(column))
      throw InputError("column '" + std::string(column) + "'", "missing from " + file.string());
  }
  std::vector<LogRow> rows;
  for (std::size_t row = 1; std::getline(in, line); ++row) {
    if (line.empty() || line == "\r") continue;
    rows.push_back(parse_row(header, split_csv_line(line), row));
  }
  return rows;
}

}  // namespace mpcg::simulation
