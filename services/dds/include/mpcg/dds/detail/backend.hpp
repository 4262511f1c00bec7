// Internal: the type-erased interface each vendor implements. Not for use
// outside services/dds; the typed Writer<T> and Reader<T> wrap it.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "mpcg/common/input_error.hpp"
#include "mpcg/dds/status.hpp"
#include "mpcg/dds/validate.hpp"

namespace mpcg::dds::detail {

/// A participant's event handler and totals, shared with its readers and
/// writers (which report to it from the middleware's threads).
class EventSink {
 public:
  /// Replaces the handler (empty: none). It runs on a middleware thread:
  /// keep it short; what it throws is swallowed.
  void set_handler(DdsEventHandler handler);
  /// Counts `event` and hands it to the handler.
  void emit(const DdsEvent& event);
  DdsEventTotals totals() const;

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const DdsEventHandler> handler_;
  DdsEventTotals totals_;
};

/// What readers and writers share: the topic, the sink, the last
/// incompatible policy.
class EntityEvents {
 public:
  EntityEvents(std::string topic, std::shared_ptr<EventSink> sink)
      : topic_(std::move(topic)), sink_(std::move(sink)) {}
  const std::string& topic() const { return topic_; }
  /// Records and reports an incompatible-QoS event (`total` on this entity).
  void incompatible_qos(DdsEvent::Kind kind, const std::string& policy, std::uint64_t total);
  void report(DdsEvent event);
  std::string last_incompatible_policy() const;

 private:
  std::string topic_;
  std::shared_ptr<EventSink> sink_;
  mutable std::mutex mutex_;
  std::string last_policy_;
};

class WriterBackend {
 public:
  WriterBackend(std::string topic, std::shared_ptr<EventSink> sink)
      : entity_(std::move(topic), std::move(sink)) {}
  virtual ~WriterBackend() = default;
  /// `sample` points at the writer's plain message type, bounds checked.
  virtual void write(const void* sample) = 0;
  virtual void dispose(const void* sample) = 0;
  virtual void unregister(const void* sample) = 0;
  /// Whether every matched reliable reader has acknowledged every sample
  /// written so far (true with no reader); does not block.
  virtual bool acknowledged() const = 0;
  /// The middleware's counters and the ones kept here.
  WriterStatus status() const;
  const std::string& topic() const { return entity_.topic(); }

 protected:
  /// The middleware's own counters (matching, deadline, liveliness, QoS).
  virtual WriterStatus middleware_status() const = 0;
  /// Called by the vendor after each successful write.
  void count_written() { written_.fetch_add(1, std::memory_order_relaxed); }
  /// Called by the vendor's listener: a reader requests more than this
  /// writer offers (`policy`: qos_policy_name), `total` so far.
  void offered_incompatible_qos(const std::string& policy, std::uint64_t total) {
    entity_.incompatible_qos(DdsEvent::Kind::kOfferedIncompatibleQos, policy, total);
  }
  /// Called by the vendor's listener: this writer missed its lease.
  void liveliness_lost(std::uint64_t total);

 private:
  EntityEvents entity_;
  std::atomic<std::uint64_t> written_{0};
};

class ReaderBackend {
 public:
  ReaderBackend(std::string topic, std::shared_ptr<EventSink> sink)
      : entity_(std::move(topic), std::move(sink)) {}
  virtual ~ReaderBackend() = default;
  /// Appends the valid samples to `out`, a std::vector<Sample<T>>* of the
  /// reader's plain type; removes them from the reader if `take`.
  virtual void fetch(void* out, bool take) = 0;
  /// True if the reader holds a sample that was neither read nor taken.
  virtual bool has_unread() = 0;
  /// The middleware's counters and the ones kept here.
  ReaderStatus status() const;
  const std::string& topic() const { return entity_.topic(); }

  bool wait_for_data(std::chrono::nanoseconds timeout);
  void set_on_data(std::function<void()> callback);

 protected:
  /// The middleware's own counters (matching, deadline, lost, rejected, QoS).
  virtual ReaderStatus middleware_status() const = 0;
  /// Called by the vendor's listener thread when data arrives.
  void notify_data();
  /// Called by the vendor's listener thread when writers' liveliness changes.
  void liveliness_changed(std::uint32_t alive, std::int32_t not_alive_change);
  /// Called by the vendor's listener: a writer offers less than this reader
  /// requests (`policy`: qos_policy_name), `total` so far.
  void requested_incompatible_qos(const std::string& policy, std::uint64_t total) {
    entity_.incompatible_qos(DdsEvent::Kind::kRequestedIncompatibleQos, policy, total);
  }
  /// Bounds-checks a received sample and counts it, as received or (with the
  /// reason) as invalid. The vendor hands out only the samples it admits:
  /// neither middleware checks enum ranges on receipt, Fast DDS no bounds.
  template <class Msg>
  bool admit(const Msg& data) {
    try {
      validate_bounds(data);
    } catch (const InputError& error) {
      count_invalid(error.what());
      return false;
    }
    received_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  /// Counts a sample refused before its conversion (an oversized sequence,
  /// which would cost the conversion's time and memory first).
  void refuse(const char* reason) { count_invalid(reason); }

 private:
  void count_invalid(const char* reason);

  EntityEvents entity_;
  std::atomic<std::uint32_t> alive_{0};
  std::atomic<std::uint64_t> liveliness_lost_{0};
  std::atomic<std::uint64_t> invalid_{0};
  std::atomic<std::uint64_t> received_{0};
  mutable std::mutex reason_mutex_;
  std::string last_invalid_reason_;
  // The data-arrival signal of wait_for_data and set_on_data.
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t events_ = 0;
  std::shared_ptr<const std::function<void()>> callback_;
};

/// Polls `done` every few milliseconds until it is true or `timeout` passed.
bool poll_until(const std::function<bool()>& done, std::chrono::nanoseconds timeout);

/// Lower-case hex of `size` bytes (a GUID prefix in DiscoveredWriter).
std::string hex_bytes(const unsigned char* bytes, std::size_t size);

}  // namespace mpcg::dds::detail
