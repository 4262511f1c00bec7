// Navigation frames: what a vehicle's navigation reports, turned into the
// local frame every mpcg component works in (x east, y north, heading
// counter-clockwise from east, yaw rate counter-clockwise positive: ENU).
//
//   NavFrame frame(parse_nav_frame_settings("geodetic", "compass", "45,13.5"));
//   LocalPose local = frame.to_local({lat_deg, lon_deg, compass_heading, rate_cw});
//   double r_for_vehicle = frame.rate_from_local(r_ref);
//
// Positions: ENU (as is), NED (x north, y east) or geodetic (latitude and
// longitude in degrees, WGS84) about a datum, converted exactly through
// Earth-centred Earth-fixed coordinates (no tangent-plane approximation).
// Headings: math (counter-clockwise from east) or compass (clockwise from
// north, yaw rate clockwise positive, as NED's yaw). Plain component: no
// messages, no I/O (docs/navigation.md, "Navigation frames").
#pragma once

#include <optional>
#include <string>

namespace mpcg::navigation {

enum class PositionFrame {
  kEnu,       ///< x east, y north, m (the local frame itself)
  kNed,       ///< x north, y east, m
  kGeodetic,  ///< x latitude, y longitude, degrees (WGS84), about a datum
};
enum class HeadingConvention {
  kMath,     ///< rad counter-clockwise from east; yaw rate counter-clockwise positive
  kCompass,  ///< rad clockwise from north; yaw rate clockwise positive
};

/// The origin of the local frame for geodetic positions.
struct GeodeticDatum {
  double lat_deg = 0.0;  ///< -90..90
  double lon_deg = 0.0;  ///< -180..180
  double alt_m = 0.0;    ///< above the WGS84 ellipsoid
};

struct NavFrameSettings {
  PositionFrame position = PositionFrame::kEnu;
  HeadingConvention heading = HeadingConvention::kMath;
  std::optional<GeodeticDatum> datum;  ///< required by kGeodetic
};

/// "enu" | "ned" | "geodetic"; InputError(field) otherwise.
PositionFrame parse_position_frame(const std::string& text, const std::string& field);
/// "math" | "compass"; InputError(field) otherwise.
HeadingConvention parse_heading_convention(const std::string& text, const std::string& field);
/// "LAT,LON[,ALT]" in degrees and metres; InputError(field) for a bad or
/// out-of-range value.
GeodeticDatum parse_datum(const std::string& text, const std::string& field);
/// The three settings together; `datum` may be empty unless the frame is
/// geodetic, and is refused with another frame (it would mean nothing).
NavFrameSettings parse_nav_frame_settings(const std::string& frame, const std::string& heading,
                                          const std::string& datum,
                                          const std::string& frame_field = "nav-frame",
                                          const std::string& heading_field = "heading",
                                          const std::string& datum_field = "datum");

/// A point in the local ENU frame of a datum, m.
struct Enu {
  double east = 0.0;
  double north = 0.0;
  double up = 0.0;
};
/// WGS84 geodetic (degrees, m) to the ENU frame tangent at `datum`, through
/// ECEF: exact for any distance.
Enu geodetic_to_enu(double lat_deg, double lon_deg, double alt_m, const GeodeticDatum& datum);

/// Compass heading (clockwise from north) to math heading (counter-clockwise
/// from east), wrapped to [-pi, pi); the map is its own inverse.
double compass_to_math(double heading);

/// What a navigation reports, in its frame and convention.
struct NavPose {
  double x = 0.0;    ///< east, north or latitude (deg)
  double y = 0.0;    ///< north, east or longitude (deg)
  double psi = 0.0;  ///< heading, rad
  double r = 0.0;    ///< yaw rate, rad/s
};
/// The same in the local ENU frame with math heading.
struct LocalPose {
  double x = 0.0;  ///< east, m
  double y = 0.0;  ///< north, m
  double psi = 0.0;
  double r = 0.0;
};

class NavFrame {
 public:
  NavFrame() = default;
  /// InputError("datum") if geodetic positions come without a datum.
  explicit NavFrame(NavFrameSettings settings);

  /// True when nothing is converted (ENU positions, math headings).
  bool identity() const;
  /// InputError naming "latitude" or "longitude" for a geodetic position
  /// out of range.
  LocalPose to_local(const NavPose& pose) const;
  /// A yaw rate (e.g. a reference) back in the navigation's convention.
  double rate_from_local(double r) const;
  /// A heading (e.g. a reference) back in the navigation's convention.
  double heading_from_local(double psi) const;
  const NavFrameSettings& settings() const { return settings_; }

 private:
  NavFrameSettings settings_;
};

}  // namespace mpcg::navigation
