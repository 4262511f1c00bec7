#include "mpcg/guidance_service/progress.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "mpcg/common/input_error.hpp"
#include "mpcg/navigation/navigation_filter.hpp"

namespace mpcg::guidance_service {

namespace {

// Format 2 adds the law's state; a format 1 file (leg only) is still read.
constexpr const char* kFormat = "mpcg guidance_server progress 2";
constexpr const char* kFormatLegOnly = "mpcg guidance_server progress 1";

/// `value` at `key` of `v`, checked finite; InputError(field) naming it.
double finite_at(const nlohmann::json& v, const char* key, const std::string& field) {
  const double value = v.at(key).get<double>();
  if (!std::isfinite(value)) {
    throw InputError(field, std::string("\"") + key + "\" is not a finite number");
  }
  return value;
}

}  // namespace

std::string progress_text(const std::vector<VehicleProgress>& progress) {
  nlohmann::json vehicles = nlohmann::json::array();
  for (const VehicleProgress& p : progress) {
    nlohmann::json v{{"vehicle_id", p.vehicle_id}, {"mission_id", p.mission_id},
                     {"segment", p.segment},       {"complete", p.complete},
                     {"stamp", p.stamp},           {"d_int", p.d_int}};
    if (p.current) {
      const CurrentProgress& c = *p.current;
      v["current"] = {{"nu_x", c.nu_x},   {"nu_y", c.nu_y},     {"var_x", c.var_x},
                      {"var_y", c.var_y}, {"cov_xy", c.cov_xy}, {"samples", c.samples}};
    }
    vehicles.push_back(std::move(v));
  }
  return nlohmann::json{{"format", kFormat}, {"vehicles", vehicles}}.dump(2) + "\n";
}

std::vector<VehicleProgress> parse_progress(const std::string& text, const std::string& field) {
  std::vector<VehicleProgress> out;
  try {
    const nlohmann::json json = nlohmann::json::parse(text);
    const std::string format = json.value("format", "");
    if (format != kFormat && format != kFormatLegOnly) {
      throw InputError(field, std::string("not a guidance_server state file (no \"format\": \"") +
                                  kFormat + "\")");
    }
    for (const nlohmann::json& v : json.at("vehicles")) {
      VehicleProgress p;
      p.vehicle_id = v.at("vehicle_id").get<std::string>();
      p.mission_id = v.at("mission_id").get<std::uint32_t>();
      p.segment = v.at("segment").get<std::size_t>();
      p.complete = v.at("complete").get<bool>();
      if (format == kFormat) {
        p.stamp = finite_at(v, "stamp", field);
        p.d_int = finite_at(v, "d_int", field);
        if (v.contains("current")) {
          const nlohmann::json& c = v.at("current");
          p.current = CurrentProgress{finite_at(c, "nu_x", field),   finite_at(c, "nu_y", field),
                                      finite_at(c, "var_x", field),  finite_at(c, "var_y", field),
                                      finite_at(c, "cov_xy", field), c.at("samples").get<int>()};
          const CurrentProgress& k = *p.current;
          if (!navigation::is_covariance(
                  (Eigen::Matrix2d() << k.var_x, k.cov_xy, k.cov_xy, k.var_y).finished())) {
            throw InputError(field, "vehicle '" + p.vehicle_id +
                                        "': \"current\" var_x, var_y, cov_xy are not a "
                                        "covariance (positive definite)");
          }
        }
      }
      out.push_back(std::move(p));
    }
  } catch (const nlohmann::json::exception& error) {
    throw InputError(field, std::string("not a guidance_server state file: ") + error.what());
  }
  return out;
}

}  // namespace mpcg::guidance_service
