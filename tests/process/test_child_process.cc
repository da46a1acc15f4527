// ChildProcess: started() says whether the binary ran, exit codes and signals are reported, a log is captured.
#include <signal.h>
#include <unistd.h>

#include <sys/stat.h>

#include <cerrno>
#include <fstream>

#include <gtest/gtest.h>

#include <csb/process/child_process.h>

#include "temp_path.h"

namespace csb::process {
namespace {

TEST(ChildProcess, AMissingBinaryIsNotStarted) {
  ChildProcess p({"/nonexistent/binary", "--flag"});
  EXPECT_FALSE(p.started());
  EXPECT_EQ(p.exec_error(), ENOENT);
  EXPECT_FALSE(p.Running());
}

TEST(ChildProcess, AFileThatIsNotExecutableIsNotStarted) {
  const std::string path = csb::test::TempPath("child_process_data");
  std::ofstream(path) << "not a program\n";
  chmod(path.c_str(), 0644);
  ChildProcess p({path});
  EXPECT_FALSE(p.started());
  EXPECT_EQ(p.exec_error(), EACCES);
}

TEST(ChildProcess, AStartedBinaryReportsItsExitCode) {
  ChildProcess p({"/bin/sh", "-c", "exit 3"});
  EXPECT_TRUE(p.started());
  EXPECT_EQ(p.exec_error(), 0);
  EXPECT_EQ(p.Wait(10), 3);
}

TEST(ChildProcess, ASignalledChildReports128PlusTheSignal) {
  ChildProcess p({"/bin/sleep", "30"});
  ASSERT_TRUE(p.started());
  EXPECT_TRUE(p.Running());
  p.Signal(SIGTERM);
  EXPECT_EQ(p.Wait(10), 128 + SIGTERM);
}

TEST(ChildProcess, OutputGoesToTheLog) {
  const std::string log = csb::test::TempPath("child_process.log");
  {
    ChildProcess p({"/bin/sh", "-c", "echo out; echo err >&2"}, log);
    ASSERT_EQ(p.Wait(10), 0);
  }
  EXPECT_EQ(ReadFile(log), "out\nerr\n");
}

}  // namespace
}  // namespace csb::process
