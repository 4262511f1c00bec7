// process::MatchWatch: when an endpoint that discovery shows a counterpart
// for, but that stays unmatched, is due to be recreated.
#include <gtest/gtest.h>

#include "mpcg/process/match_watch.hpp"

namespace mpcg::process {
namespace {

using Names = std::vector<std::string>;

EndpointSeen seen(const std::string& name, std::uint32_t discovered, std::uint32_t matched) {
  return EndpointSeen{name, discovered, matched};
}

TEST(MatchWatch, DueAfterTheBoundOfDiscoveredButUnmatched) {
  MatchWatch watch(5.0);
  EXPECT_EQ(watch.due(0.0, {seen("reader refs", 1, 0)}), Names{});
  EXPECT_EQ(watch.due(4.9, {seen("reader refs", 1, 0)}), Names{});
  EXPECT_EQ(watch.due(5.0, {seen("reader refs", 1, 0)}), Names{"reader refs"});
  EXPECT_EQ(watch.recoveries(), 1u);
}

TEST(MatchWatch, MatchedOrUndiscoveredIsNeverDue) {
  MatchWatch watch(1.0);
  for (double t = 0.0; t < 100.0; t += 0.5) {
    // No peer at all (nothing to match), and a peer matched.
    EXPECT_EQ(watch.due(t, {seen("reader a", 0, 0), seen("writer b", 2, 2)}), Names{});
  }
  EXPECT_EQ(watch.recoveries(), 0u);
}

TEST(MatchWatch, AMatchBeforeTheBoundResetsTheTimer) {
  MatchWatch watch(5.0);
  watch.due(0.0, {seen("w", 1, 0)});
  watch.due(4.0, {seen("w", 1, 1)});                      // matched: reset
  EXPECT_EQ(watch.due(6.0, {seen("w", 2, 1)}), Names{});  // a second peer, unmatched since 6
  EXPECT_EQ(watch.due(10.9, {seen("w", 2, 1)}), Names{});
  EXPECT_EQ(watch.due(11.0, {seen("w", 2, 1)}), Names{"w"});
}

TEST(MatchWatch, BacksOffWhileThePeerNeverMatches) {
  MatchWatch watch(2.0);
  std::vector<double> when;
  for (int step = 0; step <= 100 * 10; ++step) {
    const double t = step * 0.1;
    if (!watch.due(t, {seen("r", 1, 0)}).empty()) when.push_back(t);
  }
  // Due at 2, then 4, 8, 16, 16, ... s later: 2, 6, 14, 30, 46, 62, 78, 94.
  const std::vector<double> expected = {2, 6, 14, 30, 46, 62, 78, 94};
  ASSERT_EQ(when.size(), expected.size());
  for (std::size_t i = 0; i < when.size(); ++i) EXPECT_NEAR(when[i], expected[i], 1e-9) << i;
  EXPECT_EQ(watch.recoveries(), expected.size());
}

TEST(MatchWatch, EachEndpointHasItsOwnTimerAndAGoneOneIsForgotten) {
  MatchWatch watch(3.0);
  watch.due(0.0, {seen("a", 1, 0)});
  EXPECT_EQ(watch.due(1.0, {seen("a", 1, 0), seen("b", 1, 0)}), Names{});
  EXPECT_EQ(watch.due(3.0, {seen("a", 1, 0), seen("b", 1, 0)}), Names{"a"});
  EXPECT_EQ(watch.due(4.0, {seen("a", 1, 0), seen("b", 1, 0)}), Names{"b"});
  // "a" leaves and comes back unmatched: timed from its return.
  watch.due(5.0, {seen("b", 1, 1)});
  EXPECT_EQ(watch.due(6.0, {seen("a", 1, 0)}), Names{});
  EXPECT_EQ(watch.due(8.9, {seen("a", 1, 0)}), Names{});
  EXPECT_EQ(watch.due(9.0, {seen("a", 1, 0)}), Names{"a"});
  EXPECT_EQ(watch.recoveries(), 3u);
}

TEST(UnmatchedPeers, OnlyALoopParticipantWithoutEndpointsAndWithoutANamesake) {
  const std::vector<PeerSeen> peers = {
      {"a", "vehicle_sim", 0},           // alone without endpoints: the stall
      {"b", "guidance_server", 3},       // ours, matched
      {"c", "guidance_server", 0},       // another system's, beside ours
      {"d", "security_probe", 0},        // not a loop participant
      {"e", "low_level_controller", 2},  // matched
      {"f", "mpcg-record", 0}};          // this process's own name: not needed
  const std::vector<EndpointSeen> seen = unmatched_peers(peers, "mpcg-record");
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0].name, "a");
  EXPECT_EQ(seen[0].matched, 0u);
  EXPECT_EQ(seen[1].name, "b");
  EXPECT_EQ(seen[1].matched, 1u);
  EXPECT_EQ(seen[2].name, "c");
  EXPECT_EQ(seen[2].matched, 1u);
  EXPECT_EQ(seen[3].name, "e");
  EXPECT_EQ(seen[3].matched, 1u);
  for (const EndpointSeen& e : seen) EXPECT_EQ(e.discovered, 1u);
}

}  // namespace
}  // namespace mpcg::process
