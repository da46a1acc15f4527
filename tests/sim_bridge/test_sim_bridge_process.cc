// Runs the real sim_bridge binary in lockstep over LCM (inside a private network namespace, see CMakeLists.txt)
// with a joint-PD client, and checks the protocol: step count, timestamps, sequence numbers, determinism,
// and that bad commands and bad start-up input are refused without a crash.
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/lcm.h>
#include <csb/board_sensors_t.hpp>
#include <csb/channels.h>
#include <csb/ground_truth_t.hpp>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/motor_command_t.hpp>
#include <csb/process_status_t.hpp>
#include <csb/robot_output_t.hpp>

#include <csb/process/child_process.h>
#include "joint_pd_hold.h"
#include "temp_path.h"

namespace csb {
namespace {

using process::ChildProcess;
using process::ReadFile;

constexpr const char* kUrl = channel::kDefaultLcmUrl;

struct RunRecord {
  std::vector<int64_t> seq, utime;        // robot outputs in arrival order, duplicates removed
  std::vector<int64_t> board_seq, board_utime;  // board sensor samples, the same way
  std::map<int64_t, uint64_t> truth_hash;  // per sample: hash of the full MuJoCo state bits
  std::vector<double> pelvis_z;
  std::map<std::string, int64_t> counters;  // last sim_bridge status
  int exit_code = -1;
  std::string log;
};

uint64_t HashState(const ground_truth_t& t) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the raw bits: bit-identical or not
  auto mix = [&h](const double* v, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      uint64_t bits;
      std::memcpy(&bits, &v[i], sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
  };
  mix(t.qpos.data(), t.qpos.size());
  mix(t.qvel.data(), t.qvel.size());
  return h;
}

// Answers every robot sample with the joint-PD hold. With answer_lag > 0 the answer to sample k goes out only when
// sample k + answer_lag has come (the first sample is answered at once: sim_bridge waits for one answer before it
// runs ahead): a controller that many samples behind.
class Client {
 public:
  Client(lcm::LCM* lcm, RunRecord* rec, bool send_nan_first, int answer_lag = 0)
      : lcm_(lcm), rec_(rec), send_nan_(send_nan_first), lag_(answer_lag) {
    lcm->subscribe(channel::kRobotOutput, &Client::OnOutput, this);
    lcm->subscribe(channel::kGroundTruth, &Client::OnTruth, this);
    lcm->subscribe(channel::kBoardSensors, &Client::OnBoard, this);
    lcm->subscribe(std::string(channel::kStatusPrefix) + "sim_bridge", &Client::OnStatus, this);
  }

 private:
  void OnOutput(const lcm::ReceiveBuffer*, const std::string&, const robot_output_t* msg) {
    if (!rec_->seq.empty() && msg->seq == rec_->seq.back()) {
      // A resend of the same sample: answer again, record once.
    } else {
      rec_->seq.push_back(msg->seq);
      rec_->utime.push_back(msg->utime);
    }
    motor_command_t cmd{};
    hold_.Compute(*msg, &cmd);
    if (lag_ > 0 && msg->seq > 0) {
      if (!waiting_.empty() && msg->seq <= waiting_.back().sample_seq) return;  // a resend: its answer is queued
      waiting_.push_back(cmd);
      if (static_cast<int>(waiting_.size()) <= lag_) return;
      cmd = waiting_.front();
      waiting_.erase(waiting_.begin());
    }
    if (send_nan_) {
      motor_command_t bad = cmd;
      bad.torque[3] = std::nan("");
      lcm_->publish(channel::kMotorCommand, &bad);
      send_nan_ = false;
    }
    lcm_->publish(channel::kMotorCommand, &cmd);
  }
  void OnBoard(const lcm::ReceiveBuffer*, const std::string&, const board_sensors_t* msg) {
    if (!rec_->board_seq.empty() && msg->seq == rec_->board_seq.back()) return;  // a resend
    rec_->board_seq.push_back(msg->seq);
    rec_->board_utime.push_back(msg->utime);
  }
  void OnTruth(const lcm::ReceiveBuffer*, const std::string&, const ground_truth_t* msg) {
    rec_->truth_hash[msg->sample_seq] = HashState(*msg);
    rec_->pelvis_z.push_back(msg->pelvis_position[2]);
  }
  void OnStatus(const lcm::ReceiveBuffer*, const std::string&, const process_status_t* msg) {
    for (int i = 0; i < msg->num_counters; ++i) rec_->counters[msg->counter_name[i]] = msg->counter_value[i];
  }
  lcm::LCM* lcm_;
  RunRecord* rec_;
  bool send_nan_;
  int lag_;
  std::vector<motor_command_t> waiting_;
  JointPdHold hold_;
};

RunRecord RunSim(const std::vector<std::string>& extra, bool send_nan_first = false, int answer_lag = 0) {
  RunRecord rec;
  csb::Lcm lcm(kUrl);
  EXPECT_TRUE(lcm.good());
  Client client(&lcm, &rec, send_nan_first, answer_lag);
  const std::string log = csb::test::TempPath("sim_bridge.log");
  std::vector<std::string> argv = {CSB_SIM_BRIDGE, "--lockstep", "--lcm-url", kUrl};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ChildProcess sim(argv, log);
  for (int i = 0; i < 60000 && sim.Running(); ++i) HandleAvailable(&lcm, 1);
  HandleAvailable(&lcm, 50);  // the final status
  rec.exit_code = sim.Wait(5.0);
  rec.log = ReadFile(log);
  return rec;
}

TEST(SimBridgeProcess, LockstepStepsOncePerCommandWithConsistentClock) {
  const double duration = 0.5;
  RunRecord rec = RunSim({"--duration", "0.5", "--seed", "3"});
  ASSERT_EQ(rec.exit_code, 0) << rec.log;
  const int64_t steps = std::llround(duration / 0.0005);
  ASSERT_EQ(static_cast<int64_t>(rec.seq.size()), steps + 1) << rec.log;  // the initial sample + one per step
  for (size_t i = 0; i < rec.seq.size(); ++i) {
    ASSERT_EQ(rec.seq[i], static_cast<int64_t>(i));
    ASSERT_EQ(rec.utime[i], static_cast<int64_t>(i) * 500) << "sample " << i;
  }
  EXPECT_EQ(rec.counters["steps"], steps);
  EXPECT_EQ(rec.counters["commands"], steps);
  EXPECT_EQ(static_cast<int64_t>(rec.truth_hash.size()), steps + 1);
  // The board's sensor node runs at 1 kHz: one board sample with every second robot sample, from the first one.
  ASSERT_EQ(static_cast<int64_t>(rec.board_seq.size()), steps / 2 + 1);
  for (size_t i = 0; i < rec.board_seq.size(); ++i) {
    ASSERT_EQ(rec.board_seq[i], 2 * static_cast<int64_t>(i));
    ASSERT_EQ(rec.board_utime[i], 2 * static_cast<int64_t>(i) * 500) << "board sample " << i;
  }
  // Held by the PD client on the board, Cassie does not fall in half a second.
  EXPECT_NEAR(rec.pelvis_z.back(), rec.pelvis_z.front(), 0.05);
}

TEST(SimBridgeProcess, SameSeedIsBitIdenticalDifferentSeedIsNot) {
  RunRecord a = RunSim({"--duration", "0.25", "--seed", "11"});
  RunRecord b = RunSim({"--duration", "0.25", "--seed", "11"});
  RunRecord c = RunSim({"--duration", "0.25", "--seed", "12"});
  ASSERT_EQ(a.exit_code, 0) << a.log;
  ASSERT_EQ(b.exit_code, 0) << b.log;
  ASSERT_EQ(c.exit_code, 0) << c.log;
  ASSERT_EQ(a.truth_hash.size(), b.truth_hash.size());
  int differing = 0;
  for (const auto& [seq, hash] : a.truth_hash) differing += (b.truth_hash[seq] != hash);
  EXPECT_EQ(differing, 0);
  // Noise reaches the PD client, so another seed changes the trajectory: the comparison above can fail.
  EXPECT_NE(a.truth_hash.rbegin()->second, c.truth_hash.rbegin()->second);
}

// An answer acts on the joints 3 ms (6 samples) after its sample, so sim_bridge simulates up to 6 samples ahead
// of the oldest unanswered one: a client answering each sample 6 samples late gives the bit-identical run of one
// answering at once with one step per answer, and nothing is resent or held.
TEST(SimBridgeProcess, AnswersUpToTheTorqueDelayLateLeaveTheRunUnchanged) {
  RunRecord strict = RunSim({"--duration", "0.25", "--seed", "5", "--lockstep-ahead", "0"});
  RunRecord ahead = RunSim({"--duration", "0.25", "--seed", "5"}, false, /*answer_lag=*/6);
  ASSERT_EQ(strict.exit_code, 0) << strict.log;
  ASSERT_EQ(ahead.exit_code, 0) << ahead.log;
  ASSERT_EQ(strict.truth_hash.size(), 501u);
  ASSERT_EQ(ahead.truth_hash.size(), strict.truth_hash.size());
  int differing = 0;
  for (const auto& [seq, hash] : strict.truth_hash) differing += (ahead.truth_hash[seq] != hash);
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(ahead.counters["steps"], 500);
  EXPECT_EQ(ahead.counters["lockstep_resends"], 0);
  EXPECT_EQ(ahead.counters["lockstep_lost_answers"], 0);
  // The lag is real: with one step per answer the same client stalls the loop at sample 1, and sim_bridge gives up.
  RunRecord stalled = RunSim({"--duration", "0.01", "--seed", "5", "--lockstep-ahead", "0", "--give-up", "0.5"},
                             false, /*answer_lag=*/6);
  EXPECT_EQ(stalled.exit_code, 4) << stalled.log;
  EXPECT_EQ(stalled.counters["steps"], 1);
}

TEST(SimBridgeProcess, NanCommandIsCountedAndDropped) {
  RunRecord rec = RunSim({"--duration", "0.05", "--no-noise"}, /*send_nan_first=*/true);
  ASSERT_EQ(rec.exit_code, 0) << rec.log;
  EXPECT_EQ(rec.counters["commands_dropped_invalid"], 1);
  EXPECT_EQ(rec.counters["steps"], 100);
  EXPECT_NEAR(rec.pelvis_z.back(), rec.pelvis_z.front(), 0.02);
}

struct StartupResult {
  int exit_code;
  std::string log;
};

StartupResult StartAndWait(const std::vector<std::string>& argv, const std::string& name) {
  const std::string log = csb::test::TempPath(name + ".log");
  ChildProcess p(argv, log);
  const int code = p.Wait(20);
  return {code, ReadFile(log)};
}

std::string WriteTempFile(const std::string& name, const char* text) {
  const std::string path = csb::test::TempPath(name);
  FILE* f = fopen(path.c_str(), "w");
  fputs(text, f);
  fclose(f);
  return path;
}

// Every refusal is exit code 2 (bad configuration or flags) with a short message that names what is wrong.
void ExpectRefused(const StartupResult& r, const std::string& expected_text) {
  EXPECT_EQ(r.exit_code, 2) << r.log;
  EXPECT_NE(r.log.find(expected_text), std::string::npos) << r.log;
  EXPECT_LT(r.log.size(), 400u) << r.log;
}

TEST(SimBridgeProcess, BadStartupInputIsAClearErrorNotACrash) {
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--scene", "/nonexistent/scene.xml"}, "bad_scene_missing"),
                "/nonexistent/scene.xml");
  const std::string broken = WriteTempFile("broken_scene.xml", "<mujoco><worldbody><body name='pelvis'></worldbody>");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--scene", broken}, "bad_scene_broken"), "cannot load '" + broken);
  const std::string cfg = WriteTempFile("bad_config.yaml", "sensors:\n  enabled: true\n");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--config", cfg}, "bad_config"),
                "sensors.motor_encoder_resolution: missing");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--config", "/nonexistent/sim.yaml"}, "bad_config_missing"),
                "/nonexistent/sim.yaml");
  // A model variation file: missing, an unknown key, a value out of its range, a body the scene lacks.
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--variation", "/nonexistent/v.yaml"}, "bad_variation_missing"),
                "/nonexistent/v.yaml");
  const std::string typo = WriteTempFile("variation_typo.yaml", "board_mas: 3\n");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--variation", typo}, "bad_variation_key"), "board_mas: unknown key");
  const std::string heavy = WriteTempFile("variation_range.yaml", "motor_torque_scale: [1, 1, 1, 1, 1, 1, 1, 1, 1, 2]\n");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--variation", heavy}, "bad_variation_range"), "motor_torque_scale");
  const std::string body = WriteTempFile("variation_body.yaml", "body_mass_scale: {tail: 1.1}\n");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--variation", body}, "bad_variation_body"), "no robot body 'tail'");
}

TEST(SimBridgeProcess, ContradictoryOrAbsurdFlagsAreRefused) {
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--lockstep", "--realtime"}, "bad_modes"), "excludes");
  for (const char* duration : {"0", "-1", "1e300", "nan", "inf", "ten"}) {
    ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--duration", duration}, "bad_duration"), "--duration");
  }
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--duration", "0"}, "bad_duration_0"), "from 0.001 to 1e+06");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--initial-speed", "nan"}, "bad_speed"), "--initial-speed");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--push", "1,0,10,0,0"}, "bad_push"), "--push");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--no-such-flag"}, "bad_flag"), "--no-such-flag");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--push-torque", "1,0,0,0,10"}, "bad_push_torque"), "--push-torque");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--pad-friction-window", "1,2,5"}, "bad_window"),
                "--pad-friction-window");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--lockstep-ahead", "7"}, "bad_ahead"), "exceeds the torque delay");
  ExpectRefused(StartAndWait({CSB_SIM_BRIDGE, "--no-noise", "--lockstep-ahead", "1"}, "bad_ahead_no_delay"),
                "exceeds the torque delay (0 steps)");
  EXPECT_EQ(StartAndWait({CSB_SIM_BRIDGE, "--help"}, "help").exit_code, 0);
}

TEST(SimBridgeProcess, ViewerWithoutADisplayIsRefused) {
  const StartupResult r = StartAndWait({"/usr/bin/env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", CSB_SIM_BRIDGE,
                                        "--viewer", "--duration", "0.01"},
                                       "viewer_no_display");
  ExpectRefused(r, "--viewer needs a display");
}

}  // namespace
}  // namespace csb
