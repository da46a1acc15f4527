// An LCM relay between two processes of the stack that injects faults: each relayed channel NAME is republished as
// <prefix>NAME, and the process downstream reads the prefixed name (estimator --input-channel-prefix, controller
// --state-channel-prefix). Messages of the faulty channels are lost at random, in a blackout window, or delayed
// with jitter; robot output samples get the IMU faults. Nothing else about the messages changes.
//
// With sim_bridge in lockstep, the simulation waits for a command answering each sample, so a lost state message
// would only pause it. With `hold_commands`, the proxy answers each lost robot state itself, as the robot treats a
// missing command: the controller's last command is held, and 10 ms (message time) after the last real one the
// torques are zero. The simulated robot then lives through the loss exactly as the real one would, at any speed of
// the machine.
#pragma once

#include <csignal>
#include <cstdint>
#include <queue>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <csb/lcm_util/status_publisher.h>
#include <csb/motor_command_t.hpp>
#include <csb/robot_output_t.hpp>
#include <csb/robot_state_t.hpp>

#include "fault_plan.h"
#include "imu_faults.h"
#include "lockstep_answers.h"

namespace csb::fault_proxy {

struct ProxyOptions {
  std::string prefix = "FAULT_";
  std::vector<std::string> relayed_channels;  // republished under prefix
  std::vector<std::string> faulty_channels;   // subset: loss, blackout, delay
  FaultPlan plan;
  bool hold_commands = false;                 // answer lost robot states with the held command (lockstep)
  bool message_time_delay = false;            // delay in message time, every sample answered (lockstep)
};

struct ProxyCounters {
  int64_t received = 0;
  int64_t relayed = 0;
  int64_t faulty_received = 0;   // messages of the faulty channels
  int64_t lost_random = 0;
  int64_t lost_blackout = 0;
  int64_t delayed = 0;
  int64_t imu_frozen = 0;        // robot output samples whose IMU readings were frozen
  int64_t first_frozen_utime = -1;
  int64_t undecodable = 0;
  int64_t held_commands = 0;     // lost robot states answered with the controller's last command
  int64_t zeroed_commands = 0;   // ... with zero torque, 10 ms after the last real command
  int64_t delayed_answers = 0;   // samples answered with the controller's answer to a delayed state
  int64_t resent_samples = 0;    // robot states of a sample the simulator resent (message-time delay)
};

// The robot's answer to a missing command at message time utime, given the last real one and the message time it
// arrived at: the same command for 10 ms from its arrival, then zero torque. Its command_seq is -1: a command of
// the proxy's, not the controller's. A held command keeps the last one's utime, the time of the state it was
// computed from, so that the simulator sees how old the state behind the acting command is (sim_bridge's
// transport delay measure); a zeroed one carries utime.
motor_command_t HeldCommand(const motor_command_t& last, int64_t last_arrival_utime, int64_t utime,
                            int64_t sample_seq);

class FaultProxy {
 public:
  FaultProxy(lcm::LCM* lcm, const ProxyOptions& options);
  // Relays until *stop is set or LCM fails (returns 1).
  int Run(const volatile std::sig_atomic_t* stop);
  const ProxyCounters& counters() const { return counters_; }
  std::string SummaryJson() const;

 private:
  struct Pending {
    int64_t release_us = 0;
    int64_t order = 0;  // arrival order: equal release times keep it
    int64_t robot_seq = -1;  // sample_seq of a robot state, else -1
    std::string channel;
    std::vector<uint8_t> bytes;
    bool operator>(const Pending& o) const {
      return release_us != o.release_us ? release_us > o.release_us : order > o.order;
    }
  };
  void OnMessage(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void Forward(const std::string& channel, const void* data, int size, int64_t delay_us, int64_t utime = 0,
               int64_t robot_seq = -1);
  // Publishes the messages due at now (wall or message time); returns the newest robot state's sample_seq among
  // them that is newer than every one released before, or -1.
  int64_t ReleaseDue(int64_t now);
  void OnMessageTimeSample();
  int64_t SampleDelay(int64_t utime, int64_t drawn_delay_us);
  void Answer(const motor_command_t& answer);
  bool IsFaulty(const std::string& channel) const;
  void UpdateStatus(int64_t now_us);
  void OnCommand(const lcm::ReceiveBuffer* buffer, const std::string& channel);
  void AnswerLostState(const uint8_t* data, int size);

  lcm::LCM* lcm_;
  ProxyOptions options_;
  LossAndDelay loss_;
  ImuFaults imu_;
  ProxyCounters counters_;
  StatusPublisher status_;
  std::vector<int> counter_index_;
  robot_output_t robot_output_{};
  robot_state_t lost_state_{};
  motor_command_t last_command_{}, received_command_{};
  bool have_command_ = false;
  std::vector<uint8_t> encode_buffer_;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> queue_;
  int64_t arrivals_ = 0;
  LockstepAnswers answers_;
  int64_t max_released_robot_seq_ = -1;
  int64_t last_sample_utime_ = -1;     // message time of the last robot state (message-time delay)
  int64_t delay_drawn_utime_ = -1;     // the sample whose delay was drawn last, and that delay
  int64_t delay_drawn_us_ = 0;
};

// The message time of an encoded message of the stack: its first field, utime, right after the 8-byte type
// fingerprint (every type in lcmtypes/ starts with it). -1 when the buffer is too short.
int64_t MessageUtime(const uint8_t* data, int size);

}  // namespace csb::fault_proxy
