// The report directory never mixes two runs; a process's last log line is what the runner quotes when it fails.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "report_directory.h"
#include "temp_path.h"

namespace csb::scenario {
namespace {

namespace fs = std::filesystem;

std::string FreshDir(const std::string& name) {
  const std::string d = csb::test::TempPath("report_dir_" + name);
  fs::remove_all(d);
  return d;
}

TEST(ReportDirectory, AMissingDirectoryIsCreated) {
  const std::string d = FreshDir("missing") + "/nested";
  std::string error;
  EXPECT_TRUE(PrepareReportDirectory(d, false, &error)) << error;
  EXPECT_TRUE(fs::is_directory(d));
}

TEST(ReportDirectory, ADirectoryHoldingAnEarlierRunIsRefusedWithoutOverwrite) {
  const std::string d = FreshDir("earlier");
  fs::create_directories(d);
  std::ofstream(d + "/metrics.json") << "{}";
  std::string error;
  EXPECT_FALSE(PrepareReportDirectory(d, false, &error));
  EXPECT_NE(error.find("--overwrite"), std::string::npos) << error;
  EXPECT_TRUE(fs::exists(d + "/metrics.json"));
}

TEST(ReportDirectory, OverwriteRemovesTheRunsFilesAndNothingElse) {
  const std::string d = FreshDir("overwrite");
  fs::create_directories(d);
  for (const char* f : {"metrics.json", "timeseries.csv", "speed.png", "controller.log", "run.lcmlog", "notes.txt"})
    std::ofstream(d + "/" + f) << "old";
  std::string error;
  ASSERT_TRUE(PrepareReportDirectory(d, true, &error)) << error;
  for (const char* f : {"metrics.json", "timeseries.csv", "speed.png", "controller.log", "run.lcmlog"})
    EXPECT_FALSE(fs::exists(d + "/" + f)) << f;
  EXPECT_TRUE(fs::exists(d + "/notes.txt"));
}

TEST(ReportDirectory, AFileInThePlaceOfTheDirectoryIsRefused) {
  const std::string d = FreshDir("file");
  std::ofstream(d) << "x";
  std::string error;
  EXPECT_FALSE(PrepareReportDirectory(d, true, &error));
}

TEST(ReportDirectory, TheLastLogLineSkipsTrailingBlankLines) {
  const std::string f = FreshDir("log") + ".log";
  std::ofstream(f) << "starting\nfault_proxy: --drop: 2 is not in [0, 1]\n"
                    << "Run with --help for more information.\n\n  \n";
  EXPECT_EQ(LastLogLine(f), "fault_proxy: --drop: 2 is not in [0, 1]");
  EXPECT_EQ(LastLogLine(f + ".missing"), "");
}

}  // namespace
}  // namespace csb::scenario
