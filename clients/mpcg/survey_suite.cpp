#include "survey_suite.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance/guidance_settings.hpp"

namespace mpcg::cli {

namespace {

struct Variant {
  std::string label;
  YAML::Node settings;
};

struct Axis {
  std::string name;
  std::vector<Variant> variants;
};

std::string scalar(const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(field, "expected a single value");
  return node.Scalar();
}

// Labels name directories and table rows: keep them to plain characters.
void check_label(const std::string& label, const std::string& field) {
  const bool plain = !label.empty() && std::all_of(label.begin(), label.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || std::strchr(".-+", c) != nullptr;
  });
  if (!plain) throw InputError(field, "use letters, digits, '.', '-' or '+', got '" + label + "'");
}

std::vector<std::string> read_schemes(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) {
    throw InputError("schemes", "expected a list of guidance laws");
  }
  std::vector<std::string> schemes;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string field = "schemes[" + std::to_string(i) + "]";
    schemes.push_back(scalar(node[i], field));
    guidance::parse_law(schemes.back(), field);  // refuse an unknown law now
  }
  return schemes;
}

Axis read_axis(const std::string& name, const YAML::Node& node) {
  const std::string field = "axes." + name;
  check_label(name, field);
  if (!node.IsMap() || node.size() == 0) {
    throw InputError(field, "expected a mapping of variants (label: {settings})");
  }
  Axis axis{name, {}};
  for (const auto& entry : node) {
    const std::string label = scalar(entry.first, field);
    check_label(label, field + "." + label);
    if (!entry.second.IsMap()) throw InputError(field + "." + label, "expected a mapping");
    axis.variants.push_back({label, entry.second});
  }
  return axis;
}

std::vector<Axis> read_axes(const YAML::Node& node) {
  if (!node.IsMap()) throw InputError("axes", "expected a mapping of axes");
  std::vector<Axis> axes;
  for (const auto& entry : node) {
    axes.push_back(read_axis(scalar(entry.first, "axes"), entry.second));
  }
  return axes;
}

// Settings of the suite's part `where` ("base", "axes.current.c0"): a bad
// one is named with its place, e.g. "axes.current.c0.current-x".
void apply_part(scenarios::Scenario& scenario, const YAML::Node& settings, const std::string& where,
                const std::string& source) {
  try {
    scenarios::apply_yaml_node(scenario, settings, source + ": " + where);
  } catch (const InputError& error) {
    throw InputError(where + "." + error.field(), error.reason());
  }
}

// Scenario `index` of the cross product, the last axis varying fastest.
SuiteScenario expand(const std::vector<Axis>& axes, const YAML::Node& base, std::size_t index,
                     const std::string& source, const scenarios::ScenarioOptions& overrides) {
  std::vector<const Variant*> picks(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    picks[a] = &axes[a].variants[index % axes[a].variants.size()];
    index /= axes[a].variants.size();
  }
  SuiteScenario out;
  out.scenario = scenarios::preset_scenario();  // what `mpcg simulate` starts from
  apply_part(out.scenario, base, "base", source);
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const std::string where = "axes." + axes[a].name + "." + picks[a]->label;
    apply_part(out.scenario, picks[a]->settings, where, source);
    out.labels.emplace_back(axes[a].name, picks[a]->label);
    out.name += (a ? "_" : "") + picks[a]->label;
  }
  if (axes.empty()) out.name = "base";
  try {
    out.scenario = overrides.build(out.scenario);
  } catch (const InputError& error) {
    // The whole scenario is checked here: say which one.
    throw InputError(error.field(), error.reason() + " (suite scenario '" + out.name + "')");
  }
  return out;
}

YAML::Node load(const std::filesystem::path& file) {
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::Exception& error) {
    throw InputError("suite", file.string() + ": " + error.what());
  }
}

}  // namespace

Suite load_suite(const std::filesystem::path& file, const scenarios::ScenarioOptions& overrides) {
  const YAML::Node root = load(file);
  if (!root.IsMap()) throw InputError("suite", file.string() + ": expected a mapping");
  Suite suite;
  YAML::Node base;
  std::vector<Axis> axes;
  for (const auto& entry : root) {
    const std::string key = scalar(entry.first, "suite");
    if (key == "description") {
      suite.description = scalar(entry.second, key);
    } else if (key == "schemes") {
      suite.schemes = read_schemes(entry.second);
    } else if (key == "base") {
      base = entry.second;
    } else if (key == "axes") {
      axes = read_axes(entry.second);
    } else {
      throw InputError(key, "unknown suite key '" + key + "' in " + file.string() +
                                " (expected description, schemes, base, axes)");
    }
  }
  std::size_t count = 1;
  for (const Axis& axis : axes) {
    suite.axes.push_back(axis.name);
    count *= axis.variants.size();
  }
  for (std::size_t i = 0; i < count; ++i) {
    suite.scenarios.push_back(expand(axes, base, i, file.string(), overrides));
  }
  return suite;
}

}  // namespace mpcg::cli
