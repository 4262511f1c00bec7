#include "mpcg/process/command_line.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "mpcg/common/suggest.hpp"

namespace mpcg::process {

namespace {

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

/// The deepest subcommand the command line selected: the one a stray
/// argument was meant for.
const CLI::App* selected_command(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    if (sub->parsed()) return selected_command(*sub);
  }
  return &app;
}

std::vector<std::string> flag_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::App* app = &command; app != nullptr; app = app->get_parent()) {
    for (const CLI::Option* option : app->get_options()) {
      for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    }
  }
  return names;
}

std::vector<std::string> subcommand_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::App* sub : command.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

/// "--Tpp=3" -> "--Tpp".
std::string flag_of(const std::string& argument) {
  return argument.substr(0, argument.find('='));
}

/// The first argument nothing took and what it is probably a typo of.
std::string suggestion(const CLI::App& app) {
  const CLI::App* command = selected_command(app);
  for (const std::string& argument : app.remaining(true)) {
    const bool is_flag = argument.rfind("--", 0) == 0;
    if (!is_flag && command->get_subcommands({}).empty()) continue;  // a stray value
    const std::string word = is_flag ? flag_of(argument) : argument;
    const std::string match =
        closest_match(word, is_flag ? flag_names(*command) : subcommand_names(*command));
    if (!match.empty()) return word + ": did you mean " + match + "?";
  }
  return "";
}

}  // namespace

const char* version() {
  return MPCG_VERSION;
}

void prepare_command_line(CLI::App& app, const std::string& name) {
  app.set_version_flag("--version", name + " " + version());
  // Every number's default in --help, set once here (subcommands inherit it).
  app.option_defaults()->always_capture_default();
}

std::string parse_error_message(const CLI::App& app, const CLI::ParseError& error) {
  std::string message = error.what();
  const std::string hint = suggestion(app);
  if (!hint.empty()) message += "\n" + hint;
  return message;
}

int parse_command_line(CLI::App& app, int argc, char** argv, const std::string& name) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);  // --help, --version
    std::fprintf(stderr, "%s: %s\n", name.c_str(), parse_error_message(app, error).c_str());
    std::fprintf(stderr, "Run with --help for the list of options.\n");
    return 2;
  }
  return -1;
}

CLI::Validator in_range(double low, double high, const std::string& unit, bool low_open) {
  const std::string range = std::string(low_open ? "(" : "[") + format_number(low) + ", " +
                            format_number(high) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0.0;
        try {
          std::size_t used = 0;
          value = std::stod(text, &used);
          if (used != text.size()) return "expected a number, got '" + text + "'";
        } catch (const std::exception&) {
          return "expected a number, got '" + text + "'";
        }
        const bool inside = (low_open ? value > low : value >= low) && value <= high;
        return inside ? "" : "must be in " + range + ", got " + text;
      },
      range);
}

}  // namespace mpcg::process
