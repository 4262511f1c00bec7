// The plausibility gate on reported positions: a position further from the
// last accepted one than the vehicle can have moved is refused, so one bad
// NavState (a glitch, a spoof, a navigation filter's divergence) cannot skip
// a leg or complete a mission. A move the source keeps reporting, sample
// after consistent sample, is real (a navigation reset, a filter's
// correction): the gate accepts it after a few samples.
#pragma once

#include <optional>

namespace mpcg::navigation {

struct PositionGateSettings {
  /// m/s over ground the vehicle cannot exceed: its surge plus the current,
  /// with margin.
  double max_speed = 5.0;
  /// m of noise, and of a filter's correction, allowed on top of that.
  double tolerance = 10.0;
  /// Consecutive refused samples, each plausible from the one before, that
  /// make the new place a real move.
  int confirm_samples = 8;
};

/// Throws mpcg::InputError naming `field_prefix` + ".max_speed" etc. for
/// settings out of their range (max_speed in (0, 100], tolerance in
/// [0, 10000], confirm_samples in [1, 1000]).
void validate(const PositionGateSettings& settings, const char* field_prefix);

class PositionGate {
 public:
  enum class Verdict {
    kAccepted,  ///< within reach of the last accepted position
    kRefused,   ///< beyond reach: not to be acted on
    kMoved,     ///< beyond reach, but confirmed by consecutive samples: a real move
  };

  explicit PositionGate(PositionGateSettings settings = {});

  /// Judges the position (x, y) in m, `dt` s after the sample judged
  /// before it (accepted or not; negative counts as 0).
  Verdict judge(double x, double y, double dt);
  /// Forgets every position: the next one is accepted (a new source).
  void reset();

  /// The distance of the last judged position from the last accepted one
  /// and how far the vehicle could have gone (m), for messages.
  double last_distance() const { return last_distance_; }
  double last_reach() const { return last_reach_; }

 private:
  struct Fix {
    double x = 0.0, y = 0.0;
  };
  double reach(double elapsed) const;

  PositionGateSettings settings_;
  std::optional<Fix> accepted_;
  double since_accepted_ = 0.0;   // s since accepted_ was judged
  std::optional<Fix> candidate_;  // the newest refused one, judged dt ago
  int candidate_samples_ = 0;
  double last_distance_ = 0.0;
  double last_reach_ = 0.0;
};

}  // namespace mpcg::navigation
