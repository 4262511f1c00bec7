#include "mpcg/guidance_service/progress.hpp"

#include <nlohmann/json.hpp>

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance_service {

namespace {
constexpr const char* kFormat = "mpcg guidance_server progress 1";
}  // namespace

std::string progress_text(const std::vector<VehicleProgress>& progress) {
  nlohmann::json vehicles = nlohmann::json::array();
  for (const VehicleProgress& p : progress) {
    vehicles.push_back({{"vehicle_id", p.vehicle_id},
                        {"mission_id", p.mission_id},
                        {"segment", p.segment},
                        {"complete", p.complete}});
  }
  return nlohmann::json{{"format", kFormat}, {"vehicles", vehicles}}.dump(2) + "\n";
}

std::vector<VehicleProgress> parse_progress(const std::string& text, const std::string& field) {
  std::vector<VehicleProgress> out;
  try {
    const nlohmann::json json = nlohmann::json::parse(text);
    if (json.value("format", "") != kFormat) {
      throw InputError(field, std::string("not a guidance_server state file (no \"format\": \"") +
                                  kFormat + "\")");
    }
    for (const nlohmann::json& v : json.at("vehicles")) {
      VehicleProgress p;
      p.vehicle_id = v.at("vehicle_id").get<std::string>();
      p.mission_id = v.at("mission_id").get<std::uint32_t>();
      p.segment = v.at("segment").get<std::size_t>();
      p.complete = v.at("complete").get<bool>();
      out.push_back(std::move(p));
    }
  } catch (const nlohmann::json::exception& error) {
    throw InputError(field, std::string("not a guidance_server state file: ") + error.what());
  }
  return out;
}

}  // namespace mpcg::guidance_service
