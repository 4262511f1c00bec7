#include "mpcg/navigation/position_sensor.hpp"

#include <cmath>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::navigation {

namespace {
// Fix times are compared with this slack, so that a 2 s period hit by a
// 0.125 s sample clock does not slip a sample through rounding.
constexpr double kTimeSlack = 1e-9;
}  // namespace

const char* to_string(SensorKind kind) {
  switch (kind) {
    case SensorKind::kGps:
      return "gps";
    case SensorKind::kUsbl:
      return "usbl";
    case SensorKind::kIdeal:
      break;
  }
  return "ideal";
}

SensorKind parse_sensor(const std::string& text, const std::string& field) {
  if (text == "ideal") return SensorKind::kIdeal;
  if (text == "gps") return SensorKind::kGps;
  if (text == "usbl") return SensorKind::kUsbl;
  throw InputError(field, "must be 'ideal', 'gps' or 'usbl', got '" + text + "'");
}

SensorModel sensor_model(SensorKind kind) {
  switch (kind) {
    case SensorKind::kGps:
      return {0.3, 1.0, 0.0, 0.0, 0.0};
    case SensorKind::kUsbl:
      return {0.1, 2.0, 0.02, 3.0, 10.0};
    case SensorKind::kIdeal:
      break;
  }
  return {};
}

void validate(const SensorModel& m) {
  require_non_negative("sensor.sigma", m.sigma);
  require_non_negative("sensor.period", m.period);
  require_non_negative("sensor.outlier_fraction", m.outlier_fraction);
  if (m.outlier_fraction > 1.0) throw InputError("sensor.outlier_fraction", "must be <= 1");
  require_non_negative("sensor.outlier_min", m.outlier_min);
  require_non_negative("sensor.outlier_max", m.outlier_max);
  if (m.outlier_max < m.outlier_min)
    throw InputError("sensor.outlier_max", "must be >= sensor.outlier_min");
}

PositionSensor::PositionSensor(SensorModel model, std::uint64_t seed)
    : model_(model), random_(seed) {
  validate(model_);
}

std::optional<Fix> PositionSensor::sample(double t, double x, double y) {
  require_finite("sensor.t", t);
  if (!next_fix_t_) next_fix_t_ = t;
  if (t + kTimeSlack < *next_fix_t_) return std::nullopt;
  // The schedule advances by whole periods (no drift from the sample clock).
  *next_fix_t_ = model_.period > 0.0 ? *next_fix_t_ + model_.period : t;

  Fix fix{t, x, y, false};
  // Draw in a fixed order whatever the outcome, so one fix's kind does not
  // shift the random stream of the next.
  const double pick = random_.uniform();
  const double distance = random_.uniform(model_.outlier_min, model_.outlier_max);
  const double direction = random_.uniform(0.0, 2.0 * kPi);
  const double nx = random_.normal(), ny = random_.normal();
  if (pick < model_.outlier_fraction) {
    fix.outlier = true;
    fix.x += distance * std::cos(direction);
    fix.y += distance * std::sin(direction);
  } else {
    fix.x += model_.sigma * nx;
    fix.y += model_.sigma * ny;
  }
  return fix;
}

}  // namespace mpcg::navigation
