// The hot standby's view of the other reference writers (process/standby.hpp).
#include <gtest/gtest.h>

#include "mpcg/process/standby.hpp"

namespace mpcg::process {
namespace {

dds::DiscoveredWriter writer(long strength, bool exclusive = true) {
  return dds::DiscoveredWriter{"mpcg/yaw_rate_reference", exclusive, strength,
                               "0102030405060708090a0b0c"};
}

TEST(StandbyPeers, GroupsTheExclusiveWritersAgainstTheOwnStrength) {
  const StandbyPeers p =
      standby_peers({writer(10), writer(5), writer(5), writer(2), writer(50, false)}, 5);
  EXPECT_EQ(p.own_strength, 5);
  EXPECT_EQ(p.equal, 2u);
  EXPECT_EQ(p.stronger, 1u);
  EXPECT_EQ(p.weaker, 1u);
  EXPECT_EQ(p.strongest, 10);  // the shared writer of 50 does not count
}

TEST(StandbyPeers, DescribesTheRole) {
  EXPECT_EQ(describe_standby("gs", standby_peers({writer(10)}, 5)),
            "gs: standby (strength 5), primary at strength 10: its references are used until it "
            "stops");
  EXPECT_EQ(describe_standby("gs", standby_peers({writer(5)}, 10)),
            "gs: primary (strength 10), 1 standby(s)");
  EXPECT_EQ(describe_standby("gs", standby_peers({}, 0)),
            "gs: no other guidance server on this domain");
  // A tie wins over the other roles: there is no standby then.
  const std::string tie = describe_standby("gs", standby_peers({writer(10), writer(5)}, 5));
  EXPECT_EQ(tie.find("gs: 1 other guidance server(s) publish references at the same strength 5"),
            0u)
      << tie;
}

TEST(TiedStrongest, OnlyATieAtTheTopCounts) {
  EXPECT_FALSE(tied_strongest({writer(10), writer(5), writer(5)}).has_value());
  EXPECT_FALSE(tied_strongest({writer(3), writer(3, false)}).has_value());
  EXPECT_FALSE(tied_strongest({}).has_value());
  const auto tie = tied_strongest({writer(5), writer(7), writer(7), writer(7)});
  ASSERT_TRUE(tie.has_value());
  EXPECT_EQ(tie->strength, 7);
  EXPECT_EQ(tie->writers, 3u);
}

}  // namespace
}  // namespace mpcg::process
