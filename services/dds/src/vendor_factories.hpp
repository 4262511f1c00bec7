// Internal: one factory per vendor implementation.
#pragma once

#include <memory>

#include "mpcg/dds/participant.hpp"

namespace mpcg::dds::detail {

std::shared_ptr<Participant> make_cyclone_participant(int domain_id,
                                                      const ParticipantOptions& options);
std::shared_ptr<Participant> make_fastdds_participant(int domain_id,
                                                      const ParticipantOptions& options);

}  // namespace mpcg::dds::detail
