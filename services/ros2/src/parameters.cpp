#include "mpcg/ros2/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario_config.hpp"

namespace mpcg::ros2 {

namespace {

YAML::Node load(const std::filesystem::path& file) {
  try {
    YAML::Node root = YAML::LoadFile(file.string());
    if (!root.IsMap()) {
      throw InputError("params-file", file.string() + " is not a mapping of node names");
    }
    return root;
  } catch (const YAML::Exception& error) {
    throw InputError("params-file", "cannot read " + file.string() + ": " + error.what());
  }
}

void apply_block(scenarios::Scenario& scenario, const YAML::Node& root,
                 const std::filesystem::path& file, const std::string& name) {
  const YAML::Node block = root[name];
  if (!block) return;
  const std::string source = file.string() + ": " + name;
  if (!block.IsMap() || !block["ros__parameters"]) {
    throw InputError(source, "has no ros__parameters mapping");
  }
  const YAML::Node parameters = block["ros__parameters"];
  if (!parameters.IsMap()) throw InputError(source + ".ros__parameters", "is not a mapping");
  // What every ROS 2 node takes, and that means nothing to the guidance.
  YAML::Node settings(YAML::NodeType::Map);
  for (const auto& entry : parameters) {
    const std::string key = entry.first.as<std::string>();
    if (key != "use_sim_time" && key != "qos_overrides") settings[key] = entry.second;
  }
  scenarios::apply_yaml_node(scenario, settings, source + ".ros__parameters");
}

}  // namespace

void apply_parameters_file(scenarios::Scenario& scenario, const std::filesystem::path& file,
                           const std::string& node, const std::string& ns) {
  const YAML::Node root = load(file);
  apply_block(scenario, root, file, "/**");
  apply_block(scenario, root, file, node);
  apply_block(scenario, root, file, "/" + node);
  if (!ns.empty()) apply_block(scenario, root, file, "/" + ns + "/" + node);
}

}  // namespace mpcg::ros2
