// Exclusive ownership on both vendors and across them (hot standby,
// docs/reliability.md): a reader takes the strongest live writer's samples
// only, hands over to the next one when that writer is deleted or its
// process dies (liveliness), and an ownership kind that differs does not
// match and is reported as an incompatible QoS (policy "ownership").
// Domains 220, 221, 222 and 105, one per test.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <set>
#include <thread>

#include "dds_test_util.hpp"
#include "mpcg/process/child_process.hpp"

namespace mpcg::dds::test {
namespace {

/// What a reader received, in order: the writer (by r_ref) of each sample.
struct Received {
  std::vector<msg::YawRateReference> samples;

  void take_from(Reader<msg::YawRateReference>& reader) {
    for (auto& s : reader.take()) samples.push_back(std::move(s));
  }
  /// How many samples of the writer whose r_ref is `r` came after index `from`.
  std::size_t count(double r, std::size_t from = 0) const {
    return static_cast<std::size_t>(std::count_if(samples.begin() + static_cast<long>(from),
                                                  samples.end(),
                                                  [&](const auto& s) { return s.r_ref == r; }));
  }
};

QosProfile deep(QosProfile qos, long strength = 0) {
  qos.history_depth = 64;  // keep every sample of a burst
  qos.ownership_strength = strength;
  return qos;
}

msg::YawRateReference reference(double r_ref, std::uint64_t seq) {
  msg::YawRateReference ref;
  ref.vehicle_id = "asv-1";
  ref.r_ref = r_ref;
  ref.seq = seq;
  return ref;
}

constexpr double kStrong = 10.0;
constexpr double kWeak = 5.0;
constexpr double kStronger = 20.0;

/// Both writers write one sample a round for `rounds` rounds, the strong
/// one first; then each reader holds `rounds` samples of the strong writer
/// and none of the weak one after the strong one's first.
void write_rounds(Writer<msg::YawRateReference>& strong, double strong_r,
                  Writer<msg::YawRateReference>& weak, double weak_r, int rounds,
                  std::uint64_t& seq) {
  for (int i = 0; i < rounds; ++i, ++seq) {
    strong.write(reference(strong_r, seq));
    weak.write(reference(weak_r, seq));
    std::this_thread::sleep_for(5ms);
  }
}

void drain(std::vector<Reader<msg::YawRateReference>*> readers, std::vector<Received*> got,
           std::chrono::milliseconds settle) {
  const auto end = std::chrono::steady_clock::now() + settle;
  while (std::chrono::steady_clock::now() < end) {
    for (std::size_t i = 0; i < readers.size(); ++i) got[i]->take_from(*readers[i]);
    std::this_thread::sleep_for(5ms);
  }
}

/// The writer's first sample, alone, taken by every reader: it owns the
/// instance from then on. (Before it, a weaker writer's sample that
/// arrives first is taken: there is no owner yet.)
void take_ownership(Writer<msg::YawRateReference>& writer,
                    std::vector<Reader<msg::YawRateReference>*> readers) {
  writer.write(reference(-1.0, 0));
  for (auto* reader : readers) {
    ASSERT_TRUE(reader->wait_for_data(kDataTimeout));
    reader->take();
  }
}

// One Cyclone and one Fast DDS reader; the strong writer on Cyclone, the weak
// one on Fast DDS; then the strong one deleted; then a stronger one on Fast
// DDS. Each reader, after the owner's first sample, gets the owner's only.
TEST(DdsOwnership, StrongestWriterWinsAndHandsOverOnDeletion) {
  constexpr int kDomain = 220;
  constexpr int kRounds = 40;
  auto cyclone = make_participant(Vendor::kCyclone, kDomain);
  auto fastdds = make_participant(Vendor::kFastDds, kDomain);
  const QosProfile qos = deep(cyclone->default_qos(MessageType::kYawRateReference));
  ASSERT_EQ(qos.ownership, Ownership::kExclusive);  // the default profile
  auto cyclone_reader = cyclone->create_reader<msg::YawRateReference>(qos);
  auto fastdds_reader = fastdds->create_reader<msg::YawRateReference>(qos);
  Received on_cyclone, on_fastdds;
  std::vector<Reader<msg::YawRateReference>*> readers{&cyclone_reader, &fastdds_reader};
  std::vector<Received*> got{&on_cyclone, &on_fastdds};
  auto name = [&](const Received* r) { return r == &on_cyclone ? "cyclone" : "fastdds"; };
  std::uint64_t seq = 0;

  auto strong = cyclone->create_writer<msg::YawRateReference>(deep(qos, 10));
  auto weak = fastdds->create_writer<msg::YawRateReference>(deep(qos, 5));
  for (auto* reader : readers) ASSERT_TRUE(reader->wait_for_writers(2, kMatchTimeout));
  ASSERT_TRUE(strong.wait_for_readers(2, kMatchTimeout));
  ASSERT_TRUE(weak.wait_for_readers(2, kMatchTimeout));
  std::this_thread::sleep_for(300ms);  // both sides matched (docs/dds.md, volatile topics)
  take_ownership(strong, readers);
  write_rounds(strong, kStrong, weak, kWeak, kRounds, seq);
  drain(readers, got, 500ms);
  for (const Received* r : got) {
    EXPECT_EQ(r->count(kStrong), static_cast<std::size_t>(kRounds)) << name(r);
    EXPECT_EQ(r->count(kWeak), 0u) << name(r);
  }

  // The owner goes: the weak writer's samples are taken, on both vendors
  // (Fast DDS misses a Cyclone writer's deletion and hands over when its
  // liveliness lease, 0.25 s, runs out).
  strong = Writer<msg::YawRateReference>();
  on_cyclone = Received{};
  on_fastdds = Received{};
  for (int i = 0; i < 100; ++i, ++seq) {  // 1 s
    weak.write(reference(kWeak, seq));
    drain(readers, got, 10ms);
  }
  for (const Received* r : got) {
    EXPECT_GE(r->count(kWeak), 50u) << "the weak writer's samples after the strong one went";
  }

  // A stronger writer appears: it takes over at once.
  auto stronger = fastdds->create_writer<msg::YawRateReference>(deep(qos, 20));
  for (auto* reader : readers) ASSERT_TRUE(reader->wait_for_writers(2, kMatchTimeout));
  ASSERT_TRUE(stronger.wait_for_readers(2, kMatchTimeout));
  std::this_thread::sleep_for(300ms);
  take_ownership(stronger, readers);
  on_cyclone = Received{};
  on_fastdds = Received{};
  write_rounds(stronger, kStronger, weak, kWeak, kRounds, seq);
  drain(readers, got, 500ms);
  for (const Received* r : got) {
    EXPECT_EQ(r->count(kStronger), static_cast<std::size_t>(kRounds)) << name(r);
    EXPECT_EQ(r->count(kWeak), 0u) << name(r);
  }
}

/// The seqs a reader got from the peers, in arrival order.
struct SeqLog {
  std::vector<std::pair<std::uint64_t, double>> got;  // seq, r_ref
  void take_from(Reader<msg::YawRateReference>& reader) {
    for (const auto& s : reader.take()) got.emplace_back(s.seq, s.r_ref);
  }
  std::size_t longest_gap() const {
    std::size_t gap = 0;
    for (std::size_t i = 1; i < got.size(); ++i) {
      if (got[i].first > got[i - 1].first) {
        gap = std::max<std::size_t>(gap, got[i].first - got[i - 1].first - 1);
      }
    }
    return gap;
  }
  std::size_t from(double r_ref) const {
    return static_cast<std::size_t>(
        std::count_if(got.begin(), got.end(), [&](const auto& g) { return g.second == r_ref; }));
  }
  std::size_t repeats() const {
    std::size_t n = 0;
    for (std::size_t i = 1; i < got.size(); ++i) n += got[i].first <= got[i - 1].first;
    return n;
  }
};

// Two peer processes write the same seq every Ts = 0.125 s, strength 10 and
// 5, on different vendors; SIGKILL of the strong one: each reader (Cyclone
// and Fast DDS) misses at most 2 samples and then gets the weak one's
// (Cyclone readers notice the lease, 0.2 s; Fast DDS readers only the
// deadline, 0.3 s). While both live, one sample per seq, the strong one's
// (within the Fast DDS bound below). Both vendor orders.
TEST(DdsOwnership, LivelinessLossOfTheStrongestHandsOverWithinTwoSamples) {
  constexpr int kDomain = 221;
  const std::string peer = MPCG_OWNERSHIP_PEER;
  for (const auto& [strong_vendor, weak_vendor] : {std::pair{Vendor::kCyclone, Vendor::kFastDds},
                                                   std::pair{Vendor::kFastDds, Vendor::kCyclone}}) {
    SCOPED_TRACE(std::string("strong on ") + to_string(strong_vendor));
    auto cyclone = make_participant(Vendor::kCyclone, kDomain);
    auto fastdds = make_participant(Vendor::kFastDds, kDomain);
    const QosProfile qos = deep(cyclone->default_qos(MessageType::kYawRateReference));
    auto cyclone_reader = cyclone->create_reader<msg::YawRateReference>(qos);
    auto fastdds_reader = fastdds->create_reader<msg::YawRateReference>(qos);
    process::ChildProcess strong("strong",
                                 {peer, to_string(strong_vendor), std::to_string(kDomain), "10"});
    process::ChildProcess weak("weak",
                               {peer, to_string(weak_vendor), std::to_string(kDomain), "5"});
    for (auto* reader : {&cyclone_reader, &fastdds_reader}) {
      ASSERT_TRUE(detail::poll_until([&] { return reader->status().alive_writers == 2; }, 10s));
    }
    std::this_thread::sleep_for(500ms);
    cyclone_reader.take();
    fastdds_reader.take();
    SeqLog both_cyclone, both_fastdds;
    auto collect = [&](SeqLog& on_cyclone, SeqLog& on_fastdds, std::chrono::milliseconds span) {
      const auto end = std::chrono::steady_clock::now() + span;
      while (std::chrono::steady_clock::now() < end) {
        on_cyclone.take_from(cyclone_reader);
        on_fastdds.take_from(fastdds_reader);
        std::this_thread::sleep_for(5ms);
      }
    };
    collect(both_cyclone, both_fastdds, 3s);
    for (const SeqLog* log : {&both_cyclone, &both_fastdds}) {
      EXPECT_GE(log->got.size(), 20u);  // 24 periods in 3 s
      EXPECT_EQ(log->longest_gap(), 0u);
    }
    // Cyclone: the strong writer's samples only, one per seq.
    EXPECT_EQ(both_cyclone.repeats(), 0u) << "two samples for one seq";
    EXPECT_EQ(both_cyclone.from(0.005), 0u);
    // Fast DDS 2.9 now and then takes the weak writer's for a few samples
    // (1-4 seen) while the strong one lives, and the strong one's again after
    // (docs/reliability.md, "Standby"): bounded here, not excluded.
    EXPECT_LE(both_fastdds.repeats(), 2u);
    EXPECT_LE(4 * both_fastdds.from(0.005), both_fastdds.got.size()) << "most from the strong one";

    ASSERT_FALSE(both_cyclone.got.empty());
    ASSERT_FALSE(both_fastdds.got.empty());
    // From the last sample before the kill on: the handover only.
    SeqLog after_cyclone, after_fastdds;
    after_cyclone.got.push_back(both_cyclone.got.back());
    after_fastdds.got.push_back(both_fastdds.got.back());
    strong.kill_now();
    collect(after_cyclone, after_fastdds, 2s);
    for (const SeqLog* log : {&after_cyclone, &after_fastdds}) {
      EXPECT_LE(log->longest_gap(), 2u) << "samples without a reference at the handover";
      EXPECT_EQ(log->repeats(), 0u);
      ASSERT_FALSE(log->got.empty());
      EXPECT_EQ(log->got.back().second, 0.005) << "the weak writer took over";
      std::printf("[ measured ] strong on %s, reader %s: longest gap %zu samples\n",
                  to_string(strong_vendor), log == &after_cyclone ? "cyclone" : "fastdds",
                  log->longest_gap());
    }
    weak.stop();
  }
}

// A Cyclone participant recreated in place (the recovery from the secure
// cross-vendor stall, docs/security.md) with its exclusive reference writer,
// as in a lock-step run (no deadline): a Fast DDS reader takes the new
// writer's samples. Fast DDS keeps the deleted writer as a ghost until the
// participant's lease (4 s) ends and, between writers of one strength, the
// one with the smaller GUID as the owner; the first participant is the
// largest of several GUID draws and a successor the first draw below, so
// the first recreation is heard at once (a larger GUID would fail half of
// the runs), and every one within the lease. Domain 105.
TEST(DdsOwnership, AFastDdsReaderTakesARecreatedCycloneWritersSamples) {
  constexpr int kDomain = 105;
  constexpr int kRecreations = 4;
  QosTiming lockstep;
  lockstep.deadline_periods = 0.0;  // mpcg --lockstep
  ParticipantOptions options;
  options.timing = lockstep;
  auto recreate = std::make_shared<std::atomic<bool>>(false);
  ParticipantOptions recreated = options;
  recreated.peer_watch = [recreate](const std::vector<DiscoveredPeer>&) {
    return recreate->exchange(false);
  };
  auto cyclone = make_participant(Vendor::kCyclone, kDomain, recreated);
  auto fastdds = make_participant(Vendor::kFastDds, kDomain, options);
  const QosProfile qos = deep(cyclone->default_qos(MessageType::kYawRateReference));
  ASSERT_EQ(qos.deadline, 0.0);
  auto writer = cyclone->create_writer<msg::YawRateReference>(qos);
  auto reader = fastdds->create_reader<msg::YawRateReference>(qos);
  ASSERT_TRUE(reader.wait_for_writers(1, kMatchTimeout));
  ASSERT_TRUE(writer.wait_for_readers(1, kMatchTimeout));
  std::uint64_t seq = 0;
  // Writes a sample of `round` every 10 ms until the reader takes one, at
  // most 8 s; returns how long that took in s (8 on timeout).
  auto first_of_round = [&](double round) {
    const auto start = std::chrono::steady_clock::now();
    const auto since = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    while (since() < 8.0) {
      writer.write(reference(round, ++seq));
      std::this_thread::sleep_for(10ms);
      for (const auto& s : reader.take()) {
        if (s.r_ref == round) return since();
      }
    }
    return 8.0;
  };
  // The GUID prefixes of the reference writers the Fast DDS side knows.
  auto known_writers = [&] {
    std::set<std::string> prefixes;
    for (const auto& w : fastdds->discovered_writers(kTopicYawRateReference))
      prefixes.insert(w.participant);
    return prefixes;
  };
  ASSERT_LT(first_of_round(0.0), 5.0) << "no sample before any recreation";
  const std::set<std::string> first = known_writers();
  ASSERT_EQ(first.size(), 1u);
  for (int i = 1; i <= kRecreations; ++i) {
    const std::uint64_t before = cyclone->recreations();
    recreate->store(true);
    ASSERT_TRUE(detail::poll_until([&] { return cyclone->recreations() > before; }, 5s));
    const double took = first_of_round(static_cast<double>(i));
    std::printf("[ measured ] recreation %d: first sample of the new writer after %.2f s\n", i,
                took);
    EXPECT_LT(took, 6.0) << "recreation " << i << ": longer than the lease (4 s)";
    if (i == 1) {
      // The draw itself: the successor's GUID is below its ghost's, as
      // hex strings of equal length compare like the GUIDs' bytes. (Fast
      // DDS then usually takes its samples at once, but in about 1 run in
      // 25 only after the ghost's lease: docs/security.md.)
      std::set<std::string> now = known_writers();
      for (const std::string& prefix : first) now.erase(prefix);
      ASSERT_EQ(now.size(), 1u) << "the successor's writer is not discovered";
      EXPECT_LT(*now.begin(), *first.begin())
          << "the first successor's GUID is not below its ghost's";
      std::printf("[ measured ] ghost %s, successor %s\n", first.begin()->c_str(),
                  now.begin()->c_str());
    }
  }
}

// A shared-ownership reader beside an exclusive writer (and the other way):
// no match, and each side reports an incompatible QoS naming "ownership".
// Discovery shows the other participant's writer with its kind and strength.
TEST(DdsOwnership, OwnershipKindMismatchIsReportedAndDiscoveryShowsStrength) {
  constexpr int kDomain = 222;
  for (const auto& [writer_vendor, reader_vendor] :
       {std::pair{Vendor::kCyclone, Vendor::kCyclone},
        std::pair{Vendor::kFastDds, Vendor::kFastDds},
        std::pair{Vendor::kCyclone, Vendor::kFastDds},
        std::pair{Vendor::kFastDds, Vendor::kCyclone}}) {
    SCOPED_TRACE(std::string(to_string(writer_vendor)) + " -> " + to_string(reader_vendor));
    auto subscriber = make_participant(reader_vendor, kDomain);
    auto publisher = make_participant(writer_vendor, kDomain);
    QosProfile exclusive = publisher->default_qos(MessageType::kYawRateReference);
    exclusive.ownership_strength = 7;
    QosProfile shared = exclusive;
    shared.ownership = Ownership::kShared;
    auto reader = subscriber->create_reader<msg::YawRateReference>(shared);
    auto writer = publisher->create_writer<msg::YawRateReference>(exclusive);
    EXPECT_TRUE(detail::poll_until(
        [&] {
          return reader.status().incompatible_qos > 0 && writer.status().incompatible_qos > 0;
        },
        kMatchTimeout));
    EXPECT_EQ(reader.matched_writers(), 0u);
    EXPECT_EQ(reader.status().last_incompatible_policy, "ownership");
    EXPECT_EQ(writer.status().last_incompatible_policy, "ownership");

    std::vector<DiscoveredWriter> seen;
    EXPECT_TRUE(detail::poll_until(
        [&] {
          seen = subscriber->discovered_writers(kTopicYawRateReference);
          return !seen.empty();
        },
        kMatchTimeout));
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_TRUE(seen[0].exclusive);
    EXPECT_EQ(seen[0].strength, 7);
    EXPECT_EQ(seen[0].participant.size(), 24u);
    EXPECT_TRUE(publisher->discovered_writers(kTopicYawRateReference).empty())
        << "a participant's own writers are not listed";
    EXPECT_TRUE(subscriber->discovered_writers(kTopicNavState).empty());
  }
}

}  // namespace
}  // namespace mpcg::dds::test
