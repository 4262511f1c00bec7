// Wakes a process's main loop when any of its readers gets data (their
// set_on_data callbacks call notify()), so one thread serves several topics
// without polling delays.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace mpcg::process {

class Wakeup {
 public:
  void notify() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = true;
    }
    cv_.notify_one();
  }
  /// Returns at a notification (true) or after `timeout` (false).
  bool wait(std::chrono::nanoseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool woken = cv_.wait_for(lock, timeout, [this] { return pending_; });
    pending_ = false;
    return woken;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false;
};

}  // namespace mpcg::process
