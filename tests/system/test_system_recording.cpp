// Nothing lost on an interruption (issue 16, items 5 and 6): the recorder
// streams log.csv (a kill -9 of it in a real-time launch keeps the rows),
// marks a NavState whose seq jumps instead of losing the log, launch,
// record, compare and tune check their inputs and --out before anything
// starts, and an interrupted tuning resumes to the same tables.
// A lock-step recorder that stops for a while loses no row: the loop waits
// for its acknowledgments (process::ReaderPacing).
// DDS domains 210..211, 217..218 and 232 (fixed; see CMakeLists.txt).
#include <signal.h>

#include <chrono>
#include <thread>

#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;

constexpr int kKillDomain = 217;
constexpr int kSeqJumpDomain = 218;
constexpr int kRos2KillDomain = 232;
constexpr int kStoppedRecorderCyclone = 210;
constexpr int kStoppedRecorderFastDds = 211;

/// The pid of the child of `parent` whose command line holds `word` as one
/// argument (the recorder under a launch), or -1.
pid_t child_with_argument(pid_t parent, const std::string& word) {
  for (const fs::directory_entry& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = file_text(entry.path() / "stat");
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(stat.substr(close + 2));
    std::string state;
    pid_t ppid = 0;
    fields >> state >> ppid;
    if (ppid != parent) continue;
    const std::string cmdline = file_text(entry.path() / "cmdline");
    if (cmdline.find(std::string(1, '\0') + word + '\0') != std::string::npos) {
      return static_cast<pid_t>(std::stol(name));
    }
  }
  return -1;
}

std::size_t line_count(const fs::path& file) {
  const std::string text = file_text(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

/// Waits (bounded) until `file` has at least `lines` complete lines.
bool wait_for_lines(const fs::path& file, std::size_t lines, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (line_count(file) >= lines) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

/// A real-time launch (with `extra` flags) whose recorder is killed 12 s into
/// the run: the rows it had are on disk, and `mpcg evaluate` grades them.
void kill_the_recorder_12_s_in(const std::string& name, int domain,
                               const std::vector<std::string>& extra) {
  const fs::path dir = scratch(name);
  const fs::path run_dir = dir / "run";
  std::vector<std::string> argv{
      bin("mpcg"), "launch",         "--dds",     "cyclone", "--domain", std::to_string(domain),
      "--out",     run_dir.string(), "--timeout", "120"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  process::ChildProcess launch("launch", argv, (dir / "launch.out").string());
  // The run has begun when its first row is on disk; 12 s of it later, a crash.
  ASSERT_TRUE(wait_for_lines(run_dir / "log.csv", 2, 60s)) << file_text(dir / "launch.out");
  std::this_thread::sleep_for(12s);
  const pid_t recorder = child_with_argument(launch.pid(), "record");
  ASSERT_GT(recorder, 0) << "no recorder under the launch";
  ASSERT_EQ(::kill(recorder, SIGKILL), 0);
  const std::optional<int> launched = launch.wait_for(60s);
  ASSERT_TRUE(launched.has_value()) << "the launch did not end after its recorder died";
  EXPECT_NE(*launched, 0);

  const std::vector<Row> rows = read_log(run_dir / "log.csv");
  ASSERT_GE(rows.size(), 2u);
  const double last_t = number(rows.back(), "t");
  std::printf("[ %s: recorder killed 12 s into the run: %zu rows, last t = %.3f s ]\n",
              name.c_str(), rows.size(), last_t);
  EXPECT_GE(last_t, 11.0);
  // 8 rows a second (Ts 0.125 s): at most about one second's worth missing.
  EXPECT_GE(rows.size(), 88u);
  EXPECT_FALSE(fs::exists(run_dir / "summary.json"));
  EXPECT_EQ(run("evaluate", {bin("mpcg"), "evaluate", (run_dir / "log.csv").string()},
                dir / "evaluate.out"),
            0)
      << file_text(dir / "evaluate.out");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(Recording, AKilledRecorderLeavesTheRowsItHadInARealTimeLaunch) {
  kill_the_recorder_12_s_in("record-kill", kKillDomain, {});
}

// The ROS 2 profile's recorder (record --ros2 under launch --ros2) streams too.
TEST(Recording, AKilledRos2RecorderLeavesTheRowsItHadInARealTimeLaunch) {
  kill_the_recorder_12_s_in("record-kill-ros2", kRos2KillDomain, {"--ros2"});
}

/// A lock-step launch of the lawnmower on `vendor` whose recorder is
/// stopped (SIGSTOP) for 2 s once it has 200 rows: without pacing the loop
/// runs on at a few hundred samples a second and the recorder, 256 samples
/// behind in under a second, loses rows (measured: 724 and 474 of 1740). With
/// it the loop waits, then catches up: every row is there and answered.
void stop_the_lockstep_recorder_for_2_s(const std::string& vendor, int domain) {
  const fs::path dir = scratch("record-stop-" + vendor);
  const fs::path run_dir = dir / "run";
  process::ChildProcess launch(
      "launch",
      {bin("mpcg"), "launch", "--lockstep", "--dds", vendor, "--domain", std::to_string(domain),
       "--out", run_dir.string(), "--timeout", "200"},
      (dir / "launch.out").string());
  ASSERT_TRUE(wait_for_lines(run_dir / "log.csv", 200, 120s)) << file_text(dir / "launch.out");
  const pid_t recorder = child_with_argument(launch.pid(), "record");
  ASSERT_GT(recorder, 0) << "no recorder under the launch";
  ASSERT_EQ(::kill(recorder, SIGSTOP), 0);
  const std::size_t rows_when_stopped = line_count(run_dir / "log.csv") - 1;
  std::this_thread::sleep_for(2s);
  ASSERT_EQ(::kill(recorder, SIGCONT), 0);
  const std::optional<int> launched = launch.wait_for(180s);
  ASSERT_TRUE(launched.has_value()) << "the launch did not end";
  ASSERT_EQ(*launched, 0) << file_text(dir / "launch.out");

  const std::vector<Row> rows = read_log(run_dir / "log.csv");
  std::size_t marked = 0;
  for (const Row& row : rows) {
    const auto note = row.find("note");  // read_log leaves out an empty last cell
    marked += note == row.end() || note->second.empty() ? 0 : 1;
  }
  std::printf("[ %s: recorder stopped for 2 s at row %zu: %zu rows, %zu marked ]\n", vendor.c_str(),
              rows_when_stopped, rows.size(), marked);
  EXPECT_LT(rows_when_stopped, 1000u) << "stopped too late to matter";
  EXPECT_EQ(rows.size(), 1740u);  // the lawnmower's samples, as without the stop
  EXPECT_EQ(marked, 0u);          // no seq_gap, no no_guidance
  test::expect_lawnmower_summary(run_dir);
  // The stop was felt: a writer of the loop (the first to reach its window's
  // wait) waited, then the readers caught up.
  const std::string loop_logs = file_text(run_dir / "vehicle_sim.log") +
                                file_text(run_dir / "guidance_server.log") +
                                file_text(run_dir / "low_level_controller.log");
  EXPECT_NE(loop_logs.find("have caught up"), std::string::npos) << loop_logs;
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(Recording, AStoppedLockstepRecorderOnCycloneLosesNoRow) {
  stop_the_lockstep_recorder_for_2_s("cyclone", kStoppedRecorderCyclone);
}

TEST(Recording, AStoppedLockstepRecorderOnFastDdsLosesNoRow) {
  stop_the_lockstep_recorder_for_2_s("fastdds", kStoppedRecorderFastDds);
}

// A participant of the test's own plays vehicle, server and controller: one
// NavState's seq jumps 12 ahead, one seq comes again with another time, and
// one sample is sent twice.
TEST(Recording, ASeqJumpAndARepeatedNavStateAreWrittenAndMarked) {
  const fs::path dir = scratch("record-seq");
  process::ChildProcess recorder("recorder",
                                 with_dds({bin("mpcg"), "record", "--out", (dir / "rec").string(),
                                           "--duration", "4.5", "--timeout", "60"},
                                          kSeqJumpDomain),
                                 (dir / "recorder.log").string());
  auto participant = dds::make_participant(dds::Vendor::kCyclone, kSeqJumpDomain);
  auto navs = participant->create_writer<msg::NavState>();
  auto refs = participant->create_writer<msg::YawRateReference>();
  auto commands = participant->create_writer<msg::ActuatorCommand>();
  ASSERT_TRUE(navs.wait_for_readers(1, 30s));
  ASSERT_TRUE(refs.wait_for_readers(1, 30s));
  ASSERT_TRUE(commands.wait_for_readers(1, 30s));
  std::this_thread::sleep_for(1s);  // the recorder's side of the match too (volatile topics)
  const auto send = [&](std::uint64_t seq, double t) {
    msg::NavState nav;
    nav.vehicle_id = "asv-1";
    nav.seq = seq;
    nav.stamp = msg::Time::from_seconds(t);  // simulation time from 0
    nav.x = 0.5 * t;
    nav.u = 0.5;
    navs.write(nav);
    msg::YawRateReference ref;
    ref.vehicle_id = "asv-1";
    ref.seq = seq;
    ref.stamp = nav.stamp;
    ref.active_line = 0;
    ref.solver_status = msg::SolverStatus::kOk;
    ref.r_ref = 0.01;
    refs.write(ref);
    msg::ActuatorCommand command;
    command.vehicle_id = "asv-1";
    command.seq = seq;
    command.stamp = nav.stamp;
    command.mode = msg::ActuatorMode::kTracking;
    commands.write(command);
    std::this_thread::sleep_for(20ms);
  };
  for (int k = 0; k <= 40; ++k) {
    send(k == 20 ? 32 : static_cast<std::uint64_t>(k), 0.125 * k);  // at 2.5 s: seq 32, not 20
    if (k == 10) send(10, 0.125 * k);  // the same sample again: no new row
    if (k == 32) send(25, 3.5);        // seq 25 again, of another time, earlier than 4 s
  }
  const std::optional<int> status = recorder.wait_for(30s);
  ASSERT_TRUE(status.has_value()) << "the recorder did not finish";
  ASSERT_EQ(*status, 0) << file_text(dir / "recorder.log");

  // t = 0 .. 4.5 s: 37 NavStates and seq 25's second one.
  // Marked: 20 seq 32 after 19; 21 seq 21 after 32; 32 seq 32 again (at 4 s);
  // 33 seq 25 again, at 3.5 s.
  const std::vector<Row> rows = read_log(dir / "rec" / "log.csv");
  ASSERT_EQ(rows.size(), 38u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const char* expected = i == 20   ? "seq_gap"
                           : i == 21 ? "seq_back"
                           : i == 32 ? "repeated"
                           : i == 33 ? "repeated+time_back"
                                     : "";
    EXPECT_EQ(rows[i].count("note") ? rows[i].at("note") : "", expected) << "row " << i;
  }
  EXPECT_DOUBLE_EQ(number(rows[20], "t"), 2.5);
  EXPECT_DOUBLE_EQ(number(rows[33], "t"), 3.5);
  EXPECT_DOUBLE_EQ(number(rows[34], "t"), 4.125);
  EXPECT_DOUBLE_EQ(number(rows.back(), "t"), 4.5);
  const nlohmann::json summary = read_json(dir / "rec" / "summary.json");
  EXPECT_EQ(summary["rows"]["written"].get<int>(), 38);
  EXPECT_EQ(summary["rows"]["used"].get<int>(), 37);
  EXPECT_EQ(summary["rows"]["skipped_time_back"].get<int>(), 1);
  EXPECT_EQ(summary["rows"]["resent"].get<int>(), 1);
  EXPECT_EQ(summary["rows"]["marked"]["seq_gap"].get<int>(), 1);
  EXPECT_EQ(summary["rows"]["marked"]["repeated"].get<int>(), 2);
  ASSERT_EQ(run("evaluate", {bin("mpcg"), "evaluate", (dir / "rec" / "log.csv").string()},
                dir / "evaluate.out"),
            0)
      << file_text(dir / "evaluate.out");
  EXPECT_NE(file_text(dir / "evaluate.out").find("1 of 38 rows left out"), std::string::npos)
      << file_text(dir / "evaluate.out");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

struct Refusal {
  std::vector<std::string> argv;
  std::string field;  // the flag the message must name
};

// Bad values and --out: status 2 naming the flag, and nothing started or written.
TEST(Recording, BadValuesAndAnOutHoldingARunAreRefusedBeforeAnythingStarts) {
  const fs::path dir = scratch("record-refusals");
  write_file(dir / "a-file", "not a directory\n");
  fs::create_directories(dir / "old");
  write_file(dir / "old" / "summary.json", "{\"mission_complete\": true}\n");
  write_file(dir / "bad.yaml", "Ts: -1\n");
  const std::string out = (dir / "new").string();
  const std::vector<Refusal> cases = {
      {{"record", "--duration", "-5", "--out", out}, "duration"},
      {{"record", "--timeout", "-1", "--out", out}, "timeout"},
      {{"record", "--out", (dir / "a-file").string()}, "out"},
      {{"record", "--out", (dir / "old").string()}, "out"},
      {{"launch", "--duration", "-5", "--out", out}, "duration"},
      {{"launch", "--timeout", "-1", "--out", out}, "timeout"},
      {{"launch", "--out", (dir / "a-file").string()}, "out"},
      {{"launch", "--out", (dir / "old").string()}, "out"},
      {{"launch", "--dds-vehicle", "rti", "--out", out}, "dds-vehicle"},
      {{"launch", "--config", (dir / "bad.yaml").string(), "--out", out}, "Ts"},
      {{"compare", "surface", "--schemes", "mpc", "pid", "--no-plots", "--out", out}, "schemes"},
  };
  for (const Refusal& c : cases) {
    std::vector<std::string> argv = {bin("mpcg")};
    argv.insert(argv.end(), c.argv.begin(), c.argv.end());
    const fs::path log = dir / "refusal.out";
    fs::remove(log);
    EXPECT_EQ(run("mpcg", argv, log, 60s), 2)
        << c.argv[0] << " " << c.argv[1] << ": " << file_text(log);
    EXPECT_NE(file_text(log).find(c.field), std::string::npos)
        << c.argv[0] << ": " << file_text(log) << " does not name " << c.field;
    EXPECT_EQ(file_text(log).find("filesystem error"), std::string::npos) << file_text(log);
    // Nothing started, nothing written.
    EXPECT_FALSE(fs::exists(fs::path(out) / "mission.log")) << c.argv[1];
    EXPECT_FALSE(fs::exists(fs::path(out) / "mpc")) << c.argv[1];
    EXPECT_FALSE(fs::exists(dir / "old" / "mission.log"));
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// A reduced grid (4 + 2 runs of 60 s) of config/paper-tuning.yaml's form.
constexpr const char* kSmallTuning = R"(scenario:
  preset: paper
  U: 0.5
  current-x: 0.2
  rmax-deg: 20
  Ts: 0.125
  duration: 60
  model: linear
  horizon-mode: acado
  Kd: 1
  Kbeta: 0.001
  Kdint: 0.01
  d0: 0
  beta0: 3.141592653589793
stage1:
  Tp: [5, 10]
  Nsteps: [5, 10]
  initial_conditions:
    - {d0: 5, beta0: 3.141592653589793}
stage2:
  Kd: [0.1, 1]
  Kbeta: [0.001]
  Kdint: [0.01]
  initial_conditions:
    - {d0: 0, beta0: 3.141592653589793}
weights: {}
limits:
  max_abs_d: 100
  max_solver_failures: 0
)";

/// A stage CSV without its time columns (wall and solve times).
std::vector<Row> without_times(const fs::path& file) {
  std::vector<Row> rows = read_log(file);
  for (Row& row : rows) {
    for (const char* key : {"wall_s", "solve_median_ms", "solve_p95_ms", "solve_max_ms"}) {
      row.erase(key);
    }
  }
  return rows;
}

TEST(Recording, AKilledTuningResumesToTheSameTables) {
  const fs::path dir = scratch("tune-resume");
  write_file(dir / "small.yaml", kSmallTuning);
  const std::vector<std::string> tune = {bin("mpcg"), "tune", (dir / "small.yaml").string(),
                                         "--jobs",    "1",    "--no-plot"};
  std::vector<std::string> first = tune;
  first.insert(first.end(), {"--out", (dir / "killed").string()});
  {
    process::ChildProcess killed("tune", first, (dir / "killed.out").string());
    // Two runs kept, then a crash.
    ASSERT_TRUE(wait_for_lines(dir / "killed" / "journal.jsonl", 2, 120s))
        << file_text(dir / "killed.out");
    EXPECT_EQ(killed.kill_now(), 128 + SIGKILL) << "the tuning finished before the kill";
  }
  const std::size_t kept = line_count(dir / "killed" / "journal.jsonl");
  EXPECT_GE(kept, 2u);
  EXPECT_LT(kept, 6u);
  EXPECT_FALSE(fs::exists(dir / "killed" / "stage1.csv"));
  // A new tuning into it is refused: it is resumed instead.
  EXPECT_EQ(run("again", first, dir / "again.out"), 2) << file_text(dir / "again.out");
  ASSERT_EQ(
      run("resume",
          {bin("mpcg"), "tune", "--resume", (dir / "killed").string(), "--jobs", "1", "--no-plot"},
          dir / "resume.out"),
      0)
      << file_text(dir / "resume.out");
  EXPECT_NE(file_text(dir / "resume.out").find("runs resumed"), std::string::npos)
      << file_text(dir / "resume.out");
  std::vector<std::string> whole = tune;
  whole.insert(whole.end(), {"--out", (dir / "whole").string()});
  ASSERT_EQ(run("whole", whole, dir / "whole.out"), 0) << file_text(dir / "whole.out");
  for (const char* table : {"stage1.csv", "stage2.csv"}) {
    const std::vector<Row> resumed = without_times(dir / "killed" / table);
    const std::vector<Row> uninterrupted = without_times(dir / "whole" / table);
    EXPECT_EQ(resumed.size(), std::string(table) == "stage1.csv" ? 4u : 2u) << table;
    EXPECT_EQ(resumed, uninterrupted) << table;
  }
  EXPECT_EQ(file_text(dir / "killed" / "best.yaml"), file_text(dir / "whole" / "best.yaml"));
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
