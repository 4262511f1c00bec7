// The scenario settings shared by the command line and YAML config files:
// one table of keys, so `--Tp 30` and `Tp: 30` are the same setting and a
// bad value is reported under the same name either way.
#pragma once

#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mpcg/scenario/scenario.hpp"

namespace mpcg::scenarios {

struct SettingSpec {
  std::string key;  ///< flag name without "--", YAML key
  std::string help;
  bool is_switch;  ///< a flag without a value on the command line (true/false in YAML)
  std::function<void(Scenario&, const std::string&)> apply;
};

/// Every scenario setting, in help order.
const std::vector<SettingSpec>& scenario_settings();

/// Collects scenario settings from the command line and a --config file.
class ScenarioOptions {
 public:
  /// Registers --config and every setting's flag on `command` (or only the
  /// settings named in `only`, for a process that takes a few of them).
  void add_to(CLI::App& command, const std::vector<std::string>& only = {});
  /// The scenario: `defaults` (the mission preset unless the command says
  /// otherwise), then the preset named by --preset or the config file, then
  /// the config file's other keys, then the other flags given. Throws
  /// mpcg::InputError naming the key for any bad value.
  Scenario build(Scenario defaults = preset_scenario()) const;

 private:
  /// The setting is registered and its flag was given.
  bool given(const std::string& key) const;

  std::string config_file_;
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> switches_;
  std::vector<std::string> registered_;
  CLI::App* command_ = nullptr;
};

/// Applies a YAML mapping of settings (keys as on the command line; '_'
/// may stand for '-'); a `preset` key first, whatever its place. Throws
/// mpcg::InputError naming the key.
void apply_yaml_file(Scenario& scenario, const std::filesystem::path& file);

/// A --preset flag's value and a --config file, either of them "" for none,
/// in the one order every command uses: the flag's preset, then the file's
/// keys (the file's own preset only without the flag, which overrides it).
/// Throws mpcg::InputError naming the key ("preset" for a bad flag).
void apply_preset_and_config(Scenario& scenario, const std::string& preset,
                             const std::string& config_file);

/// The same for an already parsed mapping (e.g. the `scenario:` part of a
/// tuning config); `source` names it in messages. A null node changes nothing.
void apply_yaml_node(Scenario& scenario, const YAML::Node& settings, const std::string& source);

/// Parses "x1,y1;x2,y2;..." into waypoints (InputError "waypoints").
std::vector<path::Point> parse_waypoints(const std::string& text);

}  // namespace mpcg::scenarios
