#include "mpcg/dds/detail/backend.hpp"

#include <algorithm>
#include <thread>

namespace mpcg::dds::detail {

WriterStatus WriterBackend::status() const {
  WriterStatus status = middleware_status();
  status.written = written_.load(std::memory_order_relaxed);
  return status;
}

ReaderStatus ReaderBackend::status() const {
  ReaderStatus status = middleware_status();
  status.alive_writers = alive_.load(std::memory_order_relaxed);
  status.liveliness_lost = liveliness_lost_.load(std::memory_order_relaxed);
  status.invalid_samples = invalid_.load(std::memory_order_relaxed);
  status.received = received_.load(std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(reason_mutex_);
  status.last_invalid_reason = last_invalid_reason_;
  return status;
}

void ReaderBackend::liveliness_changed(std::uint32_t alive, std::int32_t not_alive_change) {
  alive_.store(alive, std::memory_order_relaxed);
  if (not_alive_change > 0) {
    liveliness_lost_.fetch_add(static_cast<std::uint64_t>(not_alive_change),
                               std::memory_order_relaxed);
  }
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

}  // namespace mpcg::dds::detail
