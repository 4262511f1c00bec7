// The ROS 2 profile's messages (idl/ros2.idl) through DDS on each vendor
// pair, every field equal after the trip, under the type names ROS 2's
// middleware uses; and the limits on their unbounded strings and sequences.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dds_test_util.hpp"

namespace mpcg::dds::test {
namespace {

using namespace msg::ros2;

// Domains 180..195: 180 + 4 * message type + vendor pair (VendorPair::index 0..3).
constexpr int kDomainBase = 180;

Header header(const std::string& frame) {
  return {{1766300000, 125000000}, frame};
}

Odometry sample_odometry() {
  Odometry odometry;
  odometry.header = header("map");
  odometry.child_frame_id = "base_link";
  odometry.pose.pose.position = {12.5, -3.25, -1.5};
  odometry.pose.pose.orientation = {0.0, 0.0, std::sin(0.4), std::cos(0.4)};
  odometry.twist.twist.linear = {0.5, 0.01, 0.0};
  odometry.twist.twist.angular = {0.0, 0.0, -0.2};
  for (std::size_t i = 0; i < 36; ++i) {
    odometry.pose.covariance[i] = 0.01 * static_cast<double>(i);
    odometry.twist.covariance[i] = -0.5 * static_cast<double>(i);
  }
  return odometry;
}

Path sample_path(std::size_t poses) {
  Path path;
  path.header = header("map");
  for (std::size_t i = 0; i < poses; ++i) {
    PoseStamped pose;
    pose.header = header(i % 2 == 0 ? "" : "map");
    pose.pose.position = {static_cast<double>(i), 0.5 * static_cast<double>(i), 0.0};
    pose.pose.orientation = {0.0, 0.0, 0.0, 1.0};
    path.poses.push_back(pose);
  }
  return path;
}

DiagnosticArray sample_diagnostics() {
  DiagnosticArray array;
  array.header = header("");
  for (std::uint8_t level = 0; level <= 3; ++level) {
    DiagnosticStatus status;
    status.level = level;
    status.name = "guidance_server: asv" + std::to_string(level);
    status.message = "following segment 3";
    status.hardware_id = "asv" + std::to_string(level);
    for (int i = 0; i <= level; ++i) {
      status.values.push_back({"key" + std::to_string(i), std::string(10 * i, 'v')});
    }
    array.status.push_back(status);
  }
  return array;
}

class DdsRos2RoundTrip : public ::testing::TestWithParam<VendorPair> {
 protected:
  template <class T>
  void expect_round_trip(int type_index, const T& sent) {
    const VendorPair pair = GetParam();
    Link<T> link =
        make_link<T>(pair.writer, pair.reader, kDomainBase + 4 * type_index + pair.index);
    ASSERT_TRUE(link.writer.wait_for_readers(1, kMatchTimeout)) << "no reader matched";
    ASSERT_TRUE(link.reader.wait_for_writers(1, kMatchTimeout)) << "no writer matched";
    // Matched is not yet seen on a volatile topic (docs/dds.md): a sample
    // written at once can miss the reader, so write again until one arrives
    // (the fragments of a 4096-pose Path made that happen now and then).
    std::vector<T> received;
    for (int attempt = 0; attempt < 10 && received.empty(); ++attempt) {
      link.writer.write(sent);
      if (link.reader.wait_for_data(std::chrono::milliseconds(500))) received = link.reader.take();
    }
    ASSERT_FALSE(received.empty())
        << "nothing arrived; invalid samples " << link.reader.status().invalid_samples << " ("
        << link.reader.status().last_invalid_reason << "), lost "
        << link.reader.status().samples_lost << ", rejected "
        << link.reader.status().samples_rejected;
    for (const T& sample : received) EXPECT_TRUE(sample == sent) << "fields differ after the trip";
    EXPECT_EQ(link.reader.status().invalid_samples, 0u);
  }
};

TEST_P(DdsRos2RoundTrip, Odometry) {
  expect_round_trip(0, sample_odometry());
}

TEST_P(DdsRos2RoundTrip, PathAtItsLimit) {
  expect_round_trip(1, sample_path(kMaxPathPoses));
}

TEST_P(DdsRos2RoundTrip, Twist) {
  Twist twist;
  twist.linear = {0.5, -0.0, 1e-300};
  twist.angular = {0.0, 0.25, -0.3490658503988659};
  expect_round_trip(2, twist);
}

TEST_P(DdsRos2RoundTrip, DiagnosticArray) {
  expect_round_trip(3, sample_diagnostics());
}

INSTANTIATE_TEST_SUITE_P(Vendors, DdsRos2RoundTrip, all_vendor_pairs(), vendor_pair_name);

TEST(DdsRos2Types, AreNamedAsRos2sMiddlewareNamesThem) {
  EXPECT_STREQ(type_name(MessageType::kRos2Odometry), "nav_msgs::msg::dds_::Odometry_");
  EXPECT_STREQ(type_name(MessageType::kRos2Path), "nav_msgs::msg::dds_::Path_");
  EXPECT_STREQ(type_name(MessageType::kRos2Twist), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(type_name(MessageType::kRos2DiagnosticArray),
               "diagnostic_msgs::msg::dds_::DiagnosticArray_");
  EXPECT_TRUE(is_ros2_type(MessageType::kRos2Twist));
  EXPECT_FALSE(is_ros2_type(MessageType::kNavState));
}

TEST(DdsRos2Types, LimitsOfTheUnboundedFieldsNameTheField) {
  expect_input_error("Path.poses", [] { validate_bounds(sample_path(kMaxPathPoses + 1)); });
  Odometry odometry = sample_odometry();
  odometry.header.frame_id = std::string(kMaxStringLength + 1, 'm');
  expect_input_error("Odometry.header.frame_id", [&] { validate_bounds(odometry); });
  odometry = sample_odometry();
  odometry.header.stamp.nanosec = 1000000000u;
  expect_input_error("Odometry.header.stamp.nanosec", [&] { validate_bounds(odometry); });
  DiagnosticArray array = sample_diagnostics();
  array.status[2].level = 4;
  expect_input_error("DiagnosticArray.status[2].level", [&] { validate_bounds(array); });
  array = sample_diagnostics();
  array.status[1].values[0].value = std::string(kMaxStringLength + 1, 'x');
  expect_input_error("DiagnosticArray.status[1].values[0].value", [&] { validate_bounds(array); });
}

}  // namespace
}  // namespace mpcg::dds::test
