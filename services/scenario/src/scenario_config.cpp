#include "mpcg/scenario/scenario_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/common/parse.hpp"
#include "mpcg/common/suggest.hpp"

namespace mpcg::scenarios {

namespace {

constexpr const char* kPresetKey = "preset";

std::string help_text(const std::string& help, const std::string& unit, const Range& range) {
  return help + (unit.empty() ? "" : " [" + unit + "]") + ", in " + range.text();
}

// Builders for the table below: `field` gives the setting's place in a
// Scenario (a generic lambda, so it reads a const one too), so each row
// names a key, its help, unit, range and where it goes.
template <typename Field>
SettingSpec number(std::string key, std::string help, std::string unit, Range range, Field field) {
  return {key,
          help_text(help, unit, range),
          false,
          [key, field](Scenario& s, const std::string& v) { field(s) = parse_number(key, v); },
          SettingKind::kNumber,
          std::move(unit),
          range,
          [field](const Scenario& s) { return static_cast<double>(field(s)); }};
}

/// Given in degrees (per second), kept in radians.
template <typename Field>
SettingSpec degrees(std::string key, std::string help, std::string unit, Range range, Field field) {
  return {key,
          help_text(help, unit, range),
          false,
          [key, field](Scenario& s, const std::string& v) {
            field(s) = deg_to_rad(parse_number(key, v));
          },
          SettingKind::kNumber,
          std::move(unit),
          range,
          [field](const Scenario& s) { return rad_to_deg(field(s)); }};
}

template <typename Field>
SettingSpec integer(std::string key, std::string help, std::string unit, Range range, Field field) {
  return {key,
          help_text(help, unit, range),
          false,
          [key, field](Scenario& s, const std::string& v) { field(s) = parse_integer(key, v); },
          SettingKind::kInteger,
          std::move(unit),
          range,
          [field](const Scenario& s) { return static_cast<double>(field(s)); }};
}

template <typename Setter>
SettingSpec custom(std::string key, std::string help, Setter setter, bool is_switch = false) {
  return {key,
          std::move(help),
          is_switch,
          [key, setter](Scenario& s, const std::string& v) { setter(s, key, v); },
          is_switch ? SettingKind::kSwitch : SettingKind::kText,
          "",  // no unit, range or numeric value: checked by `setter` itself
          std::nullopt,
          nullptr};
}

/// A custom setting whose value is a number all the same (the help's placeholder).
SettingSpec with_kind(SettingSpec spec, SettingKind kind) {
  spec.kind = kind;
  return spec;
}

std::string normalise_key(std::string key) {
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}

const SettingSpec* find_setting(const std::string& key) {
  for (const SettingSpec& spec : scenario_settings()) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

// A scalar's text. yaml-cpp's as<std::string>() throws its own BadConversion
// for a sequence or a mapping (`[0, {1: 2}]`, `? [a]: 1`); this names the field.
std::string scalar_text(const YAML::Node& node, const std::string& field, const char* expected) {
  if (!node.IsScalar()) throw InputError(field, expected);
  return node.Scalar();
}

// A YAML value as the text the command line would carry.
std::string yaml_scalar_text(const std::string& key, const YAML::Node& node) {
  if (key == "waypoints" && node.IsSequence()) {
    std::ostringstream text;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node point = node[i];
      if (!point.IsSequence() || point.size() != 2) {
        throw InputError("waypoints[" + std::to_string(i) + "]", "expected [x, y]");
      }
      const std::string field = "waypoints[" + std::to_string(i) + "]";
      text << (i ? ";" : "") << scalar_text(point[0], field + ".x", "expected a number") << ","
           << scalar_text(point[1], field + ".y", "expected a number");
    }
    return text.str();
  }
  return scalar_text(node, key, "expected a single value");
}

}  // namespace

std::vector<path::Point> parse_waypoints(const std::string& text) {
  std::vector<path::Point> points;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ';')) {
    const std::string field = "waypoints[" + std::to_string(points.size()) + "]";
    const auto comma = item.find(',');
    if (comma == std::string::npos) throw InputError(field, "expected 'x,y', got '" + item + "'");
    points.push_back({parse_number(field + ".x", item.substr(0, comma)),
                      parse_number(field + ".y", item.substr(comma + 1))});
  }
  return points;
}

const std::vector<SettingSpec>& scenario_settings() {
  // clang-format off
  // The ranges are physical (docs/scenarios.md, "Ranges"): a marine
  // vehicle's speeds, rates and distances, a horizon a solve can cover. A
  // value outside them is a typo or a unit mistake, refused naming the key.
  static const std::vector<SettingSpec> settings = {
      custom(kPresetKey, "guidance settings to start from: mission (the defaults) | paper (the paper's OCP exactly); other settings override it",
             [](Scenario& s, const std::string& k, const std::string& v) { apply_preset(s, parse_preset(v, k)); }),
      number("Tp", "prediction horizon", "s", ranges::kHorizon, [](auto& s) -> auto& { return s.mpc.Tp; }),
      integer("Nsteps", "control intervals over the horizon", "", ranges::kIntervals, [](auto& s) -> auto& { return s.mpc.Nsteps; }),
      custom("horizon-mode", "acado (Nsteps intervals of Tp/Nsteps) | control-horizon (Tc = Nsteps*Ts)",
             [](Scenario& s, const std::string& k, const std::string& v) { s.mpc.horizon_mode = mpc::parse_horizon_mode(v, k); }),
      number("Kd", "weight of d^2", "", ranges::kWeight, [](auto& s) -> auto& { return s.mpc.Kd; }),
      number("Kbeta", "weight of beta^2", "", ranges::kWeight, [](auto& s) -> auto& { return s.mpc.Kbeta; }),
      number("Kdint", "weight of d_int^2", "", ranges::kWeight, [](auto& s) -> auto& { return s.mpc.Kdint; }),
      custom("model", "prediction model: linear | sin",
             [](Scenario& s, const std::string& k, const std::string& v) { s.mpc.model = mpc::parse_model(v, k); }),
      custom("path-model", "predict along the path: its curvature ahead in the model (docs/mpc.md)",
             [](Scenario& s, const std::string& k, const std::string& v) { s.mpc.path_model = parse_bool(k, v); }, true),
      custom("current-estimation", "on | off: estimate the current and give the model its components across and along the path",
             [](Scenario& s, const std::string& k, const std::string& v) {
               if (v != "on" && v != "off") throw InputError(k, "must be 'on' or 'off', got '" + v + "'");
               s.current_estimation = v == "on";
             }),
      number("current-estimator-fix-sigma", "current estimator: sigma of a position fix per axis", "m", ranges::kFixSigma,
             [](auto& s) -> auto& { return s.current_estimator.fix_sigma; }),
      number("current-estimator-current-noise", "current estimator: random walk of the current", "m/s/sqrt(s)", ranges::kCurrentNoise,
             [](auto& s) -> auto& { return s.current_estimator.filter.current_noise; }),
      number("current-estimator-initial-current-sigma", "current estimator: prior sigma of the current", "m/s", ranges::kCurrentSigma,
             [](auto& s) -> auto& { return s.current_estimator.filter.initial_current_sigma; }),
      number("current-estimator-gate", "current estimator: innovation gate", "sigma", ranges::kGate,
             [](auto& s) -> auto& { return s.current_estimator.filter.gate; }),
      number("current-estimator-max-gap", "current estimator: a longer gap between samples restarts it", "s", ranges::kMaxGap,
             [](auto& s) -> auto& { return s.current_estimator.max_gap; }),
      integer("current-estimator-min-samples", "current estimator: fixes before the estimate is reported valid", "", ranges::kMinSamples,
              [](auto& s) -> auto& { return s.current_estimator.min_samples; }),
      number("current-estimator-valid-sigma", "current estimator: reported valid below this sigma", "m/s", ranges::kCurrentSigma,
             [](auto& s) -> auto& { return s.current_estimator.valid_sigma; }),
      custom("no-dint", "leave the integral state d_int out of the model",
             [](Scenario& s, const std::string& k, const std::string& v) { s.mpc.use_dint = !parse_bool(k, v); }, true),
      number("nu-hat", "current estimate across the line fed to the model", "m/s", ranges::kCurrentSpeed, [](auto& s) -> auto& { return s.mpc.nu_hat; }),
      number("d-int-zone", "anti-windup: integrate d into d_int only while |d| < this; 0 = always", "m", ranges::kDintZone,
             [](auto& s) -> auto& { return s.mpc.d_int_zone; }),
      integer("collocation-degree", "Radau IIA points per element", "", ranges::kCollocationDegree,
              [](auto& s) -> auto& { return s.mpc.collocation_degree; }),
      integer("elements-per-interval", "collocation elements per control interval", "", ranges::kElementsPerInterval,
              [](auto& s) -> auto& { return s.mpc.elements_per_interval; }),
      number("tol", "Ipopt tolerance", "", ranges::kTolerance, [](auto& s) -> auto& { return s.mpc.ipopt.tol; }),
      integer("max-iter", "Ipopt iteration limit per solve", "", ranges::kIterations, [](auto& s) -> auto& { return s.mpc.ipopt.max_iter; }),
      number("max-solve-time", "wall-time budget per solve", "s", ranges::kSolveTime, [](auto& s) -> auto& { return s.mpc.ipopt.max_solve_time; }),
      number("d0", "initial cross-track error", "m", within(-1000, 1000), [](auto& s) -> auto& { return s.d0; }),
      number("beta0", "initial heading error (pi: pointing backwards)", "rad", within(-2 * kPi, 2 * kPi), [](auto& s) -> auto& { return s.beta0; }),
      number("s0", "initial along-track position", "m", within(-10000, 10000), [](auto& s) -> auto& { return s.s0; }),
      number("U", "surge speed through the water", "m/s", ranges::kSurgeSpeed, [](auto& s) -> auto& { return s.U; }),
      number("current-x", "current, earth x", "m/s", ranges::kCurrentSpeed, [](auto& s) -> auto& { return s.current.x; }),
      number("current-y", "current, earth y", "m/s", ranges::kCurrentSpeed, [](auto& s) -> auto& { return s.current.y; }),
      degrees("rmax-deg", "yaw-rate bound", "deg/s", ranges::kYawRateBound.degrees(), [](auto& s) -> auto& { return s.r_max; }),
      number("duration", "simulated time", "s", ranges::kDuration, [](auto& s) -> auto& { return s.duration; }),
      number("Ts", "guidance sample time", "s", ranges::kSampleTime, [](auto& s) -> auto& { return s.Ts; }),
      number("epsilon", "steady-state zone of the indices", "m", above(0, 100), [](auto& s) -> auto& { return s.epsilon; }),
      number("switch-distance", "switch legs this far before a line's end", "m", ranges::kSwitchDistance, [](auto& s) -> auto& { return s.switch_distance; }),
      number("turn-radius", "join the lines by arcs of this radius; 0 = corners", "m", ranges::kTurnRadius, [](auto& s) -> auto& { return s.turn_radius; }),
      integer("rk4-substeps", "RK4 steps per sample for the vehicle", "", within(1, 1000), [](auto& s) -> auto& { return s.rk4_substeps; }),
      custom("vehicle", "vehicle model: kinematic | dynamic",
             [](Scenario& s, const std::string& k, const std::string& v) { s.vehicle = parse_vehicle(v, k); }),
      custom("waypoints", "mission waypoints 'x1,y1;x2,y2;...' [m], no two consecutive ones equal",
             [](Scenario& s, const std::string&, const std::string& v) { s.waypoints = parse_waypoints(v); }),
      // Guidance laws and navigation (docs/baselines.md, docs/navigation.md).
      custom("guidance", "guidance law: mpc | lcf | ilos | los",
             [](Scenario& s, const std::string& k, const std::string& v) { s.guidance = guidance::parse_law(v, k); }),
      degrees("lcf-approach-angle-deg", "LCF approach angle theta_a", "deg", above(0, 90), [](auto& s) -> auto& { return s.lcf.approach_angle; }),
      number("lcf-k-delta", "LCF approach-angle slope k_delta", "1/m", above(0, 100), [](auto& s) -> auto& { return s.lcf.k_delta; }),
      number("lcf-k-target", "LCF virtual-target gain k1", "1/s", above(0, 100), [](auto& s) -> auto& { return s.lcf.k_target; }),
      number("los-lookahead", "(I)LOS lookahead distance Delta", "m", above(0, 1000), [](auto& s) -> auto& { return s.ilos.lookahead; }),
      number("ilos-sigma", "ILOS integral gain sigma", "m/s", within(0, 10), [](auto& s) -> auto& { return s.ilos.sigma; }),
      custom("navigation", "position source: ideal | gps | usbl (through the navigation filter)",
             [](Scenario& s, const std::string& k, const std::string& v) { s.navigation.sensor = navigation::parse_sensor(v, k); }),
      with_kind(custom("seed", "seed of the sensor noise, a whole number >= 0", [](Scenario& s, const std::string& k, const std::string& v) {
               const double seed = parse_number(k, v);
               if (seed < 0.0 || seed != std::floor(seed) || seed > 9007199254740992.0)
                 throw InputError(k, "expected a whole number >= 0, got '" + v + "'");
               s.navigation.seed = static_cast<std::uint64_t>(seed);
             }), SettingKind::kInteger),
      // White Gaussian noise on what the sensors report (default 0: off).
      number("position-noise", "noise on the reported position, sigma per axis", "m", within(0, 100),
             [](auto& s) -> auto& { return s.navigation.position_sigma; }),
      degrees("heading-noise-deg", "noise on the reported heading, sigma", "deg", within(0, 180),
              [](auto& s) -> auto& { return s.navigation.heading_sigma; }),
      degrees("yaw-rate-noise-deg", "noise on the reported yaw rate, sigma", "deg/s", within(0, 180),
              [](auto& s) -> auto& { return s.navigation.yaw_rate_sigma; }),
      number("surge-noise", "noise on the reported surge speed, sigma", "m/s", within(0, 10),
             [](auto& s) -> auto& { return s.navigation.surge_sigma; }),
  };
  // clang-format on
  return settings;
}

void check_ranges(const Scenario& scenario) {
  for (const SettingSpec& spec : scenario_settings()) {
    if (!spec.range) continue;
    const double value = spec.value(scenario);
    if (!spec.range->contains(value)) {
      throw InputError(spec.key, "must be in " + spec.range->text() +
                                     (spec.unit.empty() ? "" : " " + spec.unit) + ", got " +
                                     format_number(value));
    }
  }
}

std::string default_text(const SettingSpec& spec, const Scenario& s) {
  if (spec.value) return format_number(spec.value(s));
  if (spec.key == kPresetKey) return to_string(s.preset);
  if (spec.key == "horizon-mode") return mpc::to_string(s.mpc.horizon_mode);
  if (spec.key == "model") return mpc::to_string(s.mpc.model);
  if (spec.key == "current-estimation") return s.current_estimation ? "on" : "off";
  if (spec.key == "vehicle") return to_string(s.vehicle);
  if (spec.key == "guidance") return guidance::to_string(s.guidance);
  if (spec.key == "navigation") return navigation::to_string(s.navigation.sensor);
  if (spec.key == "seed") return std::to_string(s.navigation.seed);
  if (spec.key == "waypoints") {
    std::string text;
    for (const path::Point& p : s.waypoints) {
      text += (text.empty() ? "" : ";") + format_number(p.x) + "," + format_number(p.y);
    }
    return text;
  }
  return "";  // switches: off unless given
}

std::string changed_settings(const Scenario& from, const Scenario& to) {
  std::string text;
  for (const SettingSpec& spec : scenario_settings()) {
    if (spec.is_switch) continue;
    const std::string value = default_text(spec, to);
    if (value == default_text(spec, from)) continue;
    text += (text.empty() ? "--" : " --") + spec.key + " " + value;
  }
  return text;
}

namespace {

/// "; did you mean Tp?" for a mistyped setting, "" if none is close.
std::string did_you_mean(const std::string& key) {
  std::vector<std::string> keys;
  for (const SettingSpec& spec : scenario_settings()) keys.push_back(spec.key);
  const std::string match = closest_match(key, keys);
  return match.empty() ? "" : "; did you mean " + match + "?";
}

/// The preset first, whatever the key order, so that the other keys
/// override it; `with_preset` false leaves the file's preset out (a
/// --preset flag overrides it).
void apply_settings(Scenario& scenario, const YAML::Node& settings, const std::string& source,
                    bool with_preset) {
  if (settings.IsNull()) return;  // an empty file changes nothing
  if (!settings.IsMap()) throw InputError("config", source + ": expected a mapping of settings");
  std::vector<std::pair<const SettingSpec*, std::string>> entries;
  // yaml-cpp keeps every pair of a mapping and a lookup finds one of them:
  // a key given twice is a mistake whichever was meant.
  std::map<std::string, int> seen;  // key -> its line, from 1
  for (const auto& entry : settings) {
    const std::string key =
        normalise_key(scalar_text(entry.first, "config", "a setting's name must be plain text"));
    const int line = entry.first.Mark().line + 1;
    if (const auto first = seen.find(key); first != seen.end()) {
      throw InputError(key, "given twice in " + source + " (lines " +
                                std::to_string(first->second) + " and " + std::to_string(line) +
                                ")");
    }
    seen.emplace(key, line);
    const SettingSpec* spec = find_setting(key);
    if (spec == nullptr) {
      // `"": 1` has no key to name: report it under the file's field.
      throw InputError(key.empty() ? "config" : key,
                       "unknown setting '" + key + "' in " + source + did_you_mean(key));
    }
    const std::string value = yaml_scalar_text(key, entry.second);
    if (key != kPresetKey) {
      entries.emplace_back(spec, value);
    } else if (with_preset) {
      entries.emplace(entries.begin(), spec, value);
    }
  }
  for (const auto& [spec, value] : entries) spec->apply(scenario, value);
}

YAML::Node load_yaml_file(const std::filesystem::path& file) {
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& error) {
    throw InputError("config", file.string() + ": " + error.what());
  }
}

}  // namespace

void apply_yaml_node(Scenario& scenario, const YAML::Node& settings, const std::string& source) {
  apply_settings(scenario, settings, source, true);
}

void apply_yaml_file(Scenario& scenario, const std::filesystem::path& file) {
  apply_yaml_node(scenario, load_yaml_file(file), file.string());
}

void apply_preset_and_config(Scenario& scenario, const std::string& preset,
                             const std::string& config_file) {
  if (!preset.empty()) apply_preset(scenario, parse_preset(preset, kPresetKey));
  if (!config_file.empty()) {
    apply_settings(scenario, load_yaml_file(config_file), config_file, preset.empty());
  }
}

void ScenarioOptions::add_to(CLI::App& command, const std::vector<std::string>& only,
                             const Scenario& shown) {
  command_ = &command;
  command.add_option("--config", config_file_, "YAML file with any of the settings below")
      ->check(CLI::ExistingFile);
  for (const SettingSpec& spec : scenario_settings()) {
    if (!only.empty() && std::find(only.begin(), only.end(), spec.key) == only.end()) continue;
    registered_.push_back(spec.key);
    if (spec.is_switch) {
      command.add_flag("--" + spec.key, switches_[spec.key], spec.help);
      continue;
    }
    // The values are kept as text (the table parses them, so a flag and a
    // YAML key give the same message); the help shows what they are.
    const char* type = spec.kind == SettingKind::kNumber    ? "NUMBER"
                       : spec.kind == SettingKind::kInteger ? "INT"
                                                            : "TEXT";
    command.add_option("--" + spec.key, values_[spec.key], spec.help)
        ->type_name(type)
        ->default_str(default_text(spec, shown));
  }
}

bool ScenarioOptions::given(const std::string& key) const {
  return std::find(registered_.begin(), registered_.end(), key) != registered_.end() &&
         command_->count("--" + key) > 0;
}

Scenario ScenarioOptions::build(Scenario scenario) const {
  // The other flags override the preset and the file.
  apply_preset_and_config(scenario, given(kPresetKey) ? values_.at(kPresetKey) : "", config_file_);
  for (const SettingSpec& spec : scenario_settings()) {
    if (spec.key == kPresetKey || !given(spec.key)) continue;  // not given: keep default/config
    spec.apply(scenario,
               spec.is_switch ? (switches_.at(spec.key) ? "true" : "false") : values_.at(spec.key));
  }
  validate(scenario);
  return scenario;
}

}  // namespace mpcg::scenarios
