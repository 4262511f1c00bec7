// A fault-injecting channel for a stream of messages: it drops, delays,
// duplicates and reorders what goes through it and steps the sender's clock
// (the stamps), all from one seeded random source, so a faulty run repeats
// exactly. No middleware: the in-process fault loop puts it between the
// simulated vehicle and GuidanceService, the fault_proxy process between two
// DDS domains.
//
// Time is the caller's clock in s (simulated or monotonic). Every message
// sent at `now` inside the fault window [start, stop) meets, independently:
// - drop: it is lost;
// - delay: with delay_probability it waits uniform [delay_min, delay_max];
// - duplicate: a second copy goes out, with its own delay;
// - reorder: with reorder_probability it is held back until 1..reorder_window
//   later messages (uniform) have overtaken it, or hold_timeout has passed.
// Clock jumps apply at their time whether or not the window is open: from
// then on every stamp carries the sum of the jumps so far (a stepped clock
// stays stepped).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mpcg/dds/messages.hpp"
#include "mpcg/navigation/random.hpp"

namespace mpcg::faults {

/// The sender's clock steps by `offset` s at `at` s on the channel's clock.
struct ClockJump {
  double at = 0.0;
  double offset = 0.0;
};

struct FaultSettings {
  double drop = 0.0;                 ///< probability a message is lost
  double duplicate = 0.0;            ///< probability a second copy is sent
  double delay_probability = 0.0;    ///< probability a message (copy) is delayed
  double delay_min = 0.0;            ///< s
  double delay_max = 0.0;            ///< s
  double reorder_probability = 0.0;  ///< probability a message is held back
  int reorder_window = 0;            ///< up to this many later messages overtake it
  double hold_timeout = 1.0;         ///< s a held message waits at most
  double start = 0.0;                ///< s, faults from here ...
  double stop = std::numeric_limits<double>::infinity();  ///< ... up to here
  std::vector<ClockJump> clock_jumps;
  std::uint64_t seed = 1;
};

/// Throws mpcg::InputError naming the bad field ("drop", "clock_jumps[1].at").
void validate(const FaultSettings& settings);

/// "T:OFFSET,T:OFFSET" (s), e.g. "20:+30,40:-15"; throws mpcg::InputError
/// naming `field` for anything else.
std::vector<ClockJump> parse_clock_jumps(const std::string& text,
                                         const std::string& field = "clock-jumps");

/// What the channel did, for the figures the tests print.
struct FaultCounts {
  std::uint64_t sent = 0;  ///< messages given to the channel
  std::uint64_t dropped = 0;
  std::uint64_t delayed = 0;       ///< copies that waited delay_min..delay_max
  std::uint64_t duplicated = 0;    ///< extra copies
  std::uint64_t held = 0;          ///< messages held back to be overtaken
  std::uint64_t delivered = 0;     ///< copies handed out
  std::uint64_t out_of_order = 0;  ///< deliveries older than one delivered before
  std::uint64_t clock_jumps = 0;   ///< jumps applied
  double max_delay = 0.0;          ///< s, longest time a delivered copy spent inside
  double clock_offset = 0.0;       ///< s, the sum of the jumps applied
};

std::string to_string(const FaultCounts& counts);

/// The random part: what happens to one message. Kept out of the template
/// so the draws are the same whatever the message type.
class FaultPlan {
 public:
  explicit FaultPlan(FaultSettings settings);

  struct Fate {
    bool drop = false;
    int copies = 1;
    double delay[2] = {0.0, 0.0};  ///< s, per copy
    int overtaken_by = 0;          ///< later messages that pass it (0: not held)
    double stamp_offset = 0.0;     ///< s, added to the stamp
  };

  /// The fate of the message sent at `now` (also counts it).
  Fate decide(double now);
  bool active(double now) const { return now >= settings_.start && now < settings_.stop; }
  const FaultSettings& settings() const { return settings_; }
  FaultCounts& counts() { return counts_; }
  const FaultCounts& counts() const { return counts_; }

 private:
  double offset_at(double now);
  double draw_delay();

  FaultSettings settings_;
  navigation::Random random_;
  std::size_t jumps_applied_ = 0;
  FaultCounts counts_;
};

/// Shifts the stamp of a message by `offset` s (the sender's clock jumped).
void shift_stamp(msg::NavState& message, double offset);
void shift_stamp(msg::YawRateReference& message, double offset);

template <class Message>
class FaultChannel {
 public:
  explicit FaultChannel(FaultSettings settings) : plan_(std::move(settings)) {}

  /// A message the sender writes at `now`.
  void send(Message message, double now) {
    const FaultPlan::Fate fate = plan_.decide(now);
    if (fate.drop) return;
    if (fate.stamp_offset != 0.0) shift_stamp(message, fate.stamp_offset);
    for (int copy = 0; copy < fate.copies; ++copy) {
      Entry entry{message, now, now + fate.delay[copy], index_, copy == 0 ? fate.overtaken_by : 0};
      in_flight_.push_back(std::move(entry));
    }
    ++index_;
  }

  /// The copies due at `now`, in the order they arrive.
  std::vector<Message> receive(double now) {
    std::vector<Message> out;
    for (;;) {
      const auto next = next_due(now);
      if (next == in_flight_.end()) break;
      deliver(next, now, out);
    }
    return out;
  }

  /// Copies still inside (delayed or held).
  std::size_t in_flight() const { return in_flight_.size(); }
  const FaultCounts& counts() const { return plan_.counts(); }
  const FaultSettings& settings() const { return plan_.settings(); }

 private:
  struct Entry {
    Message message;
    double sent;
    double due;
    std::uint64_t index;  // order of sending
    int held;             // later messages still to overtake it
  };
  using Iterator = typename std::vector<Entry>::iterator;

  bool ready(const Entry& e, double now) const {
    if (e.due > now) return false;
    return e.held == 0 || now >= e.sent + plan_.settings().hold_timeout;
  }

  // The earliest ready copy (ties: the order of sending).
  Iterator next_due(double now) {
    Iterator best = in_flight_.end();
    for (Iterator it = in_flight_.begin(); it != in_flight_.end(); ++it) {
      if (!ready(*it, now)) continue;
      if (best == in_flight_.end() || it->due < best->due ||
          (it->due == best->due && it->index < best->index)) {
        best = it;
      }
    }
    return best;
  }

  void deliver(Iterator it, double now, std::vector<Message>& out) {
    FaultCounts& counts = plan_.counts();
    const std::uint64_t index = it->index;
    counts.max_delay = std::max(counts.max_delay, now - it->sent);
    if (any_delivered_ && index < newest_delivered_) ++counts.out_of_order;
    newest_delivered_ = any_delivered_ ? std::max(newest_delivered_, index) : index;
    any_delivered_ = true;
    ++counts.delivered;
    out.push_back(std::move(it->message));
    in_flight_.erase(it);
    // A message overtaking held ones brings each one step nearer release.
    for (Entry& e : in_flight_) {
      if (e.held > 0 && e.index < index) --e.held;
    }
  }

  FaultPlan plan_;
  std::vector<Entry> in_flight_;
  std::uint64_t index_ = 0;
  std::uint64_t newest_delivered_ = 0;
  bool any_delivered_ = false;
};

}  // namespace mpcg::faults
