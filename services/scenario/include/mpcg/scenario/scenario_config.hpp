// The scenario settings shared by the command line and YAML config files:
// one table of keys, so `--Tp 30` and `Tp: 30` are the same setting and a
// bad value is reported under the same name either way.
#pragma once

#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/common/range.hpp"
#include "mpcg/scenario/scenario.hpp"

namespace mpcg::scenarios {

/// What a setting's value is: it decides the help's placeholder and how
/// the value is read.
enum class SettingKind { kText, kNumber, kInteger, kSwitch };

/// The physical range of a numeric setting (mpcg/common/range.hpp), in the
/// flag's unit (deg/s for rmax-deg). The ranges of every setting a topic
/// carries too (Tp, Ts, r_max, U, switch distance, ...) are mpcg::ranges,
/// the one table the message checks use; the rest (d0, epsilon, the
/// baselines' gains) are written in scenario_settings. Checked by validate()
/// whatever set the value: a flag, a YAML key, a tuning config or a preset.
using mpcg::Range;

struct SettingSpec {
  std::string key;  ///< flag name without "--", YAML key
  std::string help;
  bool is_switch;  ///< a flag without a value on the command line (true/false in YAML)
  std::function<void(Scenario&, const std::string&)> apply;
  SettingKind kind = SettingKind::kText;
  /// Numeric settings: the unit of the value as given ("s", "deg/s"; "" for none),
  /// its range and the value of a scenario in that unit.
  std::string unit;
  std::optional<Range> range;
  std::function<double(const Scenario&)> value;
};

/// Every scenario setting, in help order.
const std::vector<SettingSpec>& scenario_settings();

using mpcg::format_number;

/// Throws mpcg::InputError naming the key of the first numeric setting of
/// `scenario` outside its range ("Tp: must be in (0, 300] s, got 1e+06").
void check_ranges(const Scenario& scenario);

/// A setting's default as its flag would take it ("15", "20", "mpc",
/// "0,0;0,100"); "" for a switch.
std::string default_text(const SettingSpec& spec, const Scenario& scenario);

/// The valued settings (not the switches) in which `to` differs from
/// `from`, as flags: "--preset paper --U 1" ("" if none).
std::string changed_settings(const Scenario& from, const Scenario& to);

/// Collects scenario settings from the command line and a --config file.
class ScenarioOptions {
 public:
  /// Registers --config and every setting's flag on `command` (or only the
  /// settings named in `only`, for a process that takes a few of them).
  /// The help shows each setting's unit, range and its value in `shown`
  /// (the defaults the command builds from).
  void add_to(CLI::App& command, const std::vector<std::string>& only = {},
              const Scenario& shown = preset_scenario());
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
