// Helpers of the tests that run the built executables (tests/system,
// tests/security): paths of the executables, a scratch directory per test,
// log.csv and JSON reading, and children that are always ended.
// Needs MPCG_BIN_DIR, the directory of the built executables.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mpcg/process/child_process.hpp"

namespace mpcg::test {

namespace fs = std::filesystem;

inline std::string bin(const std::string& name) {
  return (fs::path(MPCG_BIN_DIR) / name).string();
}

/// A fresh directory for one test (removed first if left from a former run).
inline fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mpcg-system-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

using Row = std::map<std::string, std::string>;

inline std::vector<Row> read_log(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream head(line);
  for (std::string cell; std::getline(head, cell, ',');) header.push_back(cell);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    Row row;
    std::size_t i = 0;
    for (std::string cell; std::getline(cells, cell, ',') && i < header.size(); ++i) {
      row[header[i]] = cell;
    }
    rows.push_back(row);
  }
  return rows;
}

inline double number(const Row& row, const std::string& key) {
  return std::stod(row.at(key));
}

inline nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

inline void write_file(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

/// Runs a command to its end (bounded); its exit status, or -1 on timeout.
inline int run(const std::string& name, const std::vector<std::string>& argv, const fs::path& log,
               std::chrono::seconds timeout = std::chrono::seconds(240)) {
  process::ChildProcess child(name, argv, log.string());
  const std::optional<int> status = child.wait_for(timeout);
  if (!status) {
    child.stop();
    return -1;
  }
  return *status;
}

inline std::string file_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `mpcg launch --lockstep` on `domain`, writing to `out` within 200 s, with
/// `flags` added; run to its end with its output in `log`. Its exit status.
inline int launch_lockstep(const fs::path& out, int domain, const std::vector<std::string>& flags,
                           const fs::path& log) {
  std::vector<std::string> argv = {
      bin("mpcg"), "launch",     "--lockstep", "--domain", std::to_string(domain),
      "--out",     out.string(), "--timeout",  "200"};
  argv.insert(argv.end(), flags.begin(), flags.end());
  return run("launch", argv, log);
}

/// The recorder's summary in `dir` of a run of the default 4-leg lawnmower:
/// the mission complete and every segment visited.
inline void expect_lawnmower_summary(const fs::path& dir) {
  const nlohmann::json summary = read_json(dir / "summary.json");
  EXPECT_TRUE(summary["mission_complete"].get<bool>());
  // 4 legs and 6 quarter circles: the semicircles between the legs leave
  // nothing of the cross legs (their length is twice the turn radius).
  EXPECT_EQ(summary["legs"].size(), 10u);
}

}  // namespace mpcg::test
