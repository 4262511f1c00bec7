#include "mpcg/navigation/nav_frame.hpp"

#include <cmath>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/common/parse.hpp"

namespace mpcg::navigation {
namespace {

// WGS84.
constexpr double kSemiMajorAxis = 6378137.0;                          // a, m
constexpr double kFlattening = 1.0 / 298.257223563;                   // f
constexpr double kEccentricity2 = kFlattening * (2.0 - kFlattening);  // e^2

struct Ecef {
  double x, y, z;
};

Ecef to_ecef(double lat_deg, double lon_deg, double alt_m) {
  const double lat = deg_to_rad(lat_deg);
  const double lon = deg_to_rad(lon_deg);
  // The prime vertical radius of curvature N(lat).
  const double n = kSemiMajorAxis / std::sqrt(1.0 - kEccentricity2 * std::sin(lat) * std::sin(lat));
  return {(n + alt_m) * std::cos(lat) * std::cos(lon), (n + alt_m) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kEccentricity2) + alt_m) * std::sin(lat)};
}

void check_latitude(const std::string& field, double lat_deg) {
  require_finite(field, lat_deg);
  if (std::abs(lat_deg) > 90.0) {
    throw InputError(field, "latitude must be in -90..90 deg, got " + std::to_string(lat_deg));
  }
}

void check_longitude(const std::string& field, double lon_deg) {
  require_finite(field, lon_deg);
  if (std::abs(lon_deg) > 180.0) {
    throw InputError(field, "longitude must be in -180..180 deg, got " + std::to_string(lon_deg));
  }
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

}  // namespace

PositionFrame parse_position_frame(const std::string& text, const std::string& field) {
  if (text == "enu") return PositionFrame::kEnu;
  if (text == "ned") return PositionFrame::kNed;
  if (text == "geodetic") return PositionFrame::kGeodetic;
  throw InputError(field, "expected enu, ned or geodetic, got '" + text + "'");
}

HeadingConvention parse_heading_convention(const std::string& text, const std::string& field) {
  if (text == "math") return HeadingConvention::kMath;
  if (text == "compass") return HeadingConvention::kCompass;
  throw InputError(field, "expected math or compass, got '" + text + "'");
}

GeodeticDatum parse_datum(const std::string& text, const std::string& field) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() < 2 || parts.size() > 3) {
    throw InputError(field, "expected LAT,LON[,ALT] (degrees, m), got '" + text + "'");
  }
  GeodeticDatum datum;
  datum.lat_deg = parse_number(field, parts[0]);
  datum.lon_deg = parse_number(field, parts[1]);
  if (parts.size() == 3) datum.alt_m = parse_number(field, parts[2]);
  check_latitude(field, datum.lat_deg);
  check_longitude(field, datum.lon_deg);
  require_finite(field, datum.alt_m);
  return datum;
}

NavFrameSettings parse_nav_frame_settings(const std::string& frame, const std::string& heading,
                                          const std::string& datum, const std::string& frame_field,
                                          const std::string& heading_field,
                                          const std::string& datum_field) {
  NavFrameSettings settings;
  settings.position = parse_position_frame(frame, frame_field);
  settings.heading = parse_heading_convention(heading, heading_field);
  if (!datum.empty()) {
    if (settings.position != PositionFrame::kGeodetic) {
      throw InputError(datum_field,
                       "is for geodetic positions only (" + frame_field + " geodetic)");
    }
    settings.datum = parse_datum(datum, datum_field);
  }
  if (settings.position == PositionFrame::kGeodetic && !settings.datum) {
    throw InputError(datum_field, "geodetic positions need the local frame's origin LAT,LON[,ALT]");
  }
  return settings;
}

Enu geodetic_to_enu(double lat_deg, double lon_deg, double alt_m, const GeodeticDatum& datum) {
  const Ecef point = to_ecef(lat_deg, lon_deg, alt_m);
  const Ecef origin = to_ecef(datum.lat_deg, datum.lon_deg, datum.alt_m);
  const double dx = point.x - origin.x;
  const double dy = point.y - origin.y;
  const double dz = point.z - origin.z;
  const double lat = deg_to_rad(datum.lat_deg);
  const double lon = deg_to_rad(datum.lon_deg);
  // The rotation from ECEF to the tangent plane's east, north and up.
  return {
      -std::sin(lon) * dx + std::cos(lon) * dy,
      -std::sin(lat) * std::cos(lon) * dx - std::sin(lat) * std::sin(lon) * dy + std::cos(lat) * dz,
      std::cos(lat) * std::cos(lon) * dx + std::cos(lat) * std::sin(lon) * dy + std::sin(lat) * dz};
}

double compass_to_math(double heading) {
  return wrap_to_pi(0.5 * kPi - heading);
}

NavFrame::NavFrame(NavFrameSettings settings) : settings_(settings) {
  if (settings_.position == PositionFrame::kGeodetic && !settings_.datum) {
    throw InputError("datum", "geodetic positions need the local frame's origin LAT,LON[,ALT]");
  }
}

bool NavFrame::identity() const {
  return settings_.position == PositionFrame::kEnu && settings_.heading == HeadingConvention::kMath;
}

LocalPose NavFrame::to_local(const NavPose& pose) const {
  LocalPose local{pose.x, pose.y, pose.psi, pose.r};
  switch (settings_.position) {
    case PositionFrame::kEnu:
      break;
    case PositionFrame::kNed:
      local.x = pose.y;
      local.y = pose.x;
      break;
    case PositionFrame::kGeodetic: {
      check_latitude("latitude", pose.x);
      check_longitude("longitude", pose.y);
      // On the datum's height: a surface vehicle, or an underwater one whose
      // depth travels separately.
      const Enu enu = geodetic_to_enu(pose.x, pose.y, settings_.datum->alt_m, *settings_.datum);
      local.x = enu.east;
      local.y = enu.north;
      break;
    }
  }
  if (settings_.heading == HeadingConvention::kCompass) {
    local.psi = compass_to_math(pose.psi);
    local.r = -pose.r;
  }
  return local;
}

double NavFrame::rate_from_local(double r) const {
  return settings_.heading == HeadingConvention::kCompass ? -r : r;
}

double NavFrame::heading_from_local(double psi) const {
  return settings_.heading == HeadingConvention::kCompass ? compass_to_math(psi) : psi;
}

}  // namespace mpcg::navigation
