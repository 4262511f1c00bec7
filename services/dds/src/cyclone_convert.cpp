#include "cyclone_convert.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "dispatch.hpp"
#include "mpcg/dds/topics.hpp"

namespace mpcg::dds::detail {

// The generated code and the plain mirrors must agree.
static_assert(mpcg_VEHICLE_ID_MAX == msg::kVehicleIdMax);
static_assert(mpcg_PROCESS_NAME_MAX == msg::kProcessNameMax);
static_assert(mpcg_STATUS_TEXT_MAX == msg::kStatusTextMax);
static_assert(mpcg_MAX_WAYPOINTS == msg::kMaxWaypoints);
static_assert(mpcg_MAX_HORIZON_POINTS == msg::kMaxHorizonPoints);
static_assert(sizeof(mpcg_NavState::vehicle_id) == msg::kVehicleIdMax + 1);
static_assert(sizeof(mpcg_Status::process) == msg::kProcessNameMax + 1);
static_assert(sizeof(mpcg_Status::text) == msg::kStatusTextMax + 1);
static_assert(sizeof(mpcg_Status::incompatible_qos_last) == msg::kStatusQosLastMax + 1);
static_assert(same_text(mpcg_TOPIC_NAV_STATE, kTopicNavState));
static_assert(same_text(mpcg_TOPIC_MISSION, kTopicMission));
static_assert(same_text(mpcg_TOPIC_GUIDANCE_CONFIG, kTopicGuidanceConfig));
static_assert(same_text(mpcg_TOPIC_YAW_RATE_REFERENCE, kTopicYawRateReference));
static_assert(same_text(mpcg_TOPIC_ACTUATOR_COMMAND, kTopicActuatorCommand));
static_assert(same_text(mpcg_TOPIC_STATUS, kTopicStatus));
static_assert(same_text(mpcg_TOPIC_CURRENT_ESTIMATE, kTopicCurrentEstimate));
static_assert(mpcg_NAV_SOURCE_FILTER == static_cast<int>(msg::NavSource::kFilter));
static_assert(mpcg_MISSION_KIND_LAWNMOWER == static_cast<int>(msg::MissionKind::kLawnmower));
static_assert(mpcg_GUIDANCE_LAW_LOS == static_cast<int>(msg::GuidanceLaw::kLos));
static_assert(mpcg_PREDICTION_MODEL_SIN == static_cast<int>(msg::PredictionModel::kSin));
static_assert(mpcg_HORIZON_MODE_CONTROL_HORIZON ==
              static_cast<int>(msg::HorizonMode::kControlHorizon));
static_assert(mpcg_SOLVER_STATUS_FAILED == static_cast<int>(msg::SolverStatus::kFailed));
static_assert(mpcg_ACTUATOR_MODE_SAFE_HOLD == static_cast<int>(msg::ActuatorMode::kSafeHold));
static_assert(mpcg_PROCESS_STATE_FAILED == static_cast<int>(msg::ProcessState::kFailed));

namespace {

// Member converters, plain -> C (to_c) and C -> plain (from_c), one overload
// per kind of member. The messages' converters below expand their member
// lists over these, so that the lists in messages.hpp are the only ones.

/// Numbers and booleans: the generated member has the plain member's type.
template <class T>
std::enable_if_t<std::is_arithmetic_v<T>> to_c(const T& in, T& out, CycloneScratch& /*scratch*/) {
  out = in;
}
template <class T>
std::enable_if_t<std::is_arithmetic_v<T>> from_c(const T& in, T& out) {
  out = in;
}

template <class Enum, class CEnum>
std::enable_if_t<std::is_enum_v<Enum>> to_c(Enum in, CEnum& out, CycloneScratch& /*scratch*/) {
  out = static_cast<CEnum>(static_cast<std::uint32_t>(in));
}
template <class CEnum, class Enum>
std::enable_if_t<std::is_enum_v<Enum>> from_c(CEnum in, Enum& out) {
  out = static_cast<Enum>(static_cast<std::uint32_t>(in));
}

/// `in` fits (validate_bounds ran); the array is zero-filled first.
template <std::size_t N>
void to_c(const std::string& in, char (&out)[N], CycloneScratch& /*scratch*/) {
  std::memset(out, 0, N);
  std::memcpy(out, in.data(), std::min(in.size(), N - 1));
}
template <std::size_t N>
void from_c(const char (&in)[N], std::string& out) {
  std::size_t length = 0;
  while (length < N && in[length] != '\0') ++length;
  out.assign(in, length);
}

/// Where a member of a generated C struct lies.
struct MemberLayout {
  std::size_t offset;
  std::size_t size;
  std::size_t align;
};

/// True if `members`, in order, fill a struct of `size` and `align` with
/// padding only: the generated struct has no member that the list lacks
/// (short of one hidden in padding) and the list has the IDL's order.
template <std::size_t N>
constexpr bool fill_struct(const MemberLayout (&members)[N], std::size_t size, std::size_t align) {
  std::size_t end = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t a = members[i].align;
    if (members[i].offset != (end + a - 1) / a * a) return false;
    end = members[i].offset + members[i].size;
  }
  return (end + align - 1) / align * align == size;
}

#define MPCG_CYCLONE_LAYOUT(name) \
  MemberLayout{offsetof(C, name), sizeof(C::name), alignof(decltype(C::name))},
#define MPCG_CYCLONE_TO_C(name) to_c(in.name, out.name, scratch);
#define MPCG_CYCLONE_FROM_C(name) from_c(in.name, out.name);
// The layout check ties the member lists of messages.hpp to the IDL.
#define MPCG_CYCLONE_CONVERT(Struct, FIELDS)                                                \
  struct Struct##Layout {                                                                   \
    using C = mpcg_##Struct;                                                                \
    static constexpr MemberLayout kMembers[] = {FIELDS(MPCG_CYCLONE_LAYOUT)};               \
  };                                                                                        \
  static_assert(                                                                            \
      fill_struct(Struct##Layout::kMembers, sizeof(mpcg_##Struct), alignof(mpcg_##Struct)), \
      "the IDL's " #Struct " has a member that " #FIELDS " does not list");                 \
  void to_c(const msg::Struct& in, mpcg_##Struct& out, CycloneScratch& scratch) {           \
    FIELDS(MPCG_CYCLONE_TO_C)                                                               \
  }                                                                                         \
  void from_c(const mpcg_##Struct& in, msg::Struct& out) {                                  \
    FIELDS(MPCG_CYCLONE_FROM_C)                                                             \
  }

MPCG_CYCLONE_CONVERT(Time, MPCG_MSG_TIME_FIELDS)
MPCG_CYCLONE_CONVERT(Point2, MPCG_MSG_POINT2_FIELDS)
MPCG_CYCLONE_CONVERT(LawnmowerPattern, MPCG_MSG_LAWNMOWER_PATTERN_FIELDS)
MPCG_CYCLONE_CONVERT(HorizonPoint, MPCG_MSG_HORIZON_POINT_FIELDS)
MPCG_CYCLONE_CONVERT(CurrentEstimatorConfig, MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS)

// ---- ROS 2 profile: the members' kinds beyond the native messages' ----

/// Unbounded strings: the C sample points into the plain one's text.
void to_c(const std::string& in, char*& out, CycloneScratch& /*scratch*/) {
  out = const_cast<char*>(in.c_str());  // only read while the sample is written
}
template <class P>
std::enable_if_t<std::is_same_v<P, char*>> from_c(const P& in, std::string& out) {
  out = in != nullptr ? in : "";
}

template <std::size_t N>
void to_c(const std::array<double, N>& in, double (&out)[N], CycloneScratch& /*scratch*/) {
  std::copy(in.begin(), in.end(), out);
}
template <std::size_t N>
void from_c(const double (&in)[N], std::array<double, N>& out) {
  std::copy(in, in + N, out.begin());
}

// The top-level ROS 2 converters (the header's) beside the nested ones
// below, which would hide them: Twist is also TwistWithCovariance's member.
using ::mpcg::dds::detail::from_c;
using ::mpcg::dds::detail::to_c;

// The nested ROS 2 structs, declared before the sequence templates that call them.
#define MPCG_CYCLONE_DECLARE_ROS2(Plain, CType)                               \
  void to_c(const msg::ros2::Plain& in, CType& out, CycloneScratch& scratch); \
  void from_c(const CType& in, msg::ros2::Plain& out);
MPCG_CYCLONE_DECLARE_ROS2(Time, builtin_interfaces_msg_dds__Time_)
MPCG_CYCLONE_DECLARE_ROS2(Header, std_msgs_msg_dds__Header_)
MPCG_CYCLONE_DECLARE_ROS2(Point, geometry_msgs_msg_dds__Point_)
MPCG_CYCLONE_DECLARE_ROS2(Quaternion, geometry_msgs_msg_dds__Quaternion_)
MPCG_CYCLONE_DECLARE_ROS2(Pose, geometry_msgs_msg_dds__Pose_)
MPCG_CYCLONE_DECLARE_ROS2(PoseStamped, geometry_msgs_msg_dds__PoseStamped_)
MPCG_CYCLONE_DECLARE_ROS2(PoseWithCovariance, geometry_msgs_msg_dds__PoseWithCovariance_)
MPCG_CYCLONE_DECLARE_ROS2(Vector3, geometry_msgs_msg_dds__Vector3_)
MPCG_CYCLONE_DECLARE_ROS2(TwistWithCovariance, geometry_msgs_msg_dds__TwistWithCovariance_)
MPCG_CYCLONE_DECLARE_ROS2(KeyValue, diagnostic_msgs_msg_dds__KeyValue_)
MPCG_CYCLONE_DECLARE_ROS2(DiagnosticStatus, diagnostic_msgs_msg_dds__DiagnosticStatus_)
#undef MPCG_CYCLONE_DECLARE_ROS2

/// The C sequence points into `buffer` (not owned: _release = false).
template <class Plain, class CElement, class CSequence>
void to_c_sequence(const std::vector<Plain>& in, std::vector<CElement>& buffer, CSequence& out,
                   CycloneScratch& scratch) {
  buffer.clear();
  for (const Plain& element : in) {
    buffer.emplace_back();
    to_c(element, buffer.back(), scratch);
  }
  out._length = static_cast<std::uint32_t>(buffer.size());
  out._maximum = out._length;
  out._buffer = buffer.empty() ? nullptr : buffer.data();
  out._release = false;
}

template <class CSequence, class Plain>
void from_c_sequence(const CSequence& in, std::vector<Plain>& out) {
  out.clear();
  out.resize(in._length);
  for (std::uint32_t i = 0; i < in._length; ++i) from_c(in._buffer[i], out[i]);
}

void to_c(const std::vector<msg::Point2>& in, dds_sequence_mpcg_Point2& out,
          CycloneScratch& scratch) {
  to_c_sequence(in, scratch.points, out, scratch);
}
void from_c(const dds_sequence_mpcg_Point2& in, std::vector<msg::Point2>& out) {
  from_c_sequence(in, out);
}
void to_c(const std::vector<msg::HorizonPoint>& in, dds_sequence_mpcg_HorizonPoint& out,
          CycloneScratch& scratch) {
  to_c_sequence(in, scratch.horizon, out, scratch);
}
void from_c(const dds_sequence_mpcg_HorizonPoint& in, std::vector<msg::HorizonPoint>& out) {
  from_c_sequence(in, out);
}

/// A ROS 2 sequence in a buffer of its own (a sample can hold many).
template <class Plain, class CSequence>
void to_c_ros2_sequence(const std::vector<Plain>& in, CSequence& out, CycloneScratch& scratch) {
  using CElement = std::remove_pointer_t<decltype(out._buffer)>;
  to_c_sequence(in, scratch.buffer<CElement>(), out, scratch);
}

void to_c(const std::vector<msg::ros2::PoseStamped>& in,
          dds_sequence_geometry_msgs_msg_dds__PoseStamped_& out, CycloneScratch& scratch) {
  to_c_ros2_sequence(in, out, scratch);
}
void from_c(const dds_sequence_geometry_msgs_msg_dds__PoseStamped_& in,
            std::vector<msg::ros2::PoseStamped>& out) {
  from_c_sequence(in, out);
}
void to_c(const std::vector<msg::ros2::KeyValue>& in,
          dds_sequence_diagnostic_msgs_msg_dds__KeyValue_& out, CycloneScratch& scratch) {
  to_c_ros2_sequence(in, out, scratch);
}
void from_c(const dds_sequence_diagnostic_msgs_msg_dds__KeyValue_& in,
            std::vector<msg::ros2::KeyValue>& out) {
  from_c_sequence(in, out);
}
void to_c(const std::vector<msg::ros2::DiagnosticStatus>& in,
          dds_sequence_diagnostic_msgs_msg_dds__DiagnosticStatus_& out, CycloneScratch& scratch) {
  to_c_ros2_sequence(in, out, scratch);
}
void from_c(const dds_sequence_diagnostic_msgs_msg_dds__DiagnosticStatus_& in,
            std::vector<msg::ros2::DiagnosticStatus>& out) {
  from_c_sequence(in, out);
}

#define MPCG_CYCLONE_CONVERT_ROS2(Plain, CType, FIELDS)                                    \
  struct Ros2##Plain##Layout {                                                             \
    using C = CType;                                                                       \
    static constexpr MemberLayout kMembers[] = {FIELDS(MPCG_CYCLONE_LAYOUT)};              \
  };                                                                                       \
  static_assert(fill_struct(Ros2##Plain##Layout::kMembers, sizeof(CType), alignof(CType)), \
                "the IDL's " #Plain " has a member that " #FIELDS " does not list");       \
  void to_c(const msg::ros2::Plain& in, CType& out, CycloneScratch& scratch) {             \
    FIELDS(MPCG_CYCLONE_TO_C)                                                              \
  }                                                                                        \
  void from_c(const CType& in, msg::ros2::Plain& out) {                                    \
    FIELDS(MPCG_CYCLONE_FROM_C)                                                            \
  }

MPCG_CYCLONE_CONVERT_ROS2(Time, builtin_interfaces_msg_dds__Time_, MPCG_ROS2_TIME_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(Header, std_msgs_msg_dds__Header_, MPCG_ROS2_HEADER_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(Point, geometry_msgs_msg_dds__Point_, MPCG_ROS2_POINT_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(Quaternion, geometry_msgs_msg_dds__Quaternion_,
                          MPCG_ROS2_QUATERNION_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(Pose, geometry_msgs_msg_dds__Pose_, MPCG_ROS2_POSE_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(PoseStamped, geometry_msgs_msg_dds__PoseStamped_,
                          MPCG_ROS2_POSE_STAMPED_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(PoseWithCovariance, geometry_msgs_msg_dds__PoseWithCovariance_,
                          MPCG_ROS2_POSE_WITH_COVARIANCE_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(Vector3, geometry_msgs_msg_dds__Vector3_, MPCG_ROS2_VECTOR3_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(TwistWithCovariance, geometry_msgs_msg_dds__TwistWithCovariance_,
                          MPCG_ROS2_TWIST_WITH_COVARIANCE_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(KeyValue, diagnostic_msgs_msg_dds__KeyValue_, MPCG_ROS2_KEY_VALUE_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(DiagnosticStatus, diagnostic_msgs_msg_dds__DiagnosticStatus_,
                          MPCG_ROS2_DIAGNOSTIC_STATUS_FIELDS)

}  // namespace

MPCG_CYCLONE_CONVERT_ROS2(Odometry, nav_msgs_msg_dds__Odometry_, MPCG_ROS2_ODOMETRY_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(Path, nav_msgs_msg_dds__Path_, MPCG_ROS2_PATH_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(Twist, geometry_msgs_msg_dds__Twist_, MPCG_ROS2_TWIST_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(Wrench, geometry_msgs_msg_dds__Wrench_, MPCG_ROS2_WRENCH_FIELDS)
MPCG_CYCLONE_CONVERT_ROS2(DiagnosticArray, diagnostic_msgs_msg_dds__DiagnosticArray_,
                          MPCG_ROS2_DIAGNOSTIC_ARRAY_FIELDS)

const char* oversized(const nav_msgs_msg_dds__Path_& sample) {
  return sample.poses._length > msg::ros2::kMaxPathPoses ? path_too_long_reason() : nullptr;
}
const char* oversized(const diagnostic_msgs_msg_dds__DiagnosticArray_& sample) {
  return sample.status._length > msg::ros2::kMaxDiagnosticStatuses ? diagnostics_too_long_reason()
                                                                   : nullptr;
}

MPCG_CYCLONE_CONVERT(NavState, MPCG_MSG_NAV_STATE_FIELDS)
MPCG_CYCLONE_CONVERT(Mission, MPCG_MSG_MISSION_FIELDS)
MPCG_CYCLONE_CONVERT(GuidanceConfig, MPCG_MSG_GUIDANCE_CONFIG_FIELDS)
MPCG_CYCLONE_CONVERT(YawRateReference, MPCG_MSG_YAW_RATE_REFERENCE_FIELDS)
MPCG_CYCLONE_CONVERT(ActuatorCommand, MPCG_MSG_ACTUATOR_COMMAND_FIELDS)
MPCG_CYCLONE_CONVERT(Status, MPCG_MSG_STATUS_FIELDS)
MPCG_CYCLONE_CONVERT(CurrentEstimate, MPCG_MSG_CURRENT_ESTIMATE_FIELDS)

}  // namespace mpcg::dds::detail
