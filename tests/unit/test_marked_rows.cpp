// A recorder's log.csv (simulation::LogCsvWriter with the `note` column)
// read back, the rows usable_rows leaves out of the indices, and the run
// directory rule (prepare_run_directory).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mpcg/common/files.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "support/field_of.hpp"
#include "support/fresh_directory.hpp"

namespace mpcg::simulation {
namespace {

namespace fs = std::filesystem;

LogRow row_at(double t, const std::string& note) {
  LogRow row;
  row.t = t;
  row.d = 0.5 * t;
  row.solver_status = "solved";
  row.reference_source = "optimal";
  row.note = note;
  return row;
}

TEST(MarkedRows, NotesComeBackAndTheMarkedRowsAreLeftOut) {
  const fs::path dir = test::fresh_directory("mpcg-marked-rows-", std::to_string(::getpid()));
  {
    LogCsvWriter writer(dir / "log.csv", false, true);
    for (const LogRow& row : {row_at(0.0, ""), row_at(0.125, ""), row_at(0.25, "seq_gap"),
                              row_at(0.375, "no_guidance"), row_at(0.25, "repeated+time_back"),
                              row_at(0.5, "repeated"), row_at(0.5, ""), row_at(0.625, "")}) {
      writer.write(row);
    }
    writer.flush();
    EXPECT_EQ(writer.rows(), 8u);
  }
  const std::vector<LogRow> all = read_log_csv(dir / "log.csv");
  ASSERT_EQ(all.size(), 8u);
  EXPECT_EQ(all[2].note, "seq_gap");
  EXPECT_EQ(all[4].note, "repeated+time_back");
  EXPECT_EQ(all[0].note, "");
  SkippedRows skipped;
  const std::vector<LogRow> used = usable_rows(all, &skipped);
  // Left out: the no_guidance row, the 0.25 s repeat, the second 0.5 s row.
  EXPECT_EQ(skipped.no_guidance, 1u);
  EXPECT_EQ(skipped.time_back, 2u);
  ASSERT_EQ(used.size(), 5u);
  const double expected[] = {0.0, 0.125, 0.25, 0.5, 0.625};
  for (std::size_t i = 0; i < used.size(); ++i) EXPECT_EQ(used[i].t, expected[i]) << i;
  EXPECT_EQ(used[3].note, "repeated");  // a repeat later in time is a real sample
  fs::remove_all(dir);
}

TEST(MarkedRows, ARunDirectoryHoldingResultsOrNamingAFileIsRefusedNamingTheFlag) {
  const fs::path dir = test::fresh_directory("mpcg-run-dir-", std::to_string(::getpid()));
  std::ofstream(dir / "file") << "x\n";
  EXPECT_EQ(test::field_of([&] { prepare_run_directory(dir / "file", "out"); }), "out");
  fs::create_directories(dir / "old");
  std::ofstream(dir / "old" / "summary.json") << "{}\n";
  EXPECT_EQ(test::field_of([&] { prepare_run_directory(dir / "old", "out"); }), "out");
  // Other files (a test's own logs) do not make a run.
  std::ofstream(dir / "recorder.log") << "x\n";
  prepare_run_directory(dir, "out");
  prepare_run_directory(dir / "a" / "b", "out");
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
  mpcg::write_file_atomically(dir / "a" / "s.json", "{\"x\": 1}\n");
  EXPECT_FALSE(fs::exists(dir / "a" / "s.json.partial"));
  std::ifstream in(dir / "a" / "s.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "{\"x\": 1}\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::simulation
