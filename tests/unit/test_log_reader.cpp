// read_log_csv: a log.csv back into LogRows, and the errors naming the row
// and column of a bad cell.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "mpcg/simulation/run_output.hpp"
#include "support/field_of.hpp"

namespace {

using mpcg::simulation::LogRow;
using mpcg::simulation::read_log_csv;
using mpcg::test::field_of;

std::filesystem::path write_log(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(file) << text;
  return file;
}

const char* kHeader = "t,s,d,r_ref,r,line,iterations,fix,fix_x\n";

TEST(ReadLogCsv, ReadsTheColumnsByName) {
  const auto file = write_log("good.csv", std::string(kHeader) +
                                              "0.125,1.5,-0.25,0.1,0.05,2,17,1,3.5\n"
                                              "0.25,2,0,0,0,2,,0,nan\n");
  const std::vector<LogRow> rows = read_log_csv(file);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].t, 0.125);
  EXPECT_EQ(rows[0].s, 1.5);
  EXPECT_EQ(rows[0].d, -0.25);
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[0].iterations, 17);
  EXPECT_EQ(rows[0].fix, 1);
  EXPECT_EQ(rows[0].fix_x, 3.5);
  EXPECT_EQ(rows[1].iterations, 0);  // empty optional cell: the default
  EXPECT_TRUE(std::isnan(rows[1].fix_x));
}

// Found by fuzz_log_csv: "nan" (or 1e300) in an int column was cast to int,
// which is undefined behaviour.
TEST(ReadLogCsv, IntColumnsMustHoldWholeNumbers) {
  const std::string row = "0,0,0,0,0,0,";
  EXPECT_EQ(field_of([&] { read_log_csv(write_log("a.csv", kHeader + row + "nan,0,0\n")); }),
            "row 1, column 'iterations'");
  EXPECT_EQ(field_of([&] { read_log_csv(write_log("b.csv", kHeader + row + "1e300,0,0\n")); }),
            "row 1, column 'iterations'");
  EXPECT_EQ(field_of([&] { read_log_csv(write_log("c.csv", kHeader + row + "3,inf,0\n")); }),
            "row 1, column 'fix'");
  EXPECT_EQ(field_of([&] { read_log_csv(write_log("d.csv", kHeader + row + "3,0.5,0\n")); }),
            "row 1, column 'fix'");
}

TEST(ReadLogCsv, MissingRequiredColumnIsNamed) {
  EXPECT_EQ(field_of([] { read_log_csv(write_log("e.csv", "t,s,d,r_ref,r\n0,0,0,0,0\n")); }),
            "column 'line'");
}

}  // namespace
