// Internal: the type-erased interface each vendor implements. Not for use
// outside services/dds; the typed Writer<T> and Reader<T> wrap it.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "mpcg/dds/status.hpp"

namespace mpcg::dds::detail {

class WriterBackend {
 public:
  virtual ~WriterBackend() = default;
  /// `sample` points at the writer's plain message type, bounds checked.
  virtual void write(const void* sample) = 0;
  virtual void dispose(const void* sample) = 0;
  virtual WriterStatus status() const = 0;
  virtual const std::string& topic() const = 0;
};

class ReaderBackend {
 public:
  virtual ~ReaderBackend() = default;
  /// Appends the valid samples to `out`, a std::vector<Sample<T>>* of the
  /// reader's plain type; removes them from the reader if `take`.
  virtual void fetch(void* out, bool take) = 0;
  /// True if the reader holds a sample that was neither read nor taken.
  virtual bool has_unread() = 0;
  virtual ReaderStatus status() const = 0;
  virtual const std::string& topic() const = 0;

  bool wait_for_data(std::chrono::nanoseconds timeout);
  void set_on_data(std::function<void()> callback);

 protected:
  /// Called by the vendor's listener thread when data arrives.
  void notify_data();

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t events_ = 0;
  std::shared_ptr<const std::function<void()>> callback_;
};

/// Polls `done` every few milliseconds until it is true or `timeout` passed.
bool poll_until(const std::function<bool()>& done, std::chrono::nanoseconds timeout);

}  // namespace mpcg::dds::detail
