// The set-up the tests' plain Cyclone DDS C writers share: a participant the
// project did not write, on the generated mpcg types (not mpcg_dds's
// publish/subscribe layer), and keep-last-1 XCDR1 writers with the QoS each
// test picks. Only the loopback configuration text is the project's.
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

#include "mpcg/dds/participant.hpp"  // cyclone_loopback_config() only

namespace mpcg::system_test {

/// Throws naming `what` when a Cyclone call returned an error.
inline void cyclone_check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("Cyclone: " + what + ": " + dds_strretcode(-rc));
}

/// What a plain writer offers besides keep last 1 and XCDR1.
struct PlainWriterQos {
  dds_reliability_kind_t reliability;
  dds_duration_t max_blocking;  // reliable only
  dds_durability_kind_t durability;
  std::optional<dds_duration_t> deadline;          // none if empty
  std::optional<dds_duration_t> liveliness_lease;  // automatic liveliness; infinite if empty
};

/// A participant on `domain` with the project's loopback configuration;
/// deleting it deletes its topics and writers.
class PlainCycloneParticipant {
 public:
  explicit PlainCycloneParticipant(int domain) {
    // One domain per id and process: if this process has one already (a
    // test's own observer), it has this configuration; share it.
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(domain),
                                dds::cyclone_loopback_config().c_str());
    if (domain_ == DDS_RETCODE_PRECONDITION_NOT_MET) domain_ = 0;
    cyclone_check(domain_, "create domain");
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    cyclone_check(participant_, "create participant");
  }
  ~PlainCycloneParticipant() { dds_delete(domain_ > 0 ? domain_ : participant_); }
  PlainCycloneParticipant(const PlainCycloneParticipant&) = delete;
  PlainCycloneParticipant& operator=(const PlainCycloneParticipant&) = delete;

  /// A writer of `type` on topic `name`.
  dds_entity_t create_writer(const dds_topic_descriptor_t* type, const char* name,
                             const PlainWriterQos& wanted) {
    const dds_entity_t topic = dds_create_topic(participant_, type, name, nullptr, nullptr);
    cyclone_check(topic, std::string("create topic ") + name);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, wanted.reliability, wanted.max_blocking);
    dds_qset_durability(qos, wanted.durability);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
    if (wanted.deadline) dds_qset_deadline(qos, *wanted.deadline);
    if (wanted.liveliness_lease) {
      dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, *wanted.liveliness_lease);
    }
    dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(qos, 1, &xcdr1);
    const dds_entity_t writer = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    cyclone_check(writer, std::string("create writer ") + name);
    return writer;
  }

 private:
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
};

/// `id` into a fixed-size IDL string, always terminated.
template <std::size_t N>
void copy_vehicle_id(const std::string& id, char (&out)[N]) {
  id.copy(out, N - 1);
}

}  // namespace mpcg::system_test
