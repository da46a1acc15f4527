#include "csb/robot_emulator/board_frame_sink.h"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>

#include <gtest/gtest.h>

#include "csb/hw_bridge/can_transport.h"
#include "temp_path.h"

namespace csb::robot_emulator {
namespace {

int Connect(const std::string& path) {
  const int fd = socket(AF_UNIX, SOCK_SEQPACKET, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
  if (connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

TEST(BoardFrameSink, HwBridgeDecodesTheSamplesItWrites) {
  const std::string path = csb::test::TempPath("board_sink.sock");
  std::string error;
  std::optional<BoardFrameSink> sink = BoardFrameSink::ListenUnix(path, &error);
  ASSERT_TRUE(sink) << error;
  csb::board_sensors_t sensors{};
  sensors.pad_angle_back = 0.1234;
  sensors.wheel_speed[2] = -3.5;
  sensors.accel[2] = 9.81;
  std::array<can_frame, hw_bridge::kBoardFramesPerSample> frames;
  hw_bridge::EncodeBoardSample(ToBoardSample(sensors, 0), &frames);
  sink->Write(frames);  // nobody connected yet: counted, not blocked
  EXPECT_EQ(sink->counters().frames_without_peer, 4u);

  const int fd = Connect(path);
  ASSERT_GE(fd, 0);
  hw_bridge::CanTransport reader(fd);
  for (uint8_t counter = 1; counter <= 3; ++counter) {
    hw_bridge::EncodeBoardSample(ToBoardSample(sensors, counter), &frames);
    sink->Write(frames);
  }
  EXPECT_EQ(sink->counters().frames_written, 12u);
  hw_bridge::BoardCanDecoder decoder;
  csb::board_sensors_t decoded{};
  ASSERT_TRUE(reader.Drain(&decoder, 42, &decoded));
  EXPECT_EQ(decoder.counters().samples, 3u);
  EXPECT_EQ(decoder.counters().bad_checksum, 0u);
  EXPECT_EQ(reader.counters().short_reads, 0u);
  EXPECT_NEAR(decoded.pad_angle_back, 0.1234, 1e-4);
  EXPECT_NEAR(decoded.wheel_speed[2], -3.5, 1e-2);
  EXPECT_NEAR(decoded.accel[2], 9.81, 2e-3);
}

TEST(BoardFrameSink, ClearErrorForAPathTooLong) {
  std::string error;
  EXPECT_FALSE(BoardFrameSink::ListenUnix(std::string(200, 'x'), &error));
  EXPECT_NE(error.find("longer than"), std::string::npos) << error;
}

}  // namespace
}  // namespace csb::robot_emulator
