// A NavState writer the project did not write: a plain Cyclone DDS C or a
// plain Fast DDS participant on the generated mpcg types, with the QoS an
// integrator might pick (here best effort), not mpcg_dds's publish/subscribe
// layer. Only the loopback set-up is shared: the project's Cyclone
// configuration text (plain_cyclone.hpp) and tests/ros2's Fast DDS port
// helpers.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <string>

#include "mpcg_idl/cyclone/mpcg.h"
#include "mpcg_idl/fastdds/mpcg.h"
#include "mpcg_idl/fastdds/mpcgPubSubTypes.h"
#include "plain_cyclone.hpp"
#include "ros2/fastdds_node.hpp"  // loopback(), discovery_port(), free_index()

namespace mpcg::system_test {

/// Writes best-effort, volatile, keep-last 1 NavState on "mpcg/nav_state".
class PlainNavWriter {
 public:
  virtual ~PlainNavWriter() = default;
  /// One NavState of `vehicle` (best effort: nobody may get it).
  virtual void write(const std::string& vehicle, std::uint64_t seq) = 0;
  /// The writer's offered-incompatible-QoS count, from its middleware.
  virtual std::uint32_t incompatible_readers() = 0;
};

class PlainCycloneNavWriter final : public PlainNavWriter {
 public:
  explicit PlainCycloneNavWriter(int domain)
      : participant_(domain),
        writer_(participant_.create_writer(&mpcg_NavState_desc, "mpcg/nav_state",
                                           {DDS_RELIABILITY_BEST_EFFORT, 0, DDS_DURABILITY_VOLATILE,
                                            std::nullopt, std::nullopt})) {}

  void write(const std::string& vehicle, std::uint64_t seq) override {
    mpcg_NavState state{};
    copy_vehicle_id(vehicle, state.vehicle_id);
    state.seq = seq;
    state.u = 0.5;
    state.quality = 1.0;
    cyclone_check(dds_write(writer_, &state), "write");
  }

  std::uint32_t incompatible_readers() override {
    dds_offered_incompatible_qos_status_t status{};
    cyclone_check(dds_get_offered_incompatible_qos_status(writer_, &status),
                  "incompatible QoS status");
    return status.total_count;
  }

 private:
  PlainCycloneParticipant participant_;
  dds_entity_t writer_;
};

class PlainFastDdsNavWriter final : public PlainNavWriter {
 public:
  explicit PlainFastDdsNavWriter(int domain) {
    namespace fdds = eprosima::fastdds::dds;
    namespace fast = ros2_test::fastdds;
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos q = factory->get_default_participant_qos();
    q.name("plain_nav_writer");
    q.transport().use_builtin_transports = false;
    q.transport().user_transports.clear();
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.push_back("127.0.0.1");
    q.transport().user_transports.push_back(udp);
    const int index = fast::free_index(domain);
    q.wire_protocol().participant_id = index;
    auto& builtin = q.wire_protocol().builtin;
    builtin.metatrafficMulticastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.push_back(
        fast::loopback(fast::discovery_port(domain, index)));
    q.wire_protocol().default_multicast_locator_list.clear();
    q.wire_protocol().default_unicast_locator_list.clear();
    q.wire_protocol().default_unicast_locator_list.push_back(
        fast::loopback(fast::discovery_port(domain, index) + 1));
    builtin.initialPeersList.clear();
    for (int i = 0; i < fast::kMaxIndex; ++i) {
      builtin.initialPeersList.push_back(fast::loopback(fast::discovery_port(domain, i)));
    }
    participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain), q);
    if (participant_ == nullptr) throw std::runtime_error("Fast DDS: cannot create participant");
    fdds::TypeSupport type(new ::mpcg::NavStatePubSubType());
    type.register_type(participant_);
    fdds::Topic* topic =
        participant_->create_topic("mpcg/nav_state", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::Publisher* publisher = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    fdds::DataWriterQos wq = publisher->get_default_datawriter_qos();
    wq.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    wq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    wq.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    wq.history().depth = 1;
    wq.data_sharing().off();
    writer_ = publisher->create_datawriter(topic, wq);
    if (topic == nullptr || writer_ == nullptr) {
      throw std::runtime_error("Fast DDS: cannot create the NavState writer");
    }
  }
  ~PlainFastDdsNavWriter() override {
    participant_->delete_contained_entities();
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(
        participant_);
  }

  void write(const std::string& vehicle, std::uint64_t seq) override {
    ::mpcg::NavState state;
    state.vehicle_id(vehicle);
    state.seq(seq);
    state.u(0.5);
    state.quality(1.0);
    writer_->write(&state);
  }

  std::uint32_t incompatible_readers() override {
    eprosima::fastdds::dds::OfferedIncompatibleQosStatus status;
    writer_->get_offered_incompatible_qos_status(status);
    return status.total_count;
  }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace mpcg::system_test
