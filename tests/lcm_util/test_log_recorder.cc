// LogRecorder over the stack's default transport (mpudpm): every message of a channel of the stack is recorded,
// the first ones too, each once; other channels are recorded through the regex; the file reads back as an
// lcm-logger log. Runs in a private network namespace.
#include <unistd.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/channels.h>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/lcm_util/log_recorder.h>

#include "temp_path.h"

namespace csb {
namespace {

std::map<std::string, std::vector<std::string>> ReadLog(const std::string& path) {
  std::map<std::string, std::vector<std::string>> by_channel;
  lcm::LogFile log(path, "r");
  EXPECT_TRUE(log.good()) << path;
  int64_t expected_number = 0;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    EXPECT_EQ(e->eventnum, expected_number++);
    EXPECT_GT(e->timestamp, 0);
    by_channel[e->channel].emplace_back(static_cast<const char*>(e->data), e->datalen);
  }
  return by_channel;
}

TEST(LogRecorder, RecordsEveryMessageOfTheStackFromTheFirstOnAndOtherChannelsOnce) {
  const std::string path = csb::test::TempPath("log_recorder.lcmlog");
  csb::Lcm recorder_lcm(channel::kDefaultLcmUrl), publisher(channel::kDefaultLcmUrl);
  ASSERT_TRUE(recorder_lcm.good() && publisher.good());
  std::string error;
  std::unique_ptr<LogRecorder> recorder = LogRecorder::Open(&recorder_lcm, path, StackChannels(), ".*", &error);
  ASSERT_TRUE(recorder) << error;

  // A stack channel published for the first time right away, with a message large enough to be fragmented.
  const std::vector<std::string> first = {"a", "bb", std::string(70000, 'x')};
  for (const std::string& m : first) publisher.publish(channel::kBoardSensors, m.data(), m.size());
  for (int i = 0; i < 20; ++i) HandleAvailable(&recorder_lcm, 10);
  const int64_t named_events = recorder->events();
  // The other channel: published until the regex subscription has learnt its port and recorded one (a slow
  // machine may take longer than the first few), each message a number of its own.
  int published = 0;
  for (; published < 300 && recorder->events() == named_events; ++published) {
    const std::string n = std::to_string(published);
    publisher.publish("OTHER_CHANNEL", n.data(), n.size());
    HandleAvailable(&recorder_lcm, 10);
  }
  for (int i = 0; i < 20; ++i) HandleAvailable(&recorder_lcm, 10);
  recorder->FlushIfDue(1'000'000'000);
  const int64_t events = recorder->events();
  recorder.reset();

  const auto log = ReadLog(path);
  ASSERT_EQ(log.count(channel::kBoardSensors), 1u);
  EXPECT_EQ(log.at(channel::kBoardSensors), first);
  ASSERT_EQ(log.count("OTHER_CHANNEL"), 1u) << "the regex subscription never recorded the other channel";
  const std::vector<std::string>& other = log.at("OTHER_CHANNEL");
  EXPECT_EQ(other.back(), std::to_string(published - 1)) << "the last one published is recorded";
  for (size_t i = 1; i < other.size(); ++i)
    EXPECT_EQ(std::stoi(other[i]), std::stoi(other[i - 1]) + 1) << "recorded twice or out of order";
  int64_t in_file = 0;
  for (const auto& [ch, messages] : log) in_file += static_cast<int64_t>(messages.size());
  EXPECT_EQ(in_file, events);
  unlink(path.c_str());
}

TEST(LogRecorder, AnUnwritablePathIsAnError) {
  csb::Lcm lcm(channel::kDefaultLcmUrl);
  std::string error;
  EXPECT_FALSE(LogRecorder::Open(&lcm, "/nonexistent/dir/run.lcmlog", StackChannels(), ".*", &error));
  EXPECT_NE(error.find("/nonexistent/dir/run.lcmlog"), std::string::npos) << error;
}

TEST(LogRecorder, TheStacksChannelsIncludeEveryChannelAndEveryProcessesHeartbeat) {
  const std::vector<std::string> channels = StackChannels();
  for (const char* c : {channel::kRobotOutput, channel::kBoardSensors, channel::kMotorCommand, channel::kRobotState,
                        channel::kBoardState, channel::kOperatorCommand, channel::kControllerDebug,
                        channel::kGroundTruth, "STATUS_sim_bridge", "STATUS_hw_bridge", "STATUS_estimator",
                        "STATUS_controller"})
    EXPECT_NE(std::find(channels.begin(), channels.end(), c), channels.end()) << c;
}

}  // namespace
}  // namespace csb
