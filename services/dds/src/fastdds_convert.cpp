#include "fastdds_convert.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "dispatch.hpp"
#include "mpcg/dds/topics.hpp"

namespace mpcg::dds::detail {

static_assert(::mpcg::VEHICLE_ID_MAX == msg::kVehicleIdMax);
static_assert(::mpcg::PROCESS_NAME_MAX == msg::kProcessNameMax);
static_assert(::mpcg::STATUS_TEXT_MAX == msg::kStatusTextMax);
static_assert(::mpcg::MAX_WAYPOINTS == msg::kMaxWaypoints);
static_assert(::mpcg::MAX_HORIZON_POINTS == msg::kMaxHorizonPoints);
// The IDL's string bounds are literals (a fastddsgen 2.3 bug); tie them here.
static_assert(std::decay_t<decltype(::mpcg::NavState().vehicle_id())>::max_size ==
              msg::kVehicleIdMax);
static_assert(std::decay_t<decltype(::mpcg::Status().process())>::max_size == msg::kProcessNameMax);
static_assert(std::decay_t<decltype(::mpcg::Status().text())>::max_size == msg::kStatusTextMax);
static_assert(std::decay_t<decltype(::mpcg::Status().incompatible_qos_last())>::max_size ==
              msg::kStatusQosLastMax);
static_assert(::mpcg::NAV_SOURCE_FILTER == static_cast<std::uint32_t>(msg::NavSource::kFilter));
static_assert(::mpcg::MISSION_KIND_LAWNMOWER ==
              static_cast<std::uint32_t>(msg::MissionKind::kLawnmower));
static_assert(::mpcg::GUIDANCE_LAW_LOS == static_cast<std::uint32_t>(msg::GuidanceLaw::kLos));
static_assert(::mpcg::PREDICTION_MODEL_SIN ==
              static_cast<std::uint32_t>(msg::PredictionModel::kSin));
static_assert(::mpcg::HORIZON_MODE_CONTROL_HORIZON ==
              static_cast<std::uint32_t>(msg::HorizonMode::kControlHorizon));
static_assert(::mpcg::SOLVER_STATUS_FAILED ==
              static_cast<std::uint32_t>(msg::SolverStatus::kFailed));
static_assert(::mpcg::ACTUATOR_MODE_SAFE_HOLD ==
              static_cast<std::uint32_t>(msg::ActuatorMode::kSafeHold));
static_assert(::mpcg::PROCESS_STATE_FAILED ==
              static_cast<std::uint32_t>(msg::ProcessState::kFailed));

namespace {

// Member converters, plain -> generated (to_fast) and back (from_fast), one
// overload per kind of member, over which the messages' converters below
// expand their member lists from messages.hpp.

/// Numbers and booleans: the generated member has the plain member's type.
template <class T>
std::enable_if_t<std::is_arithmetic_v<T>> to_fast(const T& in, T& out) {
  out = in;
}
template <class T>
std::enable_if_t<std::is_arithmetic_v<T>> from_fast(const T& in, T& out) {
  out = in;
}

template <class Enum, class GeneratedEnum>
std::enable_if_t<std::is_enum_v<Enum>> to_fast(Enum in, GeneratedEnum& out) {
  out = static_cast<GeneratedEnum>(static_cast<std::uint32_t>(in));
}
template <class GeneratedEnum, class Enum>
std::enable_if_t<std::is_enum_v<Enum>> from_fast(GeneratedEnum in, Enum& out) {
  out = static_cast<Enum>(static_cast<std::uint32_t>(in));
}

template <std::size_t N>
void to_fast(const std::string& in, eprosima::fastrtps::fixed_string<N>& out) {
  out = in;
}
template <std::size_t N>
void from_fast(const eprosima::fastrtps::fixed_string<N>& in, std::string& out) {
  out.assign(in.c_str(), in.size());
}

#define MPCG_FASTDDS_TO_FAST(name) to_fast(in.name, out.name());
#define MPCG_FASTDDS_FROM_FAST(name) from_fast(in.name(), out.name);
#define MPCG_FASTDDS_CONVERT(Struct, FIELDS)                   \
  void to_fast(const msg::Struct& in, ::mpcg::Struct& out) {   \
    FIELDS(MPCG_FASTDDS_TO_FAST)                               \
  }                                                            \
  void from_fast(const ::mpcg::Struct& in, msg::Struct& out) { \
    FIELDS(MPCG_FASTDDS_FROM_FAST)                             \
  }

MPCG_FASTDDS_CONVERT(Time, MPCG_MSG_TIME_FIELDS)
MPCG_FASTDDS_CONVERT(Point2, MPCG_MSG_POINT2_FIELDS)
MPCG_FASTDDS_CONVERT(LawnmowerPattern, MPCG_MSG_LAWNMOWER_PATTERN_FIELDS)
MPCG_FASTDDS_CONVERT(HorizonPoint, MPCG_MSG_HORIZON_POINT_FIELDS)
MPCG_FASTDDS_CONVERT(CurrentEstimatorConfig, MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS)

// ---- ROS 2 profile: unbounded strings, arrays and the nested structs ----

void to_fast(const std::string& in, std::string& out) {
  out = in;
}
void from_fast(const std::string& in, std::string& out) {
  out = in;
}
template <std::size_t N>
void to_fast(const std::array<double, N>& in, std::array<double, N>& out) {
  out = in;
}
template <std::size_t N>
void from_fast(const std::array<double, N>& in, std::array<double, N>& out) {
  out = in;
}

// The top-level ROS 2 converters (the header's) beside the nested ones
// below, which would hide them: Twist is also TwistWithCovariance's member.
using ::mpcg::dds::detail::from_fast;
using ::mpcg::dds::detail::to_fast;

// Declared before the sequence templates that call them.
#define MPCG_FASTDDS_DECLARE_ROS2(Plain, Package)                                \
  void to_fast(const msg::ros2::Plain& in, ::Package::msg::dds_::Plain##_& out); \
  void from_fast(const ::Package::msg::dds_::Plain##_& in, msg::ros2::Plain& out);
MPCG_FASTDDS_DECLARE_ROS2(Time, builtin_interfaces)
MPCG_FASTDDS_DECLARE_ROS2(Header, std_msgs)
MPCG_FASTDDS_DECLARE_ROS2(Point, geometry_msgs)
MPCG_FASTDDS_DECLARE_ROS2(Quaternion, geometry_msgs)
MPCG_FASTDDS_DECLARE_ROS2(Pose, geometry_msgs)
MPCG_FASTDDS_DECLARE_ROS2(PoseStamped, geometry_msgs)
MPCG_FASTDDS_DECLARE_ROS2(PoseWithCovariance, geometry_msgs)
MPCG_FASTDDS_DECLARE_ROS2(Vector3, geometry_msgs)
MPCG_FASTDDS_DECLARE_ROS2(TwistWithCovariance, geometry_msgs)
MPCG_FASTDDS_DECLARE_ROS2(KeyValue, diagnostic_msgs)
MPCG_FASTDDS_DECLARE_ROS2(DiagnosticStatus, diagnostic_msgs)
#undef MPCG_FASTDDS_DECLARE_ROS2

// After the element converters, which the calls inside must see.
template <class Plain, class Generated>
void to_fast(const std::vector<Plain>& in, std::vector<Generated>& out) {
  out.clear();
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) to_fast(in[i], out[i]);
}
template <class Generated, class Plain>
void from_fast(const std::vector<Generated>& in, std::vector<Plain>& out) {
  out.clear();
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) from_fast(in[i], out[i]);
}

#define MPCG_FASTDDS_CONVERT_ROS2(Plain, Package, FIELDS)                           \
  void to_fast(const msg::ros2::Plain& in, ::Package::msg::dds_::Plain##_& out) {   \
    FIELDS(MPCG_FASTDDS_TO_FAST)                                                    \
  }                                                                                 \
  void from_fast(const ::Package::msg::dds_::Plain##_& in, msg::ros2::Plain& out) { \
    FIELDS(MPCG_FASTDDS_FROM_FAST)                                                  \
  }
MPCG_FASTDDS_CONVERT_ROS2(Time, builtin_interfaces, MPCG_ROS2_TIME_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(Header, std_msgs, MPCG_ROS2_HEADER_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(Point, geometry_msgs, MPCG_ROS2_POINT_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(Quaternion, geometry_msgs, MPCG_ROS2_QUATERNION_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(Pose, geometry_msgs, MPCG_ROS2_POSE_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(PoseStamped, geometry_msgs, MPCG_ROS2_POSE_STAMPED_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(PoseWithCovariance, geometry_msgs, MPCG_ROS2_POSE_WITH_COVARIANCE_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(Vector3, geometry_msgs, MPCG_ROS2_VECTOR3_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(TwistWithCovariance, geometry_msgs,
                          MPCG_ROS2_TWIST_WITH_COVARIANCE_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(KeyValue, diagnostic_msgs, MPCG_ROS2_KEY_VALUE_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(DiagnosticStatus, diagnostic_msgs, MPCG_ROS2_DIAGNOSTIC_STATUS_FIELDS)

}  // namespace

MPCG_FASTDDS_CONVERT_ROS2(Odometry, nav_msgs, MPCG_ROS2_ODOMETRY_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(Path, nav_msgs, MPCG_ROS2_PATH_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(Twist, geometry_msgs, MPCG_ROS2_TWIST_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(Wrench, geometry_msgs, MPCG_ROS2_WRENCH_FIELDS)
MPCG_FASTDDS_CONVERT_ROS2(DiagnosticArray, diagnostic_msgs, MPCG_ROS2_DIAGNOSTIC_ARRAY_FIELDS)

const char* oversized(const ::nav_msgs::msg::dds_::Path_& sample) {
  return sample.poses().size() > msg::ros2::kMaxPathPoses ? path_too_long_reason() : nullptr;
}
const char* oversized(const ::diagnostic_msgs::msg::dds_::DiagnosticArray_& sample) {
  return sample.status().size() > msg::ros2::kMaxDiagnosticStatuses ? diagnostics_too_long_reason()
                                                                    : nullptr;
}

MPCG_FASTDDS_CONVERT(NavState, MPCG_MSG_NAV_STATE_FIELDS)
MPCG_FASTDDS_CONVERT(Mission, MPCG_MSG_MISSION_FIELDS)
MPCG_FASTDDS_CONVERT(GuidanceConfig, MPCG_MSG_GUIDANCE_CONFIG_FIELDS)
MPCG_FASTDDS_CONVERT(YawRateReference, MPCG_MSG_YAW_RATE_REFERENCE_FIELDS)
MPCG_FASTDDS_CONVERT(ActuatorCommand, MPCG_MSG_ACTUATOR_COMMAND_FIELDS)
MPCG_FASTDDS_CONVERT(Status, MPCG_MSG_STATUS_FIELDS)
MPCG_FASTDDS_CONVERT(CurrentEstimate, MPCG_MSG_CURRENT_ESTIMATE_FIELDS)

}  // namespace mpcg::dds::detail
