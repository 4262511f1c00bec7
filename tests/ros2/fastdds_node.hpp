// The test's ROS 2 node on plain Fast DDS 2.9 (eprosima::fastdds::dds) and
// the fastddsgen types of idl/ros2.idl (mpcg_idl/fastdds/ros2.h). Its own
// loopback setup, the same network the project's participants use
// (services/dds/src/fastdds_participant.cpp) written here again: UDPv4 on
// 127.0.0.1 only, no built-in transports (no shared memory), no multicast at
// all (unicast locators on the RTPS well-known ports of a free participant
// index), and the discovery ports of indices 0..31 on 127.0.0.1 as initial
// peers, which is where Cyclone's ParticipantIndex=auto participants listen.
#pragma once

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpcg_idl/fastdds/ros2.h"
#include "mpcg_idl/fastdds/ros2PubSubTypes.h"
#include "ros2_node.hpp"

namespace mpcg::ros2_test {
namespace fastdds {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps;
using eprosima::fastrtps::types::ReturnCode_t;
namespace geo = geometry_msgs::msg::dds_;
namespace nav = nav_msgs::msg::dds_;
namespace diag = diagnostic_msgs::msg::dds_;

/// Participants per domain and host that loopback discovery reaches (the
/// project's kMaxLocalParticipants, Cyclone's MaxAutoParticipantIndex + 1).
constexpr int kMaxIndex = 32;

/// RTPS well-known ports: PB 7400 + DG 250 * domain + PG 2 * index, plus
/// d1 = 10 (metatraffic unicast) or d3 = 11 (user unicast).
inline std::uint32_t discovery_port(int domain, int index) {
  return static_cast<std::uint32_t>(7400 + 250 * domain + 10 + 2 * index);
}

inline bool loopback_port_free(std::uint32_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return true;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return free;
}

/// The lowest index whose two unicast ports nobody on the host holds: Fast
/// DDS's own pick does not see the ports of Cyclone participants.
inline int free_index(int domain) {
  for (int index = 0; index < kMaxIndex; ++index) {
    const std::uint32_t port = discovery_port(domain, index);
    if (loopback_port_free(port) && loopback_port_free(port + 1)) return index;
  }
  throw std::runtime_error("Fast DDS: no free participant index on domain " +
                           std::to_string(domain));
}

inline frtps::rtps::Locator_t loopback(std::uint32_t port) {
  frtps::rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  frtps::rtps::IPLocator::setIPv4(locator, 127, 0, 0, 1);
  locator.port = port;
  return locator;
}

/// The rmw QoS of one endpoint; the memory policy lets unbounded strings and
/// sequences grow, data sharing is off (UDP only, as configured).
template <class EndpointQos>
void set_qos(EndpointQos& q, bool reliable, bool transient_local, int32_t depth) {
  q.reliability().kind =
      reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.reliability().max_blocking_time = frtps::Duration_t(10, 0);
  q.durability().kind =
      transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.data_sharing().off();
  q.endpoint().history_memory_policy = frtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
}

class FastDdsNode final : public Node {
 public:
  FastDdsNode(int domain, const NodeOptions& options) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos q = factory->get_default_participant_qos();
    q.name("ros2_node_test");
    q.transport().use_builtin_transports = false;
    q.transport().user_transports.clear();
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.push_back("127.0.0.1");
    q.transport().user_transports.push_back(udp);
    const int index = free_index(domain);
    q.wire_protocol().participant_id = index;
    auto& builtin = q.wire_protocol().builtin;
    builtin.metatrafficMulticastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.push_back(loopback(discovery_port(domain, index)));
    q.wire_protocol().default_multicast_locator_list.clear();
    q.wire_protocol().default_unicast_locator_list.clear();
    q.wire_protocol().default_unicast_locator_list.push_back(
        loopback(discovery_port(domain, index) + 1));
    builtin.initialPeersList.clear();
    for (int i = 0; i < kMaxIndex; ++i) {
      builtin.initialPeersList.push_back(loopback(discovery_port(domain, i)));
    }
    participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain), q);
    if (participant_ == nullptr) throw std::runtime_error("Fast DDS: cannot create participant");
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    fdds::Topic* path_topic = topic(new nav::Path_PubSubType(), kMissionTopic);
    fdds::Topic* odom_topic = topic(new nav::Odometry_PubSubType(), kOdomTopic);
    fdds::Topic* twist_topic = topic(new geo::Twist_PubSubType(), kCmdVelTopic);
    fdds::Topic* diag_topic = topic(new diag::DiagnosticArray_PubSubType(), kDiagnosticsTopic);
    if (options.vehicle) {
      for (fdds::DataWriter*& w : path_writers_) w = writer(path_topic, true, true, 1);
      odom_writer_ = writer(odom_topic, options.odom_reliable, false, 5);
      cmd_reader_ = reader(twist_topic, true, false, 10);
      diag_reader_ = reader(diag_topic, true, false, 10);
    }
    if (options.server_stand_in) {
      path_reader_ = reader(path_topic, true, true, 1);
      odom_reader_ = reader(odom_topic, false, false, 5);
      cmd_writer_ = writer(twist_topic, true, false, 10);
      diag_writer_ = writer(diag_topic, true, false, 10);
    }
  }

  ~FastDdsNode() override {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  const char* vendor() const override { return "fastdds"; }

  void publish_path(const PathMsg& path, int writer_index) override {
    nav::Path_ sample;
    sample.header().stamp().sec(path.sec);
    sample.header().stamp().nanosec(path.nanosec);
    sample.header().frame_id(path.frame_id);
    sample.poses().resize(path.points.size());
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      geo::PoseStamped_& pose = sample.poses()[i];
      pose.header().stamp(sample.header().stamp());
      pose.pose().position().x(path.points[i][0]);
      pose.pose().position().y(path.points[i][1]);
      pose.pose().orientation().w(1.0);
    }
    write(path_writers_.at(static_cast<std::size_t>(writer_index)), &sample, "Path");
  }

  bool path_acknowledged(int writer_index) override {
    return path_writers_.at(static_cast<std::size_t>(writer_index))
               ->wait_for_acknowledgments(frtps::Duration_t(0, 0)) == ReturnCode_t::RETCODE_OK;
  }

  void publish_odom(const OdomMsg& odom) override {
    nav::Odometry_ sample;
    sample.header().stamp().sec(odom.sec);
    sample.header().stamp().nanosec(odom.nanosec);
    sample.header().frame_id(odom.frame_id);
    sample.child_frame_id(odom.child_frame_id);
    geo::Pose_& pose = sample.pose().pose();
    pose.position().x(odom.px);
    pose.position().y(odom.py);
    pose.position().z(odom.pz);
    pose.orientation().x(odom.qx);
    pose.orientation().y(odom.qy);
    pose.orientation().z(odom.qz);
    pose.orientation().w(odom.qw);
    sample.twist().twist().linear().x(odom.u);
    sample.twist().twist().angular().z(odom.r);
    write(odom_writer_, &sample, "Odometry");
  }

  bool wait_cmd_vel(double timeout) override {
    return cmd_reader_->wait_for_unread_message(
        frtps::Duration_t(static_cast<long double>(timeout)));
  }

  std::vector<TwistMsg> take_cmd_vel() override {
    std::vector<TwistMsg> out;
    take_all<geo::Twist_>(cmd_reader_, [&](const geo::Twist_& t) {
      out.push_back({t.linear().x(), t.linear().y(), t.linear().z(), t.angular().x(),
                     t.angular().y(), t.angular().z()});
    });
    return out;
  }

  std::vector<DiagArray> take_diagnostics() override {
    std::vector<DiagArray> out;
    take_all<diag::DiagnosticArray_>(diag_reader_, [&](const diag::DiagnosticArray_& a) {
      DiagArray array;
      for (const diag::DiagnosticStatus_& s : a.status()) {
        DiagStatus status{s.level(), s.name(), s.message(), s.hardware_id(), {}};
        for (const diag::KeyValue_& kv : s.values()) status.values[kv.key()] = kv.value();
        array.push_back(std::move(status));
      }
      out.push_back(std::move(array));
    });
    return out;
  }

  int path_readers() override { return publication_matches(path_writers_[0]); }
  int odom_readers() override { return publication_matches(odom_writer_); }
  int cmd_vel_writers() override {
    fdds::SubscriptionMatchedStatus status;
    cmd_reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

  std::vector<PathMsg> take_paths() override {
    std::vector<PathMsg> out;
    take_all<nav::Path_>(path_reader_, [&](const nav::Path_& s) {
      PathMsg path{
          s.header().stamp().sec(), s.header().stamp().nanosec(), s.header().frame_id(), {}};
      for (const geo::PoseStamped_& p : s.poses()) {
        path.points.push_back({p.pose().position().x(), p.pose().position().y()});
      }
      out.push_back(std::move(path));
    });
    return out;
  }

  std::vector<OdomMsg> take_odoms() override {
    std::vector<OdomMsg> out;
    take_all<nav::Odometry_>(odom_reader_, [&](const nav::Odometry_& s) {
      const geo::Pose_& p = s.pose().pose();
      out.push_back({s.header().stamp().sec(), s.header().stamp().nanosec(), s.header().frame_id(),
                     s.child_frame_id(), p.position().x(), p.position().y(), p.position().z(),
                     p.orientation().x(), p.orientation().y(), p.orientation().z(),
                     p.orientation().w(), s.twist().twist().linear().x(),
                     s.twist().twist().angular().z()});
    });
    return out;
  }

  void publish_cmd_vel(const TwistMsg& t) override {
    geo::Twist_ sample;
    sample.linear().x(t.lx);
    sample.linear().y(t.ly);
    sample.linear().z(t.lz);
    sample.angular().x(t.ax);
    sample.angular().y(t.ay);
    sample.angular().z(t.az);
    write(cmd_writer_, &sample, "Twist");
  }

  void publish_diagnostics(const DiagArray& array) override {
    diag::DiagnosticArray_ sample;
    for (const DiagStatus& s : array) {
      diag::DiagnosticStatus_ status;
      status.level(s.level);
      status.name(s.name);
      status.message(s.message);
      status.hardware_id(s.hardware_id);
      for (const auto& [key, value] : s.values) {
        diag::KeyValue_ kv;
        kv.key(key);
        kv.value(value);
        status.values().push_back(kv);
      }
      sample.status().push_back(status);
    }
    write(diag_writer_, &sample, "DiagnosticArray");
  }

 private:
  fdds::Topic* topic(fdds::TopicDataType* type, const char* name) {
    fdds::TypeSupport support(type);
    if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("Fast DDS: cannot register " + support.get_type_name());
    }
    fdds::Topic* t =
        participant_->create_topic(name, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (t == nullptr)
      throw std::runtime_error(std::string("Fast DDS: cannot create topic ") + name);
    return t;
  }

  fdds::DataWriter* writer(fdds::Topic* t, bool reliable, bool transient_local, int32_t depth) {
    fdds::DataWriterQos q = publisher_->get_default_datawriter_qos();
    set_qos(q, reliable, transient_local, depth);
    // Late joiners get the latched Path within 0.1 s, not Fast DDS's 3 s.
    q.reliable_writer_qos().times.heartbeatPeriod = frtps::Duration_t(0, 100000000);
    fdds::DataWriter* w = publisher_->create_datawriter(t, q, nullptr);
    if (w == nullptr) throw std::runtime_error("Fast DDS: cannot create writer");
    return w;
  }

  fdds::DataReader* reader(fdds::Topic* t, bool reliable, bool transient_local, int32_t depth) {
    fdds::DataReaderQos q = subscriber_->get_default_datareader_qos();
    set_qos(q, reliable, transient_local, depth);
    fdds::DataReader* r = subscriber_->create_datareader(t, q, nullptr);
    if (r == nullptr) throw std::runtime_error("Fast DDS: cannot create reader");
    return r;
  }

  static void write(fdds::DataWriter* w, void* sample, const char* what) {
    // (The one-argument write() returns a bool.)
    const ReturnCode_t rc = w->write(sample, fdds::HANDLE_NIL);
    if (rc != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("Fast DDS: write ") + what + " failed (code " +
                               std::to_string(rc()) + ")");
    }
  }

  static int publication_matches(fdds::DataWriter* w) {
    fdds::PublicationMatchedStatus status;
    w->get_publication_matched_status(status);
    return status.current_count;
  }

  template <class T, class Each>
  static void take_all(fdds::DataReader* r, Each each) {
    T sample;
    fdds::SampleInfo info;
    while (r->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) each(sample);
    }
  }

  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::array<fdds::DataWriter*, 2> path_writers_{};
  fdds::DataWriter* odom_writer_ = nullptr;
  fdds::DataReader* cmd_reader_ = nullptr;
  fdds::DataReader* diag_reader_ = nullptr;
  fdds::DataReader* path_reader_ = nullptr;
  fdds::DataReader* odom_reader_ = nullptr;
  fdds::DataWriter* cmd_writer_ = nullptr;
  fdds::DataWriter* diag_writer_ = nullptr;
};

}  // namespace fastdds

inline std::unique_ptr<Node> make_fastdds_node(int domain, const NodeOptions& options) {
  return std::make_unique<fastdds::FastDdsNode>(domain, options);
}

}  // namespace mpcg::ros2_test
