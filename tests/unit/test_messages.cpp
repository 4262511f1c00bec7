// Every member of every message counts: in operator== (a changed message is
// not taken for a repeat) and in the GuidanceConfig <-> MpcSettings mapping.
// Both walk the member lists of messages.hpp, as the code under test does.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/validate.hpp"

namespace mpcg::msg {
namespace {

// A small change to a member that keeps a configuration valid.
void change(std::string& value) {
  value += "x";
}
void change(bool& value) {
  value = !value;
}
template <class T>
std::enable_if_t<std::is_integral_v<T>> change(T& value) {
  value = static_cast<T>(value + 1);
}
void change(double& value) {
  value = 0.9 * value + 0.001;
}
template <class Enum>
std::enable_if_t<std::is_enum_v<Enum>> change(Enum& value) {
  value = static_cast<Enum>(static_cast<std::uint32_t>(value) + 1);
}
void change(Time& value) {
  change(value.sec);
}
void change(Point2& value) {
  change(value.x);
}
void change(LawnmowerPattern& value) {
  change(value.legs);
}
void change(CurrentEstimatorConfig& value) {
  change(value.gate);
}
template <class T>
void change(std::vector<T>& value) {
  value.emplace_back();
}

#define MPCG_EXPECT_MEMBER_COMPARED(name)  \
  {                                        \
    auto changed = original;               \
    change(changed.name);                  \
    EXPECT_NE(original, changed) << #name; \
    EXPECT_EQ(changed, changed) << #name;  \
  }

#define MPCG_EXPECT_EVERY_MEMBER_COMPARED(Struct, FIELDS) \
  do {                                                    \
    const Struct original;                                \
    const Struct copy = original;                         \
    EXPECT_EQ(original, copy) << #Struct;                 \
    FIELDS(MPCG_EXPECT_MEMBER_COMPARED)                   \
  } while (false)

TEST(Messages, EqualityComparesEveryMember) {
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(Time, MPCG_MSG_TIME_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(Point2, MPCG_MSG_POINT2_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(LawnmowerPattern, MPCG_MSG_LAWNMOWER_PATTERN_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(HorizonPoint, MPCG_MSG_HORIZON_POINT_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(NavState, MPCG_MSG_NAV_STATE_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(Mission, MPCG_MSG_MISSION_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(GuidanceConfig, MPCG_MSG_GUIDANCE_CONFIG_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(YawRateReference, MPCG_MSG_YAW_RATE_REFERENCE_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(ActuatorCommand, MPCG_MSG_ACTUATOR_COMMAND_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(Status, MPCG_MSG_STATUS_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(CurrentEstimatorConfig,
                                    MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS);
  MPCG_EXPECT_EVERY_MEMBER_COMPARED(CurrentEstimate, MPCG_MSG_CURRENT_ESTIMATE_FIELDS);
}

/// The configuration back from the settings it maps to (MPC and estimator).
GuidanceConfig round_trip(const GuidanceConfig& config) {
  GuidanceConfig back =
      checks::to_guidance_config(checks::to_mpc_settings(config, mpc::MpcSettings{}, 1.0),
                                 checks::to_estimator_settings(config));
  back.vehicle_id = config.vehicle_id;
  return back;
}

// vehicle_id and config_id name the message; the rest are settings. With
// estimation on, so that the estimator's settings count (changing
// current_estimation turns it off, and its settings go back to defaults).
#define MPCG_EXPECT_SETTING_KEPT(name)                                           \
  if (std::string(#name) != "vehicle_id" && std::string(#name) != "config_id") { \
    GuidanceConfig config;                                                       \
    config.vehicle_id = "v1";                                                    \
    config.current_estimation = true;                                            \
    change(config.name);                                                         \
    EXPECT_EQ(round_trip(config), config) << #name;                              \
  }

TEST(MessageChecks, GuidanceConfigKeepsEveryMemberThroughMpcSettings){
    MPCG_MSG_GUIDANCE_CONFIG_FIELDS(MPCG_EXPECT_SETTING_KEPT)}
#define MPCG_EXPECT_ESTIMATOR_SETTING_KEPT(name)    \
  {                                                 \
    GuidanceConfig config;                          \
    config.vehicle_id = "v1";                       \
    config.current_estimation = true;               \
    change(config.current_estimator.name);          \
    EXPECT_EQ(round_trip(config), config) << #name; \
  }

TEST(MessageChecks, GuidanceConfigKeepsEveryEstimatorSetting){
    MPCG_MSG_CURRENT_ESTIMATOR_CONFIG_FIELDS(MPCG_EXPECT_ESTIMATOR_SETTING_KEPT)}

// Every law a Mission may name must be writable in the references it gives.
TEST(MessageBounds, EveryLawOfAMissionFitsItsReferences) {
  for (GuidanceLaw law :
       {GuidanceLaw::kMpc, GuidanceLaw::kLcf, GuidanceLaw::kIlos, GuidanceLaw::kLos}) {
    Mission mission;
    mission.vehicle_id = "v1";
    mission.guidance_law = law;
    YawRateReference reference;
    reference.vehicle_id = "v1";
    reference.guidance_law = law;
    EXPECT_NO_THROW(dds::validate_bounds(mission)) << guidance::to_string(law);
    EXPECT_NO_THROW(dds::validate_bounds(reference)) << guidance::to_string(law);
  }
  YawRateReference unknown;
  unknown.vehicle_id = "v1";
  unknown.guidance_law = static_cast<GuidanceLaw>(4);
  EXPECT_THROW(dds::validate_bounds(unknown), mpcg::InputError);
}

}  // namespace
}  // namespace mpcg::msg
