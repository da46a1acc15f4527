// Runs one launch plan: starts each process in order (each waits for the one before to be heard), watches the
// heartbeats, and on a signal, a process that dies or one gone silent stops the stack in reverse order: the
// operator first, then the controller told to damp for half a second before it is stopped, then the rest.
#pragma once

#include <csignal>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <csb/robot_output_t.hpp>

#include "csb/process/child_process.h"
#include "csb/sample_clock.h"
#include "heartbeat_watch.h"
#include "launch_plan.h"

namespace csb::launch {

class StackLauncher {
 public:
  StackLauncher(lcm::LCM* lcm, std::vector<ProcessSpec> plan, std::string run_dir);
  ~StackLauncher();

  // Exit codes: 0 stopped by a signal, 3 a process failed (named, with its last log line), 4 a heartbeat stopped.
  int Run(const volatile std::sig_atomic_t* stop);

 private:
  struct Running {
    ProcessSpec spec;
    std::unique_ptr<process::ChildProcess> child;
  };
  bool StartAll(const volatile std::sig_atomic_t* stop, int* code);
  void StopAll();
  void CommandDamping(double seconds);
  void Pump(int timeout_ms);
  void Report();
  std::string LastLogLine(const std::string& name) const;
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&);
  void OnRobotOutput(const lcm::ReceiveBuffer*, const std::string&, const robot_output_t* msg);

  lcm::LCM* lcm_;
  std::vector<ProcessSpec> plan_;
  std::string run_dir_;
  std::vector<Running> running_;
  HeartbeatWatch watch_;
  SampleClock robot_clock_;  // the robot's, which the controller judges the damping command by
};

}  // namespace csb::launch
