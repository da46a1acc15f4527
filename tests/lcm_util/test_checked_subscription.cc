#include "csb/lcm_util/checked_subscription.h"

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace csb {
namespace {

template <typename Message>
std::vector<uint8_t> Encode(const Message& m) {
  std::vector<uint8_t> buf(m.getEncodedSize());
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

void WriteInt32(uint8_t* p, int32_t v) {
  const uint32_t u = static_cast<uint32_t>(v);
  p[0] = u >> 24, p[1] = u >> 16, p[2] = u >> 8, p[3] = u;
}

operator_command_t Command(int points) {
  operator_command_t c{};
  c.utime = 42;
  c.mode = operator_command_t::MODE_RIDE;
  c.desired_speed = 0.5;
  c.num_path_points = points;
  c.path_x.assign(points, 1.5);
  c.path_y.assign(points, -2.5);
  return c;
}

ground_truth_t Truth(int nq, int nv) {
  ground_truth_t t{};
  t.nq = nq, t.nv = nv;
  t.qpos.assign(nq, 0.25);
  t.qvel.assign(nv, -1.0);
  return t;
}

// A controller heartbeat with `counters` counters, each "ticks" = 7.
process_status_t Status(int counters) {
  process_status_t s{};
  s.process = "controller";
  s.detail = "ok";
  s.num_counters = counters;
  s.counter_name.assign(counters, "ticks");
  s.counter_value.assign(counters, 7);
  return s;
}

template <typename Message>
bool Decode(const std::vector<uint8_t>& buf, Message* out) {
  return CheckedDecode(buf.data(), static_cast<int>(buf.size()), out);
}

TEST(CheckedDecode, AcceptsWellFormedMessagesWithArrays) {
  const auto buf = Encode(Command(3));
  operator_command_t out{};
  ASSERT_TRUE(CheckedDecode(buf.data(), static_cast<int>(buf.size()), &out));
  EXPECT_EQ(out.num_path_points, 3);
  EXPECT_EQ(out.path_y[2], -2.5);

  ground_truth_t tout{};
  ASSERT_TRUE(Decode(Encode(Truth(48, 44)), &tout));
  EXPECT_EQ(tout.nv, 44);
  EXPECT_EQ(tout.qvel[43], -1.0);

  process_status_t sout{};
  ASSERT_TRUE(Decode(Encode(Status(1)), &sout));
  EXPECT_EQ(sout.counter_value[0], 7);
}

// Decoded in place over an earlier message, a message whose arrays are empty has empty arrays: lcm-gen's decode
// leaves an array alone when its count is 0, and a command without a path after one with a path kept the old
// points (the controller then refused it as inconsistent).
TEST(CheckedDecode, AMessageDecodedOverAnEarlierOneKeepsNoneOfItsArrays) {
  operator_command_t c{};
  const auto with_path = Encode(Command(2));
  ASSERT_TRUE(Decode(with_path, &c));
  ASSERT_EQ(c.path_x.size(), 2u);
  ASSERT_TRUE(Decode(Encode(Command(0)), &c));
  EXPECT_EQ(c.num_path_points, 0);
  EXPECT_TRUE(c.path_x.empty());
  EXPECT_TRUE(c.path_y.empty());
  ASSERT_TRUE(Decode(with_path, &c));
  EXPECT_EQ(c.path_y, std::vector<double>(2, -2.5));

  ground_truth_t tout{};
  ASSERT_TRUE(Decode(Encode(Truth(3, 2)), &tout));
  ASSERT_TRUE(Decode(Encode(Truth(0, 0)), &tout));
  EXPECT_TRUE(tout.qpos.empty());
  EXPECT_TRUE(tout.qvel.empty());

  process_status_t sout{};
  ASSERT_TRUE(Decode(Encode(Status(1)), &sout));
  ASSERT_TRUE(Decode(Encode(Status(0)), &sout));
  EXPECT_TRUE(sout.counter_name.empty());
  EXPECT_TRUE(sout.counter_value.empty());
}

TEST(CheckedDecode, RefusesACountThatTheBytesCannotHold) {
  auto buf = Encode(Command(0));
  WriteInt32(buf.data() + buf.size() - 4, 1 << 30);  // claims a billion path points in a 77-byte message
  operator_command_t out{};
  EXPECT_FALSE(CheckedDecode(buf.data(), static_cast<int>(buf.size()), &out));
  WriteInt32(buf.data() + buf.size() - 4, -5);
  EXPECT_FALSE(CheckedDecode(buf.data(), static_cast<int>(buf.size()), &out));

  ground_truth_t t{};
  auto tb = Encode(t);
  WriteInt32(tb.data() + tb.size() - 8, 0x7fffffff);
  ground_truth_t tout{};
  EXPECT_FALSE(CheckedDecode(tb.data(), static_cast<int>(tb.size()), &tout));
}

TEST(CheckedDecode, RefusesMalformedStringsAndTruncationWithoutThrowing) {
  process_status_t s{};
  s.process = "estimator";
  s.detail = "stale";
  s.num_counters = 0;
  auto sb = Encode(s);
  WriteInt32(sb.data() + 16, 0);  // a string of length 0 (lcm-gen's decode throws std::length_error on it)
  process_status_t out{};
  EXPECT_FALSE(CheckedDecode(sb.data(), static_cast<int>(sb.size()), &out));
  const auto good = Encode(Command(2));
  operator_command_t c{};
  for (size_t cut = 0; cut < good.size(); ++cut)
    EXPECT_FALSE(CheckedDecode(good.data(), static_cast<int>(cut), &c)) << "truncated at " << cut;
}

// Finding 8 of docs/reliability.md: a second count so large that 8 * (nq + nv) wraps around to the buffer's size.
TEST(CheckedDecode, CountsWhoseByteSizeOverflowsAreRefused) {
  ground_truth_t t{};
  t.nq = 0, t.nv = 2;
  t.qvel.assign(2, 1.0);
  auto buf = Encode(t);
  const int size = static_cast<int>(buf.size());
  ASSERT_TRUE(lcm_check::CountsFit<ground_truth_t>(buf.data(), size));
  // nv is the last int32 before qvel; 2^29 + 2 elements of 8 bytes are 2^32 + 16 bytes: 16 modulo 2^32.
  WriteInt32(buf.data() + size - 16 - 4, (1 << 29) + 2);
  EXPECT_FALSE(lcm_check::CountsFit<ground_truth_t>(buf.data(), size));
  ground_truth_t out{};
  EXPECT_FALSE(CheckedDecode(buf.data(), size, &out));
}

// A string holding a NUL before its end decodes into a shorter string, and the message no longer encodes back
// to itself; counter names are strings too.
TEST(CheckedDecode, StringsWithANulInsideAreRefused) {
  process_status_t s{};
  s.process = "controller";
  s.detail = "balancing";
  s.num_counters = 2;
  s.counter_name = {"ticks", "qp_failed"};
  s.counter_value = {7, 0};
  const auto good = Encode(s);
  process_status_t out{};
  ASSERT_TRUE(CheckedDecode(good.data(), static_cast<int>(good.size()), &out));
  EXPECT_EQ(out.counter_name[1], "qp_failed");
  for (const std::string& text : {std::string("balancing"), std::string("qp_failed")}) {
    auto bad = good;
    const auto at = std::search(bad.begin(), bad.end(), text.begin(), text.end());
    ASSERT_NE(at, bad.end());
    at[2] = 0;
    EXPECT_FALSE(CheckedDecode(bad.data(), static_cast<int>(bad.size()), &out)) << text;
  }
}

TEST(CheckedDecode, RandomBytesNeverCrash) {
  std::mt19937 rng(5);
  std::vector<uint8_t> buf(256);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    for (auto& b : buf) b = static_cast<uint8_t>(rng());
    const int size = static_cast<int>(rng() % buf.size());
    operator_command_t c{};
    ground_truth_t t{};
    process_status_t s{};
    accepted += CheckedDecode(buf.data(), size, &c) + CheckedDecode(buf.data(), size, &t) +
                CheckedDecode(buf.data(), size, &s);
  }
  EXPECT_EQ(accepted, 0);  // a wrong fingerprint is refused too
}

}  // namespace
}  // namespace csb
