#include "mpcg/dds/detail/backend.hpp"

#include <algorithm>
#include <thread>

namespace mpcg::dds {

std::string qos_policy_name(std::uint32_t id) {
  // The DDS specification's QosPolicyId_t, which both vendors keep.
  static const char* const kNames[] = {"invalid",
                                       "user_data",
                                       "durability",
                                       "presentation",
                                       "deadline",
                                       "latency_budget",
                                       "ownership",
                                       "ownership_strength",
                                       "liveliness",
                                       "time_based_filter",
                                       "partition",
                                       "reliability",
                                       "destination_order",
                                       "history",
                                       "resource_limits",
                                       "entity_factory",
                                       "writer_data_lifecycle",
                                       "reader_data_lifecycle",
                                       "topic_data",
                                       "group_data",
                                       "transport_priority",
                                       "lifespan",
                                       "durability_service"};
  if (id < sizeof(kNames) / sizeof(kNames[0])) return kNames[id];
  return "policy " + std::to_string(id);
}

std::string describe(const DdsEvent& event) {
  const std::string so_far = std::to_string(event.total) + " so far";
  switch (event.kind) {
    case DdsEvent::Kind::kRequestedIncompatibleQos:
      return "incompatible QoS on " + event.topic +
             ": a writer offers less than this reader requests (policy " + event.policy + ", " +
             so_far + "); no data flows from it";
    case DdsEvent::Kind::kOfferedIncompatibleQos:
      return "incompatible QoS on " + event.topic +
             ": a reader requests more than this writer offers (policy " + event.policy + ", " +
             so_far + "); it gets no data";
    case DdsEvent::Kind::kLivelinessLost:
      return "liveliness lost on " + event.topic + ": a writer stopped being alive (" +
             std::to_string(event.alive_writers) + " alive now, " + so_far + ")";
    case DdsEvent::Kind::kWriterLivelinessLost:
      return "liveliness lost on " + event.topic + ": this writer missed its lease (" + so_far +
             ")";
  }
  return "event on " + event.topic;
}

}  // namespace mpcg::dds

namespace mpcg::dds::detail {

void EventSink::set_handler(DdsEventHandler handler) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (handler) {
    handler_ = std::make_shared<const DdsEventHandler>(std::move(handler));
  } else {
    handler_.reset();
  }
}

void EventSink::emit(const DdsEvent& event) {
  std::shared_ptr<const DdsEventHandler> handler;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    switch (event.kind) {
      case DdsEvent::Kind::kRequestedIncompatibleQos:
      case DdsEvent::Kind::kOfferedIncompatibleQos:
        ++totals_.incompatible_qos;
        totals_.last_incompatible_topic = event.topic;
        totals_.last_incompatible_policy = event.policy;
        break;
      case DdsEvent::Kind::kLivelinessLost:
      case DdsEvent::Kind::kWriterLivelinessLost:
        ++totals_.liveliness_lost;
        break;
    }
    handler = handler_;
  }
  if (!handler) return;
  // The caller is the middleware's thread: nothing may propagate out.
  try {
    (*handler)(event);
  } catch (...) {
  }
}

DdsEventTotals EventSink::totals() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return totals_;
}

void EntityEvents::incompatible_qos(DdsEvent::Kind kind, const std::string& policy,
                                    std::uint64_t total) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_policy_ = policy;
  }
  DdsEvent event;
  event.kind = kind;
  event.policy = policy;
  event.total = total;
  report(std::move(event));
}

void EntityEvents::report(DdsEvent event) {
  event.topic = topic_;
  if (sink_) sink_->emit(event);
}

std::string EntityEvents::last_incompatible_policy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_policy_;
}

WriterStatus WriterBackend::status() const {
  WriterStatus status = middleware_status();
  status.written = written_.load(std::memory_order_relaxed);
  status.last_incompatible_policy = entity_.last_incompatible_policy();
  return status;
}

void WriterBackend::liveliness_lost(std::uint64_t total) {
  DdsEvent event;
  event.kind = DdsEvent::Kind::kWriterLivelinessLost;
  event.total = total;
  entity_.report(std::move(event));
}

ReaderStatus ReaderBackend::status() const {
  ReaderStatus status = middleware_status();
  status.alive_writers = alive_.load(std::memory_order_relaxed);
  status.liveliness_lost = liveliness_lost_.load(std::memory_order_relaxed);
  status.invalid_samples = invalid_.load(std::memory_order_relaxed);
  status.received = received_.load(std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(reason_mutex_);
  status.last_invalid_reason = last_invalid_reason_;
  status.last_incompatible_policy = entity_.last_incompatible_policy();
  return status;
}

void ReaderBackend::liveliness_changed(std::uint32_t alive, std::int32_t not_alive_change) {
  alive_.store(alive, std::memory_order_relaxed);
  if (not_alive_change <= 0) return;
  const std::uint64_t total =
      liveliness_lost_.fetch_add(static_cast<std::uint64_t>(not_alive_change),
                                 std::memory_order_relaxed) +
      static_cast<std::uint64_t>(not_alive_change);
  DdsEvent event;
  event.kind = DdsEvent::Kind::kLivelinessLost;
  event.total = total;
  event.alive_writers = alive;
  entity_.report(std::move(event));
}

void ReaderBackend::count_invalid(const char* reason) {
  invalid_.fetch_add(1, std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(reason_mutex_);
  last_invalid_reason_ = reason;
}

bool ReaderBackend::wait_for_data(std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    // Note the event count before looking, so that an arrival between the
    // look and the wait is not missed.
    const std::uint64_t seen = events_;
    lock.unlock();
    const bool unread = has_unread();
    lock.lock();
    if (unread) return true;
    // Also re-check now and then, in case a notification was coalesced.
    const auto slice =
        std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(50));
    cv_.wait_until(lock, slice, [&] { return events_ != seen; });
    if (events_ == seen && std::chrono::steady_clock::now() >= deadline) {
      lock.unlock();
      return has_unread();
    }
  }
}

void ReaderBackend::set_on_data(std::function<void()> callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (callback) {
    callback_ = std::make_shared<const std::function<void()>>(std::move(callback));
  } else {
    callback_.reset();
  }
}

void ReaderBackend::notify_data() {
  std::shared_ptr<const std::function<void()>> callback;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++events_;
    callback = callback_;
  }
  cv_.notify_all();
  if (!callback) return;
  // The caller is the middleware's thread (C code, for Cyclone): nothing
  // may propagate out of here.
  try {
    (*callback)();
  } catch (...) {
  }
}

bool poll_until(const std::function<bool()>& done, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string hex_bytes(const unsigned char* bytes, std::size_t size) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * size);
  for (std::size_t i = 0; i < size; ++i) {
    out += kDigits[bytes[i] >> 4];
    out += kDigits[bytes[i] & 0xf];
  }
  return out;
}

}  // namespace mpcg::dds::detail
