// The test's ROS 2 node on the plain Cyclone DDS C API and the idlc types of
// idl/ros2.idl (mpcg_idl/cyclone/ros2.h). Only the domain configuration is
// the project's (mpcg::dds::cyclone_loopback_config(), configuration text:
// 127.0.0.1, no multicast, participant index auto with 127.0.0.1 as peer);
// every entity, QoS and conversion is this file's own.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "mpcg/dds/participant.hpp"  // cyclone_loopback_config() only
#include "mpcg_idl/cyclone/ros2.h"
#include "ros2_node.hpp"

namespace mpcg::ros2_test {
namespace cyclone {

inline void check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("Cyclone: " + what + ": " + dds_strretcode(-rc));
}

/// The rmw QoS of one topic: reliability, durability, keep-last depth, and
/// plain CDR (XCDR1), what ROS 2 puts on the wire and Fast DDS 2.9 speaks.
inline dds_qos_t* qos(bool reliable, bool transient_local, int32_t depth,
                      dds_duration_t max_blocking = DDS_MSECS(100)) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       max_blocking);
  dds_qset_durability(q,
                      transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  return q;
}

/// A char* for a field Cyclone only reads (write() serialises, it keeps no
/// pointer).
inline char* text(const std::string& s) {
  return const_cast<char*>(s.c_str());
}

class CycloneNode final : public Node {
 public:
  CycloneNode(int domain, const NodeOptions& options) {
    // One domain per id and process: install the loopback configuration
    // before the participant, as every project process does.
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(domain),
                                mpcg::dds::cyclone_loopback_config().c_str());
    check(domain_, "create domain " + std::to_string(domain));
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    check(participant_, "create participant");
    const dds_entity_t path_topic = topic(&nav_msgs_msg_dds__Path__desc, kMissionTopic);
    const dds_entity_t odom_topic = topic(&nav_msgs_msg_dds__Odometry__desc, kOdomTopic);
    const dds_entity_t twist_topic = topic(&geometry_msgs_msg_dds__Twist__desc, kCmdVelTopic);
    const dds_entity_t diag_topic =
        topic(&diagnostic_msgs_msg_dds__DiagnosticArray__desc, kDiagnosticsTopic);
    if (options.vehicle) {
      // A latched topic; the long blocking time lets a 100000-pose Path
      // (8 MB) be written while an earlier one is still being acknowledged.
      for (dds_entity_t& w : path_writers_)
        w = writer(path_topic, qos(true, true, 1, DDS_SECS(10)));
      odom_writer_ = writer(odom_topic, qos(options.odom_reliable, false, 5));
      cmd_reader_ = reader(twist_topic, qos(true, false, 10));
      diag_reader_ = reader(diag_topic, qos(true, false, 10));
      waitset_ = dds_create_waitset(participant_);
      check(waitset_, "create waitset");
      const dds_entity_t condition = dds_create_readcondition(cmd_reader_, DDS_ANY_STATE);
      check(condition, "create read condition");
      check(dds_waitset_attach(waitset_, condition, 0), "attach read condition");
    }
    if (options.server_stand_in) {
      path_reader_ = reader(path_topic, qos(true, true, 1));
      odom_reader_ = reader(odom_topic, qos(false, false, 5));
      cmd_writer_ = writer(twist_topic, qos(true, false, 10));
      diag_writer_ = writer(diag_topic, qos(true, false, 10));
    }
  }

  ~CycloneNode() override {
    dds_delete(participant_);
    dds_delete(domain_);
  }

  const char* vendor() const override { return "cyclone"; }

  void publish_path(const PathMsg& path, int writer_index) override {
    std::vector<geometry_msgs_msg_dds__PoseStamped_> poses(path.points.size());
    static const std::string empty;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      poses[i] = {};
      poses[i].header.stamp.sec = path.sec;
      poses[i].header.stamp.nanosec = path.nanosec;
      poses[i].header.frame_id = text(empty);
      poses[i].pose.position.x = path.points[i][0];
      poses[i].pose.position.y = path.points[i][1];
      poses[i].pose.orientation.w = 1.0;
    }
    nav_msgs_msg_dds__Path_ sample{};
    sample.header.stamp.sec = path.sec;
    sample.header.stamp.nanosec = path.nanosec;
    sample.header.frame_id = text(path.frame_id);
    sample.poses._maximum = static_cast<uint32_t>(poses.size());
    sample.poses._length = static_cast<uint32_t>(poses.size());
    sample.poses._buffer = poses.empty() ? nullptr : poses.data();
    sample.poses._release = false;
    check(dds_write(path_writers_.at(static_cast<std::size_t>(writer_index)), &sample),
          "write Path");
  }

  bool path_acknowledged(int writer_index) override {
    return dds_wait_for_acks(path_writers_.at(static_cast<std::size_t>(writer_index)), 0) ==
           DDS_RETCODE_OK;
  }

  void publish_odom(const OdomMsg& odom) override {
    nav_msgs_msg_dds__Odometry_ sample{};
    sample.header.stamp.sec = odom.sec;
    sample.header.stamp.nanosec = odom.nanosec;
    sample.header.frame_id = text(odom.frame_id);
    sample.child_frame_id = text(odom.child_frame_id);
    sample.pose.pose.position.x = odom.px;
    sample.pose.pose.position.y = odom.py;
    sample.pose.pose.position.z = odom.pz;
    sample.pose.pose.orientation.x = odom.qx;
    sample.pose.pose.orientation.y = odom.qy;
    sample.pose.pose.orientation.z = odom.qz;
    sample.pose.pose.orientation.w = odom.qw;
    sample.twist.twist.linear.x = odom.u;
    sample.twist.twist.angular.z = odom.r;
    check(dds_write(odom_writer_, &sample), "write Odometry");
  }

  bool wait_cmd_vel(double timeout) override {
    const dds_return_t n =
        dds_waitset_wait(waitset_, nullptr, 0, static_cast<dds_duration_t>(timeout * 1e9));
    check(n, "wait for cmd_vel");
    return n > 0;
  }

  std::vector<TwistMsg> take_cmd_vel() override {
    std::vector<TwistMsg> out;
    take_all(cmd_reader_, [&](const void* p) {
      const auto* t = static_cast<const geometry_msgs_msg_dds__Twist_*>(p);
      out.push_back(
          {t->linear.x, t->linear.y, t->linear.z, t->angular.x, t->angular.y, t->angular.z});
    });
    return out;
  }

  std::vector<DiagArray> take_diagnostics() override {
    std::vector<DiagArray> out;
    take_all(diag_reader_, [&](const void* p) {
      const auto* a = static_cast<const diagnostic_msgs_msg_dds__DiagnosticArray_*>(p);
      DiagArray array;
      for (uint32_t i = 0; i < a->status._length; ++i) {
        const diagnostic_msgs_msg_dds__DiagnosticStatus_& s = a->status._buffer[i];
        DiagStatus status{s.level, s.name, s.message, s.hardware_id, {}};
        for (uint32_t j = 0; j < s.values._length; ++j) {
          status.values[s.values._buffer[j].key] = s.values._buffer[j].value;
        }
        array.push_back(std::move(status));
      }
      out.push_back(std::move(array));
    });
    return out;
  }

  int path_readers() override { return publication_matches(path_writers_[0]); }
  int odom_readers() override { return publication_matches(odom_writer_); }
  int cmd_vel_writers() override {
    dds_subscription_matched_status_t status{};
    check(dds_get_subscription_matched_status(cmd_reader_, &status), "matched status");
    return static_cast<int>(status.current_count);
  }

  std::vector<PathMsg> take_paths() override {
    std::vector<PathMsg> out;
    take_all(path_reader_, [&](const void* p) {
      const auto* s = static_cast<const nav_msgs_msg_dds__Path_*>(p);
      PathMsg path{s->header.stamp.sec, s->header.stamp.nanosec, s->header.frame_id, {}};
      for (uint32_t i = 0; i < s->poses._length; ++i) {
        path.points.push_back(
            {s->poses._buffer[i].pose.position.x, s->poses._buffer[i].pose.position.y});
      }
      out.push_back(std::move(path));
    });
    return out;
  }

  std::vector<OdomMsg> take_odoms() override {
    std::vector<OdomMsg> out;
    take_all(odom_reader_, [&](const void* p) {
      const auto* s = static_cast<const nav_msgs_msg_dds__Odometry_*>(p);
      const auto& pose = s->pose.pose;
      out.push_back({s->header.stamp.sec, s->header.stamp.nanosec, s->header.frame_id,
                     s->child_frame_id, pose.position.x, pose.position.y, pose.position.z,
                     pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w,
                     s->twist.twist.linear.x, s->twist.twist.angular.z});
    });
    return out;
  }

  void publish_cmd_vel(const TwistMsg& t) override {
    geometry_msgs_msg_dds__Twist_ sample{{t.lx, t.ly, t.lz}, {t.ax, t.ay, t.az}};
    check(dds_write(cmd_writer_, &sample), "write Twist");
  }

  void publish_diagnostics(const DiagArray& array) override {
    // Flattened first, so that every buffer outlives the write.
    std::vector<std::vector<diagnostic_msgs_msg_dds__KeyValue_>> values(array.size());
    std::vector<diagnostic_msgs_msg_dds__DiagnosticStatus_> statuses(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
      for (const auto& [key, value] : array[i].values) {
        values[i].push_back({text(key), text(value)});
      }
      statuses[i] = {};
      statuses[i].level = array[i].level;
      statuses[i].name = text(array[i].name);
      statuses[i].message = text(array[i].message);
      statuses[i].hardware_id = text(array[i].hardware_id);
      statuses[i].values = {static_cast<uint32_t>(values[i].size()),
                            static_cast<uint32_t>(values[i].size()), values[i].data(), false};
    }
    static const std::string empty;
    diagnostic_msgs_msg_dds__DiagnosticArray_ sample{};
    sample.header.frame_id = text(empty);
    sample.status = {static_cast<uint32_t>(statuses.size()), static_cast<uint32_t>(statuses.size()),
                     statuses.data(), false};
    check(dds_write(diag_writer_, &sample), "write DiagnosticArray");
  }

 private:
  dds_entity_t topic(const dds_topic_descriptor_t* descriptor, const char* name) {
    const dds_entity_t t = dds_create_topic(participant_, descriptor, name, nullptr, nullptr);
    check(t, std::string("create topic ") + name);
    return t;
  }

  dds_entity_t writer(dds_entity_t t, dds_qos_t* q) {
    const dds_entity_t w = dds_create_writer(participant_, t, q, nullptr);
    dds_delete_qos(q);
    check(w, "create writer");
    return w;
  }

  dds_entity_t reader(dds_entity_t t, dds_qos_t* q) {
    const dds_entity_t r = dds_create_reader(participant_, t, q, nullptr);
    dds_delete_qos(q);
    check(r, "create reader");
    return r;
  }

  static int publication_matches(dds_entity_t w) {
    dds_publication_matched_status_t status{};
    check(dds_get_publication_matched_status(w, &status), "matched status");
    return static_cast<int>(status.current_count);
  }

  /// Takes every sample (loaned), calling `each` on the valid ones.
  template <class Each>
  static void take_all(dds_entity_t r, Each each) {
    constexpr int kBatch = 16;
    for (;;) {
      void* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = dds_take(r, samples, infos, kBatch, kBatch);
      check(n, "take");
      for (int i = 0; i < n; ++i) {
        if (infos[i].valid_data) each(samples[i]);
      }
      if (n > 0) dds_return_loan(r, samples, n);
      if (n < kBatch) return;
    }
  }

  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  std::array<dds_entity_t, 2> path_writers_{};
  dds_entity_t odom_writer_ = 0, cmd_reader_ = 0, diag_reader_ = 0, waitset_ = 0;
  dds_entity_t path_reader_ = 0, odom_reader_ = 0, cmd_writer_ = 0, diag_writer_ = 0;
};

}  // namespace cyclone

inline std::unique_ptr<Node> make_cyclone_node(int domain, const NodeOptions& options) {
  return std::make_unique<cyclone::CycloneNode>(domain, options);
}

}  // namespace mpcg::ros2_test
