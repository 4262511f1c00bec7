#include "mpcg/process/reader_pacing.hpp"

#include <spdlog/spdlog.h>

namespace mpcg::process {

ReaderPacing::ReaderPacing(std::string process, bool enabled)
    : process_(std::move(process)), enabled_(enabled) {}

void ReaderPacing::note(bool acknowledged, const std::string& topics) {
  if (acknowledged) {
    if (behind_) spdlog::info("{}: the readers of {} have caught up", process_, topics);
    behind_ = false;
    return;
  }
  if (!behind_) {
    spdlog::warn(
        "{}: a reader of {} has not acknowledged within {} ms: each sample waits for it now "
        "({} times so far)",
        process_, topics, kLockstepAckWait.count(), timeouts_ + 1);
  }
  behind_ = true;
  ++timeouts_;
}

}  // namespace mpcg::process
