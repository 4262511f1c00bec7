// Position fixes as a real vehicle gets them: GPS on the surface, USBL under
// water (docs/scenarios.md, section V), or ideal (the true position
// every sample).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "mpcg/navigation/random.hpp"

namespace mpcg::navigation {

enum class SensorKind { kIdeal, kGps, kUsbl };

const char* to_string(SensorKind kind);
/// "ideal" | "gps" | "usbl"; throws mpcg::InputError naming `field` otherwise.
SensorKind parse_sensor(const std::string& text, const std::string& field = "navigation");

/// Noise model of one position sensor. A fix is the true position plus
/// N(0, sigma^2) on each axis; with probability `outlier_fraction` it is
/// displaced instead by a distance uniform in [outlier_min, outlier_max] in a
/// uniformly random direction (USBL multipath, acoustic returns off the
/// surface or the bottom).
struct SensorModel {
  double sigma = 0.0;             ///< m, per axis
  double period = 0.0;            ///< s between fixes; 0: every sample
  double outlier_fraction = 0.0;  ///< of all fixes
  double outlier_min = 0.0;       ///< m
  double outlier_max = 0.0;       ///< m
};

/// The spec's models: GPS sigma 0.3 m at 1 Hz; USBL sigma 0.1 m, one fix per
/// 2 s, 2 % outliers of 3-10 m; ideal: exact, every sample.
SensorModel sensor_model(SensorKind kind);

/// Throws mpcg::InputError naming the field ("sensor.sigma", ...).
void validate(const SensorModel& model);

struct Fix {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  bool outlier = false;  ///< ground truth, for tests and logs; a filter must not read it
};

/// Emits a fix when a period has elapsed since the last one (the first at
/// the first call). Deterministic for a given seed.
class PositionSensor {
 public:
  PositionSensor(SensorModel model, std::uint64_t seed);

  /// The fix available at time t for the true position (x, y), if any.
  std::optional<Fix> sample(double t, double x, double y);
  const SensorModel& model() const { return model_; }

 private:
  SensorModel model_;
  Random random_;
  std::optional<double> next_fix_t_;
};

}  // namespace mpcg::navigation
