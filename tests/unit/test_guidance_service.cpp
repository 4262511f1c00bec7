// GuidanceService without any middleware: missions, validation, staleness,
// repeats, resume rule, fleet.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance_service/guidance_service.hpp"
#include "mpcg/guidance_service/resume.hpp"
#include "support/missions.hpp"

namespace mpcg::guidance_service {
namespace {

using test::line_mission;

msg::NavState nav_at(const std::string& id, std::uint64_t seq, double x, double y, double psi) {
  msg::NavState n;
  n.vehicle_id = id;
  n.seq = seq;
  n.stamp = msg::Time::from_seconds(0.125 * static_cast<double>(seq));
  n.x = x;
  n.y = y;
  n.psi = psi;
  n.u = 0.5;
  return n;
}

TEST(GuidanceService, AnswersANavStateWithinTheBound) {
  GuidanceService service;
  ASSERT_TRUE(service.on_mission(line_mission("a")));
  const auto ref = service.on_nav_state(nav_at("a", 3, 1.0, 2.0, 0.0), 0.0);
  ASSERT_TRUE(ref.has_value());
  EXPECT_EQ(ref->seq, 3u);
  EXPECT_EQ(ref->vehicle_id, "a");
  EXPECT_EQ(ref->active_line, 0);
  EXPECT_NEAR(ref->d, 2.0, 1e-12);
  EXPECT_LE(std::abs(ref->r_ref), mpc::MpcSettings{}.r_max);
  EXPECT_LT(ref->r_ref, 0.0);  // left of the line: turn right
  EXPECT_EQ(service.counters().published, 1u);
}

// Every law the Mission topic names is the law that flies: the MPC answers
// with its status and predicted horizon, a baseline (LCF, ILOS, LOS) with a
// heading, NOT_USED and no horizon.
TEST(GuidanceService, ServesEveryLawTheMissionNames) {
  for (const msg::GuidanceLaw law : {msg::GuidanceLaw::kMpc, msg::GuidanceLaw::kLcf,
                                     msg::GuidanceLaw::kIlos, msg::GuidanceLaw::kLos}) {
    SCOPED_TRACE(guidance::to_string(law));
    GuidanceService service;
    msg::Mission mission = line_mission("a");
    mission.guidance_law = law;
    ASSERT_TRUE(service.on_mission(mission));
    const auto ref = service.on_nav_state(nav_at("a", 1, 1.0, 2.0, 0.0), 0.0);
    ASSERT_TRUE(ref.has_value());
    EXPECT_EQ(ref->guidance_law, law);
    if (law == msg::GuidanceLaw::kMpc) {
      EXPECT_TRUE(ref->solver_status == msg::SolverStatus::kOk ||
                  ref->solver_status == msg::SolverStatus::kAcceptable);
      EXPECT_FALSE(ref->horizon.empty());
    } else {
      EXPECT_EQ(ref->solver_status, msg::SolverStatus::kNotUsed);
      EXPECT_TRUE(ref->horizon.empty());
      EXPECT_TRUE(std::isfinite(ref->psi_ref));
    }
  }
}

TEST(GuidanceService, RejectsAndCountsBadInputWithoutLosingState) {
  GuidanceService service;
  ASSERT_TRUE(service.on_mission(line_mission("a")));
  EXPECT_FALSE(service.on_mission(line_mission("b", {})));                // empty
  EXPECT_FALSE(service.on_mission(line_mission("a", {{1, 1}, {1, 1}})));  // one distinct point
  msg::NavState nan = nav_at("a", 1, 0, 0, 0);
  nan.psi = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(service.on_nav_state(nan, 0.0));
  msg::NavState far = nav_at("a", 1, 1e9, 0, 0);
  EXPECT_FALSE(service.on_nav_state(far, 0.0));
  EXPECT_FALSE(service.on_nav_state(nav_at("ghost", 1, 0, 0, 0), 0.0));
  msg::GuidanceConfig config;
  config.vehicle_id = "a";
  config.Tp = -1.0;
  EXPECT_FALSE(service.on_config(config));
  EXPECT_EQ(service.counters().rejected, 6u);
  EXPECT_NE(service.counters().last_problem.find("GuidanceConfig.Tp"), std::string::npos);
  // The good mission survived all that.
  EXPECT_TRUE(service.on_nav_state(nav_at("a", 2, 0, 1, 0), 0.0).has_value());
}

// A GuidanceConfig with Nsteps = 2^31 - 1 passed every check; the next
// NavState then built an NLP of billions of elements (int overflow, gigabytes).
TEST(GuidanceService, RejectsAConfigurationWhoseNlpWouldNotFit) {
  GuidanceService service;
  ASSERT_TRUE(service.on_mission(line_mission("a")));
  msg::GuidanceConfig config;
  config.vehicle_id = "a";
  config.Nsteps = 2147483647;
  EXPECT_FALSE(service.on_config(config));
  config.Nsteps = 200;  // each in its range, 200 * 10 * 3 collocation points in all
  config.elements_per_interval = 10;
  EXPECT_FALSE(service.on_config(config));
  EXPECT_NE(service.counters().last_problem.find("GuidanceConfig.elements_per_interval"),
            std::string::npos);
  // The vehicle keeps the default configuration and gets a real solve
  // (not kFailed: no exception from building an impossible NLP).
  const auto ref = service.on_nav_state(nav_at("a", 0, 0, 3, 0), 0.0);
  ASSERT_TRUE(ref.has_value());
  EXPECT_NE(ref->solver_status, msg::SolverStatus::kFailed);
  EXPECT_EQ(service.counters().solver_failures,
            ref->solver_status == msg::SolverStatus::kOk ||
                    ref->solver_status == msg::SolverStatus::kAcceptable
                ? 0u
                : 1u);
}

TEST(GuidanceService, RepeatsGetTheSameReferenceWithoutANewSolve) {
  GuidanceService service;
  service.on_mission(line_mission("a"));
  const auto first = service.on_nav_state(nav_at("a", 0, 0, 3, 0), 0.0);
  const auto again = service.on_nav_state(nav_at("a", 0, 0, 3, 0), 0.01);
  ASSERT_TRUE(first && again);
  EXPECT_EQ(*first, *again);
}

TEST(GuidanceService, ALateNavStateIsDroppedNotTakenForARestart) {
  GuidanceService service;
  service.on_mission(line_mission("a", {{0, 0}, {20, 0}, {20, 5}, {0, 5}}));
  // On the second line (the resume rule picks it from the position).
  ASSERT_EQ(service.on_nav_state(nav_at("a", 200, 20.0, 2.0, 1.57), 0.0)->active_line, 1);
  ASSERT_TRUE(service.on_nav_state(nav_at("a", 201, 20.0, 2.1, 1.57), 0.1).has_value());
  // seq 199, overtaken on the way: no answer, counted, nothing restarted.
  EXPECT_FALSE(service.on_nav_state(nav_at("a", 199, 20.0, 1.9, 1.57), 0.2).has_value());
  EXPECT_EQ(service.counters().late, 1u);
  EXPECT_EQ(service.counters().rejected, 1u);
  const auto next = service.on_nav_state(nav_at("a", 202, 20.0, 2.2, 1.57), 0.3);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->active_line, 1);
  EXPECT_GT(next->d_int, 0.0);  // still integrating: the guidance was not restarted
  // More than kLateWindow (128) behind: a restarted source. Answered, and
  // guidance restarts at the line nearest the vehicle.
  const auto restarted = service.on_nav_state(nav_at("a", 0, 1.0, 0.5, 0.0), 0.4);
  ASSERT_TRUE(restarted.has_value());
  EXPECT_EQ(restarted->active_line, 0);
}

TEST(GuidanceService, AClockStepIsNotTimeThatPassed) {
  // Two sessions see the same samples; one source's clock steps +60 s, then
  // back 90 s. The integral of d must be the same for both.
  GuidanceService steady, stepped;
  steady.on_mission(line_mission("a"));
  stepped.on_mission(line_mission("a"));
  double d_int_steady = 0.0, d_int_stepped = 0.0;
  for (std::uint64_t k = 0; k < 12; ++k) {
    msg::NavState nav = nav_at("a", k, 0.5 * 0.125 * static_cast<double>(k), 1.0, 0.0);
    const auto a = steady.on_nav_state(nav, 0.125 * static_cast<double>(k));
    const double offset = k >= 4 ? (k >= 8 ? -30.0 : 60.0) : 0.0;
    nav.stamp = msg::Time::from_seconds(nav.stamp.seconds() + offset);
    const auto b = stepped.on_nav_state(nav, 0.125 * static_cast<double>(k));
    ASSERT_TRUE(a && b);
    d_int_steady = a->d_int;
    d_int_stepped = b->d_int;
  }
  EXPECT_NEAR(d_int_steady, 11 * 0.125 * 1.0, 1e-9);  // d = 1 m for 11 steps of Ts
  EXPECT_NEAR(d_int_stepped, d_int_steady, 1e-9);
  EXPECT_EQ(stepped.counters().clock_steps, 2u);
  EXPECT_EQ(steady.counters().clock_steps, 0u);
}

GuidanceServiceOptions stale_after(double seconds) {
  GuidanceServiceOptions options;
  options.stale_after = seconds;
  return options;
}

/// Vehicle "a" on a line mission, its NavState seq 0 answered at 10 s.
void answer_first_nav_at_ten(GuidanceService& service) {
  service.on_mission(line_mission("a"));
  service.on_nav_state(nav_at("a", 0, 0, 3, 0), 10.0);
}

TEST(GuidanceService, StaleNavigationGivesASafeReference) {
  GuidanceService service(stale_after(0.5));
  answer_first_nav_at_ten(service);
  EXPECT_TRUE(service.stale_references(10.4).empty());
  const auto stale = service.stale_references(10.6);
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0].solver_status, msg::SolverStatus::kStaleNav);
  EXPECT_EQ(stale[0].r_ref, 0.0);
  EXPECT_EQ(service.counters().deadline_misses, 1u);
  EXPECT_TRUE(service.degraded());
  const auto back = service.on_nav_state(nav_at("a", 1, 0.1, 3, 0), 10.7);
  ASSERT_TRUE(back.has_value());
  EXPECT_NE(back->solver_status, msg::SolverStatus::kStaleNav);
}

TEST(GuidanceService, RepeatsKeepTheVehicleAlive) {
  // Lock-step: an unanswered NavState comes again every few ms; that is a
  // sign of life, however long ago its seq first arrived.
  GuidanceService service(stale_after(0.5));
  answer_first_nav_at_ten(service);
  service.on_nav_state(nav_at("a", 0, 0, 3, 0), 10.4);
  EXPECT_TRUE(service.stale_references(10.8).empty());
  EXPECT_EQ(service.stale_references(11.0).size(), 1u);
}

TEST(GuidanceService, SolverLimitsComeFromTheConfiguration) {
  GuidanceService service;
  service.on_mission(line_mission("a"));
  msg::GuidanceConfig config;
  config.vehicle_id = "a";
  config.config_id = 1;
  const auto bad = [&](auto change, const std::string& field) {
    msg::GuidanceConfig c = config;
    change(c);
    const std::uint64_t before = service.counters().rejected;
    EXPECT_FALSE(service.on_config(c)) << field;
    EXPECT_EQ(service.counters().rejected, before + 1) << field;
    EXPECT_NE(service.counters().last_problem.find(field + ":"), std::string::npos)
        << service.counters().last_problem;
  };
  bad([](msg::GuidanceConfig& c) { c.tol = -1e-6; }, "GuidanceConfig.tol");
  bad([](msg::GuidanceConfig& c) { c.tol = std::numeric_limits<double>::quiet_NaN(); },
      "GuidanceConfig.tol");
  bad([](msg::GuidanceConfig& c) { c.acceptable_tol = 0.0; }, "GuidanceConfig.acceptable_tol");
  bad([](msg::GuidanceConfig& c) { c.max_iter = 0; }, "GuidanceConfig.max_iter");
  bad([](msg::GuidanceConfig& c) { c.max_solve_time = 0.0; }, "GuidanceConfig.max_solve_time");
  bad([](msg::GuidanceConfig& c) { c.d_int_zone = -1.0; }, "GuidanceConfig.d_int_zone");
  // The defaults: a cold first solve takes several iterations.
  const auto first = service.on_nav_state(nav_at("a", 0, 0, 3, 0.5), 0.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_GT(first->iterations, 1);
  config.max_iter = 1;
  ASSERT_TRUE(service.on_config(config));
  for (std::uint64_t seq = 1; seq <= 5; ++seq) {
    const auto ref = service.on_nav_state(nav_at("a", seq, 0, 3, 0.5), 0.0);
    ASSERT_TRUE(ref.has_value());
    EXPECT_EQ(ref->iterations, 1) << "seq " << seq;
    EXPECT_LE(std::abs(ref->r_ref), config.r_max);
  }
  EXPECT_GT(service.counters().solver_failures, 0u);  // one iteration does not converge
}

TEST(GuidanceService, MissionCompleteIsIdle) {
  GuidanceService service;
  service.on_mission(line_mission("a", {{0, 0}, {10, 0}}));
  const auto ref = service.on_nav_state(nav_at("a", 0, 11, 0, 0), 0.0);
  ASSERT_TRUE(ref.has_value());
  EXPECT_TRUE(ref->mission_complete);
  EXPECT_EQ(ref->solver_status, msg::SolverStatus::kIdle);
  EXPECT_EQ(ref->r_ref, 0.0);
}

// Issue 17, item 4: one NavState 890 m away 0.4 s later neither completes
// a one-line mission nor skips a leg; it is refused, counted and named.
TEST(GuidanceService, AnImplausibleJumpNeitherCompletesNorSwitchesLegs) {
  GuidanceService service;
  service.on_mission(line_mission("a", {{0, 0}, {50, 0}}));
  for (std::uint64_t seq = 0; seq < 8; ++seq) {
    ASSERT_TRUE(
        service.on_nav_state(nav_at("a", seq, 0.0625 * static_cast<double>(seq), 1.0, 0.0), 0.0));
  }
  // seq 10 (0.375 s after seq 7): past the end of the only line.
  EXPECT_FALSE(service.on_nav_state(nav_at("a", 10, 890.0, 1.0, 0.0), 0.0));
  EXPECT_EQ(service.counters().rejected, 1u);
  EXPECT_NE(service.counters().last_problem.find("NavState.x, NavState.y: 889.6 m"),
            std::string::npos)
      << service.counters().last_problem;
  const auto next = service.on_nav_state(nav_at("a", 11, 0.7, 1.0, 0.0), 0.0);
  ASSERT_TRUE(next.has_value());
  EXPECT_FALSE(next->mission_complete);
  EXPECT_NE(next->solver_status, msg::SolverStatus::kIdle);

  // On a lawnmower, a jump onto the next leg does not switch to it.
  GuidanceService lawnmower;
  lawnmower.on_mission(line_mission("b", {{0, 0}, {20, 0}, {20, 5}, {0, 5}}));
  ASSERT_EQ(lawnmower.on_nav_state(nav_at("b", 0, 2.0, 0.5, 0.0), 0.0)->active_line, 0);
  EXPECT_FALSE(lawnmower.on_nav_state(nav_at("b", 1, 19.9, 4.0, 1.57), 0.0));
  EXPECT_EQ(lawnmower.on_nav_state(nav_at("b", 2, 2.1, 0.5, 0.0), 0.0)->active_line, 0);
}

// A vehicle reported at a new place sample after consistent sample has
// really moved (a navigation reset): the 8th is answered from there.
TEST(GuidanceService, AConfirmedMoveIsTakenAfterEightSamples) {
  GuidanceService service;
  service.on_mission(line_mission("a", {{0, 0}, {50, 0}}));
  ASSERT_TRUE(service.on_nav_state(nav_at("a", 0, 1.0, 1.0, 0.0), 0.0));
  for (std::uint64_t seq = 1; seq < 8; ++seq) {
    EXPECT_FALSE(service.on_nav_state(nav_at("a", seq, 30.0, 1.0, 0.0), 0.0)) << seq;
  }
  const auto moved = service.on_nav_state(nav_at("a", 8, 30.0, 1.0, 0.0), 0.0);
  ASSERT_TRUE(moved.has_value());
  EXPECT_EQ(moved->active_line, 0);
  EXPECT_NEAR(moved->d, 1.0, 1e-9);
  EXPECT_EQ(service.counters().rejected, 7u);
}

TEST(GuidanceService, ResumesOnTheLineNearestTheVehicle) {
  GuidanceService service;
  // A restarted server: the first mission it sees, the vehicle on line 2.
  service.on_mission(line_mission("a", {{0, 0}, {20, 0}, {20, 5}, {0, 5}}));
  const auto ref = service.on_nav_state(nav_at("a", 100, 10, 5.2, 3.1), 0.0);
  ASSERT_TRUE(ref.has_value());
  EXPECT_EQ(ref->active_line, 2);
  // A new mission for the same vehicle starts at its line 0.
  msg::Mission next = line_mission("a", {{0, 0}, {20, 0}, {20, 5}, {0, 5}});
  next.mission_id = 2;
  service.on_mission(next);
  EXPECT_EQ(service.on_nav_state(nav_at("a", 101, 10, 5.2, 3.1), 0.0)->active_line, 0);
}

// The state file carries the MPC's d_int on the active leg: a restarted
// server's first reference has the predecessor's d_int (a fresh one starts at
// 0), through the file's text. A file of format 1 (the leg only) is still
// read; a current estimate whose covariance is none is refused naming the
// flag.
TEST(GuidanceService, AStateFileCarriesDIntAcrossARestart) {
  GuidanceService before;
  before.on_mission(line_mission("a"));
  std::uint64_t seq = 1;
  for (; seq <= 40; ++seq) {
    before.on_nav_state(nav_at("a", seq, 0.0625 * static_cast<double>(seq), 0.3, 0.0), 0.0);
  }
  const std::vector<VehicleProgress> saved = before.progress();
  ASSERT_EQ(saved.size(), 1u);
  EXPECT_NEAR(saved[0].stamp, 0.125 * 40, 1e-12);
  ASSERT_GT(std::abs(saved[0].d_int), 0.1);  // 5 s at d = 0.3 m: about 1.5 m s
  const msg::NavState next = nav_at("a", seq + 8, 0.0625 * static_cast<double>(seq + 8), 0.3, 0.0);

  GuidanceService restarted;
  restarted.resume(parse_progress(progress_text(saved), "state-file"));
  restarted.on_mission(line_mission("a"));
  const auto first = restarted.on_nav_state(next, 0.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_DOUBLE_EQ(first->d_int, saved[0].d_int);

  GuidanceService fresh;
  fresh.on_mission(line_mission("a"));
  EXPECT_EQ(fresh.on_nav_state(next, 0.0)->d_int, 0.0);

  const std::string leg_only =
      R"({"format": "mpcg guidance_server progress 1", "vehicles": [)"
      R"({"vehicle_id": "a", "mission_id": 1, "segment": 2, "complete": false}]})";
  const std::vector<VehicleProgress> old = parse_progress(leg_only, "state-file");
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].segment, 2u);
  EXPECT_EQ(old[0].stamp, 0.0);
  EXPECT_FALSE(old[0].current.has_value());

  VehicleProgress bad = saved[0];
  bad.current = CurrentProgress{0.1, 0.1, 1e-4, 1e-4, 1e-3, 40};  // |cov_xy| > sigma_x sigma_y
  try {
    parse_progress(progress_text({bad}), "state-file");
    ADD_FAILURE() << "a covariance that is none was read";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "state-file");
    EXPECT_NE(std::string(error.what()).find("covariance"), std::string::npos) << error.what();
  }
}

// Issue 17, item 5: an out-and-back mission, the vehicle on its way back
// (segment 2), 1.5 m from the outbound line and 2.5 m from its own. The
// nearest-line rule takes the outbound leg; a state file's progress keeps it
// on the way back.
TEST(GuidanceService, AStateFileResumesTheActiveLegNotTheNearestOne) {
  const std::vector<msg::Point2> out_and_back = {{0, 0}, {50, 0}, {50, 4}, {0, 4}};
  const msg::NavState coming_back = nav_at("a", 500, 30.0, 1.5, 3.14);
  GuidanceService fresh;
  fresh.on_mission(line_mission("a", out_and_back));
  EXPECT_EQ(fresh.on_nav_state(coming_back, 0.0)->active_line, 0);

  GuidanceService before;
  before.resume({{"a", 1, 2, false}});
  before.on_mission(line_mission("a", out_and_back));
  ASSERT_EQ(before.on_nav_state(coming_back, 0.0)->active_line, 2);
  const std::vector<VehicleProgress> saved = before.progress();
  ASSERT_EQ(saved.size(), 1u);
  EXPECT_TRUE(saved[0].same_leg(VehicleProgress{"a", 1, 2, false}));

  // Through the file's text, as a restarted server reads it.
  GuidanceService restarted;
  restarted.resume(parse_progress(progress_text(saved), "state-file"));
  restarted.on_mission(line_mission("a", out_and_back));
  EXPECT_EQ(restarted.on_nav_state(coming_back, 0.0)->active_line, 2);

  // Another mission id: the progress is not its; a completed one stays idle.
  GuidanceService other;
  other.resume({{"a", 7, 2, false}, {"b", 1, 0, true}});
  other.on_mission(line_mission("a", out_and_back));
  EXPECT_EQ(other.on_nav_state(coming_back, 0.0)->active_line, 0);
  other.on_mission(line_mission("b", out_and_back));
  const auto idle = other.on_nav_state(nav_at("b", 3, 1.0, 0.0, 0.0), 0.0);
  ASSERT_TRUE(idle.has_value());
  EXPECT_TRUE(idle->mission_complete);
  EXPECT_EQ(idle->solver_status, msg::SolverStatus::kIdle);
}

// Issue 17, item 5 for a server that starts late (a standby, or a restart
// beside one): another server's last reference (transient-local) says where
// the vehicle is in its mission. Heard before the mission or after it, as
// long as the session has answered nothing, it is where the session starts:
// the way back, not the nearest (outbound) line, and that server's d_int.
// After the first answer the session computes its own.
TEST(GuidanceService, AnotherServersReferenceIsWhereALateServerStarts) {
  const std::vector<msg::Point2> out_and_back = {{0, 0}, {50, 0}, {50, 4}, {0, 4}};
  GuidanceService primary;
  primary.resume({{"a", 1, 2, false}});
  primary.on_mission(line_mission("a", out_and_back));
  std::optional<msg::YawRateReference> heard;
  for (std::uint64_t seq = 500; seq < 540; ++seq) {
    heard =
        primary.on_nav_state(nav_at("a", seq, 30.0 - 0.0625 * double(seq - 500), 1.5, 3.14), 0.0);
  }
  ASSERT_TRUE(heard.has_value());
  ASSERT_EQ(heard->active_line, 2);
  ASSERT_GT(std::abs(heard->d_int), 1.0);  // 5 s at 2.5 m from the line
  const msg::NavState next = nav_at("a", 541, 27.4, 1.5, 3.14);

  GuidanceService fresh;
  fresh.on_mission(line_mission("a", out_and_back));
  EXPECT_EQ(fresh.on_nav_state(next, 0.0)->active_line, 0) << "the nearest line, wrongly";

  GuidanceService before_mission;
  EXPECT_TRUE(before_mission.on_peer_reference(*heard));
  before_mission.on_mission(line_mission("a", out_and_back));
  const auto first = before_mission.on_nav_state(next, 0.0);
  EXPECT_EQ(first->active_line, 2);
  EXPECT_DOUBLE_EQ(first->d_int, heard->d_int);

  GuidanceService after_mission;
  after_mission.on_mission(line_mission("a", out_and_back));
  EXPECT_TRUE(after_mission.on_peer_reference(*heard));
  EXPECT_EQ(after_mission.on_nav_state(next, 0.0)->active_line, 2);
  // Answered: a later reference of another leg (or its own, echoed) is not taken.
  msg::YawRateReference outbound = *heard;
  outbound.active_line = 0;
  outbound.stamp = next.stamp;
  EXPECT_FALSE(after_mission.on_peer_reference(outbound));
  EXPECT_EQ(after_mission.on_nav_state(nav_at("a", 542, 27.34, 1.5, 3.14), 0.0)->active_line, 2);

  // Heard only after its first answers, on the nearest (wrong) line, with
  // a silence of the vehicle between (a guessed segment stays a guess): the
  // other server's reference for a sample it answered puts it right; its
  // own reference (the same segment) changes nothing.
  GuidanceService guessed;
  guessed.on_mission(line_mission("a", out_and_back));
  ASSERT_EQ(guessed.on_nav_state(next, 0.0)->active_line, 0);
  EXPECT_FALSE(guessed.stale_references(1.0).empty()) << "silent for 1 s";
  const msg::NavState back = nav_at("a", 542, 27.34, 1.5, 3.14);
  const auto guess = guessed.on_nav_state(back, 1.1);
  ASSERT_EQ(guess->active_line, 0);
  EXPECT_FALSE(guessed.on_peer_reference(*guess)) << "its own";
  msg::YawRateReference for_back = *heard;
  for_back.seq = back.seq;
  for_back.stamp = back.stamp;
  msg::YawRateReference for_an_older_unanswered_sample = for_back;
  for_an_older_unanswered_sample.seq = next.seq - 3;  // before its first answer
  EXPECT_FALSE(guessed.on_peer_reference(for_an_older_unanswered_sample));
  EXPECT_TRUE(guessed.on_peer_reference(for_back));
  EXPECT_EQ(guessed.on_nav_state(nav_at("a", 543, 27.28, 1.5, 3.14), 1.2)->active_line, 2);

  // The other server answers faster: its reference names a sample newer
  // than any this one answered. While guessing that is taken too; once the
  // guess window is over, it is not.
  GuidanceService slower;
  slower.on_mission(line_mission("a", out_and_back));
  ASSERT_EQ(slower.on_nav_state(next, 0.0)->active_line, 0);
  msg::YawRateReference ahead = for_back;  // seq 542, not answered here yet
  EXPECT_TRUE(slower.on_peer_reference(ahead));
  EXPECT_EQ(slower.on_nav_state(back, 0.1)->active_line, 2);
  GuidanceService settled;
  settled.on_mission(line_mission("a", out_and_back));
  std::uint64_t seq = next.seq;
  for (std::size_t i = 0; i < 40; ++i, ++seq) {  // past the guess window (32 answers)
    ASSERT_EQ(
        settled
            .on_nav_state(nav_at("a", seq, 27.4 - 0.0625 * double(i), 1.5, 3.14), 0.125 * double(i))
            ->active_line,
        0);
  }
  ahead.seq = seq;
  EXPECT_FALSE(settled.on_peer_reference(ahead));

  // Another mission's reference is not this mission's progress; a state
  // file newer than the reference wins, an older one loses.
  GuidanceService other_mission;
  msg::YawRateReference foreign = *heard;
  foreign.mission_id = 7;
  other_mission.on_peer_reference(foreign);
  other_mission.on_mission(line_mission("a", out_and_back));
  EXPECT_EQ(other_mission.on_nav_state(next, 0.0)->active_line, 0);
  VehicleProgress newer{"a", 1, 1, false};
  newer.stamp = heard->stamp.seconds() + 1.0;
  GuidanceService newer_file;
  newer_file.resume({newer});
  EXPECT_FALSE(newer_file.on_peer_reference(*heard));
  newer_file.on_mission(line_mission("a", out_and_back));
  EXPECT_EQ(newer_file.on_nav_state(next, 0.0)->active_line, 1);
  VehicleProgress older = newer;
  older.stamp = heard->stamp.seconds() - 1.0;
  GuidanceService older_file;
  older_file.resume({older});
  EXPECT_TRUE(older_file.on_peer_reference(*heard));
  older_file.on_mission(line_mission("a", out_and_back));
  EXPECT_EQ(older_file.on_nav_state(next, 0.0)->active_line, 2);
}

// The other server's current estimate comes with its reference: the late
// server's estimator goes on from it (its fix count carried), not from none.
TEST(GuidanceService, AnotherServersEstimateIsTheLateServersPrior) {
  GuidanceServiceOptions options;
  options.estimator_defaults = navigation::CurrentEstimatorSettings{};
  GuidanceService primary(options);
  primary.on_mission(line_mission("a"));
  std::optional<msg::YawRateReference> heard;
  for (std::uint64_t seq = 1; seq <= 80; ++seq) {
    heard = primary.on_nav_state(nav_at("a", seq, 0.0625 * double(seq), 0.3, 0.0), 0.0);
  }
  const std::optional<msg::CurrentEstimate> estimate = primary.current_estimate("a");
  ASSERT_TRUE(heard && estimate);
  ASSERT_GT(estimate->samples, 10);
  const msg::NavState next = nav_at("a", 81, 0.0625 * 81, 0.3, 0.0);

  GuidanceService late(options);
  late.on_peer_estimate(*estimate);
  ASSERT_TRUE(late.on_peer_reference(*heard));
  late.on_mission(line_mission("a"));
  ASSERT_TRUE(late.on_nav_state(next, 0.0).has_value());
  EXPECT_EQ(late.current_estimate("a")->samples, estimate->samples + 1);

  GuidanceService fresh(options);
  fresh.on_mission(line_mission("a"));
  fresh.on_nav_state(next, 0.0);
  EXPECT_EQ(fresh.current_estimate("a")->samples, 1);

  msg::CurrentEstimate bad = *estimate;
  bad.cov_xy = 10.0 * bad.sigma_x * bad.sigma_y + 1.0;  // no covariance
  GuidanceService refused(options);
  refused.on_peer_estimate(bad);
  refused.on_peer_reference(*heard);
  refused.on_mission(line_mission("a"));
  refused.on_nav_state(next, 0.0);
  EXPECT_EQ(refused.current_estimate("a")->samples, 1);
}

TEST(GuidanceService, ABadStateFileIsNamed) {
  for (const char* text : {"", "{}", "{\"format\": \"other\"}",
                           "{\"format\": \"mpcg guidance_server progress 1\", \"vehicles\": "
                           "[{\"vehicle_id\": 3}]}"}) {
    SCOPED_TRACE(text);
    try {
      parse_progress(text, "state-file");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& error) {
      EXPECT_EQ(error.field(), "state-file");
    }
  }
}

TEST(GuidanceService, ServesAFleetByKey) {
  GuidanceService service;
  service.on_mission(line_mission("a"));
  service.on_mission(line_mission("b", {{0, 0}, {0, 50}}));
  const auto a = service.on_nav_state(nav_at("a", 0, 0, 1, 0), 0.0);
  const auto b = service.on_nav_state(nav_at("b", 0, 1, 0, 1.5707963267948966), 0.0);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(a->d, 1.0, 1e-12);
  EXPECT_NEAR(b->d, -1.0, 1e-12);
  EXPECT_EQ(service.vehicle_ids().size(), 2u);
}

TEST(NearestLine, TiesGoToTheEarlierLine) {
  const std::vector<path::Line> lines = path::lines_from_waypoints({{0, 0}, {10, 0}, {10, 10}});
  EXPECT_EQ(nearest_line(lines, {10, 0}), 0u);
  EXPECT_EQ(nearest_line(lines, {11, 6}), 1u);
  EXPECT_EQ(nearest_line(lines, {2, 0}, 1), 1u);
}

}  // namespace
}  // namespace mpcg::guidance_service
