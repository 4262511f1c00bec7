// Navigation frames against points computed by hand: small geodetic offsets
// by the WGS84 radii of curvature (a different formula from the ECEF path
// the component takes), NED and compass by their definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/navigation/nav_frame.hpp"

namespace {

using namespace mpcg;
using namespace mpcg::navigation;

constexpr double kA = 6378137.0;            // WGS84 semi-major axis, m
constexpr double kF = 1.0 / 298.257223563;  // flattening
constexpr double kE2 = kF * (2.0 - kF);     // first eccentricity squared

/// Meridional radius M = a (1 - e^2) / (1 - e^2 sin^2 lat)^(3/2): metres
/// north per radian of latitude.
double meridional_radius(double lat_deg) {
  const double s = std::sin(deg_to_rad(lat_deg));
  return kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s * s, 1.5);
}
/// Prime vertical radius N = a / sqrt(1 - e^2 sin^2 lat); N cos(lat) metres
/// east per radian of longitude.
double prime_vertical_radius(double lat_deg) {
  const double s = std::sin(deg_to_rad(lat_deg));
  return kA / std::sqrt(1.0 - kE2 * s * s);
}

TEST(NavFrame, APointAThousandthOfADegreeNorthAtLatitude45IsAbout111MetresNorth) {
  const GeodeticDatum datum{45.0, 13.0, 0.0};
  const Enu enu = geodetic_to_enu(45.001, 13.0, 0.0, datum);
  // M(45.0005 deg) * 0.001 deg in rad: the arc, which differs from the
  // chord by ~1e-9 m here.
  const double expected = meridional_radius(45.0005) * deg_to_rad(0.001);
  EXPECT_NEAR(expected, 111.13, 0.01);  // the number the formula gives
  EXPECT_NEAR(enu.north, expected, 1e-4);
  EXPECT_NEAR(enu.east, 0.0, 1e-9);
}

TEST(NavFrame, APointAThousandthOfADegreeEastAtLatitude45IsAbout79MetresEast) {
  const GeodeticDatum datum{45.0, 13.0, 0.0};
  const Enu enu = geodetic_to_enu(45.0, 13.001, 0.0, datum);
  const double expected =
      prime_vertical_radius(45.0) * std::cos(deg_to_rad(45.0)) * deg_to_rad(0.001);
  EXPECT_NEAR(expected, 78.85, 0.01);
  EXPECT_NEAR(enu.east, expected, 1e-4);
  // The parallel curves away from the tangent plane: north by
  // east^2 tan(lat) / (2 N), half a millimetre.
  EXPECT_NEAR(enu.north, expected * expected / (2.0 * prime_vertical_radius(45.0)), 1e-5);
}

TEST(NavFrame, SouthAndWestAreNegativeAndTheDatumIsTheOrigin) {
  const GeodeticDatum datum{-33.9, 151.2, 20.0};
  const Enu origin = geodetic_to_enu(-33.9, 151.2, 20.0, datum);
  EXPECT_NEAR(origin.east, 0.0, 1e-9);
  EXPECT_NEAR(origin.north, 0.0, 1e-9);
  EXPECT_NEAR(origin.up, 0.0, 1e-9);
  const Enu south_west = geodetic_to_enu(-33.901, 151.199, 20.0, datum);
  EXPECT_NEAR(south_west.north, -meridional_radius(-33.9005) * deg_to_rad(0.001), 5e-3);
  EXPECT_NEAR(south_west.east,
              -prime_vertical_radius(-33.9) * std::cos(deg_to_rad(-33.9)) * deg_to_rad(0.001),
              2e-3);
}

TEST(NavFrame, CompassHeadingsAreClockwiseFromNorth) {
  EXPECT_NEAR(compass_to_math(0.0), kPi / 2, 1e-12);               // north
  EXPECT_NEAR(compass_to_math(kPi / 2), 0.0, 1e-12);               // east
  EXPECT_NEAR(compass_to_math(kPi), -kPi / 2, 1e-12);              // south
  EXPECT_NEAR(std::cos(compass_to_math(1.5 * kPi)), -1.0, 1e-12);  // west
  EXPECT_NEAR(compass_to_math(deg_to_rad(30.0)), deg_to_rad(60.0), 1e-12);
  EXPECT_NEAR(compass_to_math(compass_to_math(0.3)), 0.3, 1e-12);  // its own inverse
}

TEST(NavFrame, NedWithCompassHeadingsBecomesEnuAndTheReferenceGoesBack) {
  const NavFrame frame(parse_nav_frame_settings("ned", "compass", ""));
  EXPECT_FALSE(frame.identity());
  // 10 m north, 3 m east, heading north-east (45 deg clockwise from north),
  // turning clockwise at 0.1 rad/s.
  const LocalPose local = frame.to_local({10.0, 3.0, deg_to_rad(45.0), 0.1});
  EXPECT_DOUBLE_EQ(local.x, 3.0);
  EXPECT_DOUBLE_EQ(local.y, 10.0);
  EXPECT_NEAR(local.psi, deg_to_rad(45.0), 1e-12);
  EXPECT_DOUBLE_EQ(local.r, -0.1);  // counter-clockwise positive
  EXPECT_DOUBLE_EQ(frame.rate_from_local(-0.05), 0.05);
  EXPECT_NEAR(frame.heading_from_local(0.0), kPi / 2, 1e-12);  // east is 90 deg compass
}

TEST(NavFrame, GeodeticPositionsAboutTheDatum) {
  const NavFrame frame(parse_nav_frame_settings("geodetic", "math", "45,13,0"));
  const LocalPose local = frame.to_local({45.001, 13.0, 0.2, 0.01});
  EXPECT_NEAR(local.y, meridional_radius(45.0005) * deg_to_rad(0.001), 1e-4);
  EXPECT_NEAR(local.x, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(local.psi, 0.2);
  EXPECT_DOUBLE_EQ(local.r, 0.01);
  EXPECT_TRUE(NavFrame().identity());
}

std::string refusal(const std::string& frame, const std::string& heading,
                    const std::string& datum) {
  try {
    parse_nav_frame_settings(frame, heading, datum);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(NavFrame, BadSettingsAreRefusedNamingTheSetting) {
  EXPECT_EQ(refusal("xyz", "math", ""), "nav-frame: expected enu, ned or geodetic, got 'xyz'");
  EXPECT_EQ(refusal("enu", "north", ""), "heading: expected math or compass, got 'north'");
  EXPECT_EQ(refusal("geodetic", "math", ""),
            "datum: geodetic positions need the local frame's origin LAT,LON[,ALT]");
  EXPECT_EQ(refusal("enu", "math", "45,13"),
            "datum: is for geodetic positions only (nav-frame geodetic)");
  EXPECT_NE(refusal("geodetic", "math", "95,13").find("datum: latitude must be in -90..90"),
            std::string::npos);
  EXPECT_NE(refusal("geodetic", "math", "45,190").find("datum: longitude must be in -180..180"),
            std::string::npos);
  EXPECT_NE(refusal("geodetic", "math", "45").find("datum: expected LAT,LON[,ALT]"),
            std::string::npos);
  EXPECT_NE(refusal("geodetic", "math", "45,abc").find("datum"), std::string::npos);
}

TEST(NavFrame, AGeodeticPositionOutOfRangeIsRefusedNamingLatitudeOrLongitude) {
  const NavFrame frame(parse_nav_frame_settings("geodetic", "compass", "45,13"));
  try {
    frame.to_local({91.0, 13.0, 0.0, 0.0});
    FAIL() << "latitude 91 accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "latitude");
  }
  try {
    frame.to_local({45.0, std::nan(""), 0.0, 0.0});
    FAIL() << "longitude NaN accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "longitude");
  }
}

}  // namespace
