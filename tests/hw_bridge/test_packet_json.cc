#include "csb/hw_bridge/packet_json.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "csb/hw_bridge/cassie_out.h"
#include "csb/hw_bridge/cassie_user_in.h"

namespace csb::hw_bridge {
namespace {

std::vector<uint8_t> StateDatagram() {
  CassieOut p;
  p.right_leg.drives[3].velocity = -1.25f;
  p.radio.channel[8] = 1.0f;
  p.vector_nav.orientation = {1, 0, 0, 0};
  p.target_pc.ether_cat_status[5] = -7;
  p.messages[0] = 200;
  p.pelvis.medulla_cpu_load = 65535;
  p.battery.voltage[11] = 3.3333333f;
  std::vector<uint8_t> d(2 + kCassieOutSize);
  d[0] = 17;
  d[1] = 250;
  PackCassieOut(p, d.data() + 2);
  return d;
}

TEST(PacketJson, StateDatagramRoundTripsByteForByte) {
  const std::vector<uint8_t> d = StateDatagram();
  std::string json, error;
  ASSERT_TRUE(DatagramToJson(d.data(), d.size(), &json, &error)) << error;
  EXPECT_NE(json.find("\"seq\": 17"), std::string::npos);
  EXPECT_NE(json.find("\"knee_drive\""), std::string::npos);
  std::vector<uint8_t> back;
  ASSERT_TRUE(JsonToDatagram(json, &back, &error)) << error;
  EXPECT_EQ(back, d);
}

TEST(PacketJson, CommandDatagramRoundTripsIncludingNonFiniteTorques) {
  CassieUserIn in;
  in.torque[0] = 12.5f;
  in.torque[9] = std::numeric_limits<float>::infinity();
  in.telemetry[4] = -3;
  std::vector<uint8_t> d(2 + kCassieUserInSize);
  d[0] = 3;
  PackCassieUserIn(in, d.data() + 2);
  std::string json, error;
  ASSERT_TRUE(DatagramToJson(d.data(), d.size(), &json, &error)) << error;
  EXPECT_NE(json.find("\"inf\""), std::string::npos) << json;
  std::vector<uint8_t> back;
  ASSERT_TRUE(JsonToDatagram(json, &back, &error)) << error;
  EXPECT_EQ(back, d);
}

TEST(PacketJson, OtherSizesAreRejected) {
  std::vector<uint8_t> d(100);
  std::string json, error;
  EXPECT_FALSE(DatagramToJson(d.data(), d.size(), &json, &error));
  EXPECT_NE(error.find("100 bytes"), std::string::npos) << error;
}

TEST(PacketJson, MissingOrOutOfRangeFieldsAreNamed) {
  const std::vector<uint8_t> d = StateDatagram();
  std::string json, error;
  ASSERT_TRUE(DatagramToJson(d.data(), d.size(), &json, &error));
  std::string missing = json;
  const size_t at = missing.find("\"vpe_status\"");
  missing.replace(at, 12, "\"vpe_stutus\"");
  std::vector<uint8_t> back;
  EXPECT_FALSE(JsonToDatagram(missing, &back, &error));
  EXPECT_NE(error.find("cassie_out.vector_nav.vpe_status"), std::string::npos) << error;
  std::string too_big = json;
  too_big.replace(too_big.find("65535"), 5, "65536");
  EXPECT_FALSE(JsonToDatagram(too_big, &back, &error));
  EXPECT_NE(error.find("medulla_cpu_load"), std::string::npos) << error;
  EXPECT_FALSE(JsonToDatagram("[1, 2]", &back, &error));
}

TEST(PacketJson, FieldsTheFormatDoesNotHaveAreRefusedByName) {
  const std::vector<uint8_t> d = StateDatagram();
  std::string json, error;
  ASSERT_TRUE(DatagramToJson(d.data(), d.size(), &json, &error));
  std::vector<uint8_t> back;
  // A misspelt field beside the right one: the right one alone would encode, the extra one must not pass unseen.
  std::string beside = json;
  beside.insert(beside.find("\"vpe_status\""), "\"vpe_stutus\": 3, ");
  EXPECT_FALSE(JsonToDatagram(beside, &back, &error));
  EXPECT_NE(error.find("field 'cassie_out.vector_nav.vpe_stutus' is not a field of the format"), std::string::npos)
      << error;
  // An extra member at the top level and in a drive.
  std::string top = json;
  top.insert(top.find("\"header\""), "\"comment\": \"bench capture\", ");
  EXPECT_FALSE(JsonToDatagram(top, &back, &error));
  EXPECT_NE(error.find("field 'comment'"), std::string::npos) << error;
  std::string drive = json;
  drive.insert(drive.find("\"gear_ratio\""), "\"current\": 1.5, ");
  EXPECT_FALSE(JsonToDatagram(drive, &back, &error));
  EXPECT_NE(error.find("field 'cassie_out.left_leg.hip_roll_drive.current'"), std::string::npos) << error;
  // Both payloads in one document: one of them is not read, and is named.
  std::string both = json;
  both.insert(both.find("\"header\""), "\"cassie_user_in\": {}, ");
  EXPECT_FALSE(JsonToDatagram(both, &back, &error));
  EXPECT_NE(error.find("cassie_user_in"), std::string::npos) << error;
  EXPECT_TRUE(JsonToDatagram(json, &back, &error)) << "the unaltered document still encodes: " << error;
}

}  // namespace
}  // namespace csb::hw_bridge
