// Bound checks of the IDL: string lengths, sequence lengths and enum ranges.
// Writers call them before every write (fastddsgen code does not check
// bounds, and Cyclone drops an oversized sample on receipt); readers call
// them on every received sample and drop (and count) the bad ones.
//
// These are wire-format checks only. Semantic checks (finite numbers, a
// mission with two distinct waypoints, Tp > 0, ...) belong to the processes.
#pragma once

#include "mpcg/dds/messages.hpp"

namespace mpcg::dds {

/// Each throws mpcg::InputError naming the field, e.g. "Mission.waypoints".
void validate_bounds(const msg::NavState& sample);
void validate_bounds(const msg::Mission& sample);
void validate_bounds(const msg::GuidanceConfig& sample);
void validate_bounds(const msg::YawRateReference& sample);
void validate_bounds(const msg::ActuatorCommand& sample);
void validate_bounds(const msg::Status& sample);
void validate_bounds(const msg::CurrentEstimate& sample);

}  // namespace mpcg::dds
