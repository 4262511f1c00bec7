// What a process needs from the operating system, without any middleware:
// a stop flag set by SIGINT/SIGTERM and the monotonic clock.
#pragma once

namespace mpcg::process {

/// Installs SIGINT/SIGTERM handlers that set the stop flag.
void install_stop_handlers();
bool stop_requested();

/// s on the monotonic clock (for timeouts and staleness).
double monotonic_seconds();

}  // namespace mpcg::process
