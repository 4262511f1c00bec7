// FaultChannel: each fault on its own, the counts, the clock jumps, the
// fault window and the seed.
#include <gtest/gtest.h>

#include <cmath>

#include "mpcg/common/input_error.hpp"
#include "mpcg/faults/fault_channel.hpp"
#include "support/fault_mix.hpp"

namespace mpcg::faults {
namespace {

msg::NavState nav(std::uint64_t seq) {
  msg::NavState n;
  n.vehicle_id = "a";
  n.seq = seq;
  n.stamp = msg::Time::from_seconds(1000.0 + 0.125 * static_cast<double>(seq));
  return n;
}

// Sends n messages every 0.125 s and collects what comes out, polling every 5 ms.
std::vector<msg::NavState> pass(FaultChannel<msg::NavState>& channel, int n, double extra = 2.0) {
  std::vector<msg::NavState> out;
  const double end = 0.125 * n + extra;
  int sent = 0;
  for (int step = 0; step * 0.005 <= end; ++step) {
    const double now = step * 0.005;
    if (sent < n && now + 1e-12 >= 0.125 * sent)
      channel.send(nav(static_cast<std::uint64_t>(sent++)), now);
    for (auto& m : channel.receive(now)) out.push_back(m);
  }
  return out;
}

TEST(FaultChannel, WithoutFaultsPassesEverythingAtOnceInOrder) {
  FaultChannel<msg::NavState> channel({});
  channel.send(nav(0), 0.0);
  channel.send(nav(1), 0.0);
  const auto out = channel.receive(0.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].seq, 0u);
  EXPECT_EQ(out[1].seq, 1u);
  EXPECT_EQ(out[1], nav(1));
  EXPECT_EQ(channel.counts().delivered, 2u);
  EXPECT_EQ(channel.counts().out_of_order, 0u);
}

TEST(FaultChannel, DropsAboutTheAskedFraction) {
  FaultSettings s;
  s.drop = 0.3;
  s.seed = 7;
  FaultChannel<msg::NavState> channel(s);
  const auto out = pass(channel, 4000);
  const auto& c = channel.counts();
  EXPECT_EQ(c.sent, 4000u);
  EXPECT_EQ(c.dropped + c.delivered, 4000u);
  EXPECT_EQ(out.size(), c.delivered);
  // Binomial(4000, 0.3): sd 29; 5 sd either side.
  EXPECT_NEAR(static_cast<double>(c.dropped), 1200.0, 145.0);
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_LT(out[i - 1].seq, out[i].seq);
}

TEST(FaultChannel, DelaysWithinTheRange) {
  FaultSettings s;
  s.delay_probability = 1.0;
  s.delay_min = 0.05;
  s.delay_max = 0.3;
  FaultChannel<msg::NavState> channel(s);
  channel.send(nav(0), 0.0);
  EXPECT_TRUE(channel.receive(0.049).empty());
  std::vector<msg::NavState> out;
  for (double now = 0.05; now <= 0.3 + 1e-9; now += 0.001) {
    for (auto& m : channel.receive(now)) out.push_back(m);
  }
  EXPECT_EQ(out.size(), 1u);
  EXPECT_GE(channel.counts().max_delay, 0.05);
  EXPECT_LE(channel.counts().max_delay, 0.3 + 1e-9);
  EXPECT_EQ(channel.counts().delayed, 1u);
}

TEST(FaultChannel, RandomDelaysLongerThanTsReorder) {
  FaultSettings s;
  s.delay_probability = 0.5;
  s.delay_max = 0.4;
  FaultChannel<msg::NavState> channel(s);
  const auto out = pass(channel, 400);
  EXPECT_EQ(out.size(), 400u);
  EXPECT_GT(channel.counts().out_of_order, 20u);
  EXPECT_EQ(channel.in_flight(), 0u);
}

TEST(FaultChannel, DuplicatesAreExactCopies) {
  FaultSettings s;
  s.duplicate = 1.0;
  FaultChannel<msg::NavState> channel(s);
  channel.send(nav(5), 0.0);
  const auto out = channel.receive(0.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], out[1]);
  EXPECT_EQ(channel.counts().duplicated, 1u);
}

TEST(FaultChannel, AHeldMessageIsOvertakenByTheNextOnes) {
  FaultSettings s;
  s.reorder_probability = 1.0;
  s.reorder_window = 1;
  s.start = 0.0;
  s.stop = 0.1;  // only the first message is held
  FaultChannel<msg::NavState> channel(s);
  channel.send(nav(0), 0.0);
  EXPECT_TRUE(channel.receive(0.0).empty());
  channel.send(nav(1), 0.125);
  const auto out = channel.receive(0.125);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].seq, 1u);
  EXPECT_EQ(out[1].seq, 0u);
  EXPECT_EQ(channel.counts().held, 1u);
  EXPECT_EQ(channel.counts().out_of_order, 1u);
}

TEST(FaultChannel, AHeldMessageComesOutAfterTheHoldTimeout) {
  FaultSettings s;
  s.reorder_probability = 1.0;
  s.reorder_window = 3;
  s.hold_timeout = 0.5;
  FaultChannel<msg::NavState> channel(s);
  channel.send(nav(0), 0.0);
  EXPECT_TRUE(channel.receive(0.49).empty());
  EXPECT_EQ(channel.receive(0.5).size(), 1u);
}

TEST(FaultChannel, ClockJumpsShiftEveryLaterStamp) {
  FaultSettings s;
  s.clock_jumps = {{1.0, 30.0}, {2.0, -45.0}};
  s.stop = 0.0;  // no other fault: jumps apply regardless of the window
  FaultChannel<msg::NavState> channel(s);
  channel.send(nav(0), 0.5);
  channel.send(nav(1), 1.0);
  channel.send(nav(2), 2.5);
  const auto out = channel.receive(3.0);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out[0].stamp.seconds(), nav(0).stamp.seconds(), 1e-6);
  EXPECT_NEAR(out[1].stamp.seconds(), nav(1).stamp.seconds() + 30.0, 1e-6);
  EXPECT_NEAR(out[2].stamp.seconds(), nav(2).stamp.seconds() - 15.0, 1e-6);
  EXPECT_EQ(channel.counts().clock_jumps, 2u);
  EXPECT_DOUBLE_EQ(channel.counts().clock_offset, -15.0);
}

TEST(FaultChannel, FaultsOnlyInsideTheWindow) {
  FaultSettings s;
  s.drop = 1.0;
  s.start = 1.0;
  s.stop = 2.0;
  FaultChannel<msg::NavState> channel(s);
  const auto out = pass(channel, 24);       // 0 .. 2.875 s
  EXPECT_EQ(channel.counts().dropped, 8u);  // 1.0, 1.125, ..., 1.875
  EXPECT_EQ(out.size(), 16u);
}

TEST(FaultChannel, TheSameSeedGivesTheSameFaults) {
  FaultSettings s = test::lossy_mix(42, 0.3, 0.1, 3);
  s.duplicate = 0.1;
  FaultChannel<msg::NavState> a(s), b(s);
  const auto out_a = pass(a, 500), out_b = pass(b, 500);
  ASSERT_EQ(out_a.size(), out_b.size());
  for (std::size_t i = 0; i < out_a.size(); ++i) EXPECT_EQ(out_a[i].seq, out_b[i].seq);
  s.seed = 43;
  FaultChannel<msg::NavState> c(s);
  const auto out_c = pass(c, 500);
  std::vector<std::uint64_t> seqs_a, seqs_c;
  for (const auto& m : out_a) seqs_a.push_back(m.seq);
  for (const auto& m : out_c) seqs_c.push_back(m.seq);
  EXPECT_NE(seqs_a, seqs_c);
}

TEST(FaultChannel, BadSettingsNameTheField) {
  FaultSettings s;
  s.drop = 1.5;
  try {
    FaultChannel<msg::NavState> channel(s);
    FAIL() << "accepted drop = 1.5";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "drop");
  }
  s.drop = 0.0;
  s.delay_min = 0.2;
  s.delay_max = 0.1;
  EXPECT_THROW(validate(s), InputError);
  EXPECT_EQ(parse_clock_jumps("20:+30,40:-15").size(), 2u);
  EXPECT_DOUBLE_EQ(parse_clock_jumps("20:+30,40:-15")[1].offset, -15.0);
  EXPECT_THROW(parse_clock_jumps("20+30"), InputError);
  EXPECT_THROW(parse_clock_jumps("x:1"), InputError);
}

}  // namespace
}  // namespace mpcg::faults
