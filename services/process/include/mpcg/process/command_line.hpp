// What every mpcg binary's command line shares (mpcg, guidance_server,
// low_level_controller, vehicle_sim): --version, defaults in --help, a
// suggestion for a mistyped subcommand or flag, exit status 2 for bad
// input, and range checks of numeric flags that name the flag.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace mpcg::process {

/// The project's version (CMake's project(VERSION)), e.g. "0.1.0".
const char* version();

/// Call first, before any option is added: --version ("NAME VERSION") and
/// every option's default shown in --help.
void prepare_command_line(CLI::App& app, const std::string& name);

/// Parses; returns -1 to go on, else the exit status: 0 after --help or
/// --version, 2 after a parse error, printed as "NAME: ..." with a
/// suggestion ("did you mean simulate?") and a pointer to --help.
int parse_command_line(CLI::App& app, int argc, char** argv, const std::string& name);

/// The message for a parse error of `app` (without the program's name):
/// CLI11's text and, for an argument nothing took, the closest subcommand
/// or flag of the command it was given to.
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& error);

/// A check for a numeric flag: the value in [low, high], or (low, high]
/// with `low_open`; its message names the range and the unit.
CLI::Validator in_range(double low, double high, const std::string& unit, bool low_open = false);

}  // namespace mpcg::process
