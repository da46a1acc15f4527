#include "csb/robot_emulator/robot_emulator.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "csb/monotonic_clock.h"

namespace csb::robot_emulator {
namespace {

template <size_t N>
void CopyToFloat(const double* in, std::array<float, N>* out) {
  for (size_t i = 0; i < N; ++i) (*out)[i] = static_cast<float>(in[i]);
}

}  // namespace

RobotEmulator::RobotEmulator(std::unique_ptr<CassieBoardSim> sim, hw_bridge::UdpTransport udp,
                             std::optional<BoardFrameSink> board, const EmulatorOptions& options)
    : sim_(std::move(sim)),
      udp_(std::move(udp)),
      board_(std::move(board)),
      options_(options),
      sensors_(options.noise, options.seed),
      delay_(options.noise.torque_delay_steps),
      gate_(options.command_timeout_us),
      radio_(DefaultRadio(), options.radio_changes),
      trace_(options.trace_capacity),
      held_(options.hold_s != 0.0),
      packet_(MakeRobotStatePacket()) {
  sensors_.SetBias(options.sensor_bias);
  sim_->ReadRobotOutput(&sensed_);
  sim_->ReadGroundTruth(&truth_);  // sizes its arrays once, before the loop
  for (int m = 0; m < kNumMotors; ++m) true_velocity_[m] = sensed_.motor_velocity[m];
  sensors_.Corrupt(&sensed_);  // the first tick's reading
  std::array<double, kNumMotors> no_torque{};
  ClampToDrives(options_.drives, true_velocity_, &no_torque, &torque_limit_);  // the limits the first packet reports
}

bool RobotEmulator::TakeCommand(int64_t now_us) {
  if (!udp_.DrainNewest(rx_.data(), rx_.size())) return false;
  header_.OnReceive(rx_.data());
  hw_bridge::UnpackCassieUserIn(rx_.data() + hw_bridge::kHeaderSize, &command_);
  gate_.OnCommand(now_us, command_.torque);
  if (first_command_us_ < 0) first_command_us_ = now_us;
  return true;
}

void RobotEmulator::UpdateHold(int64_t now_us, bool release) {
  if (!held_) return;
  const bool timed_out = options_.hold_s > 0 && first_command_us_ >= 0 &&
                         now_us - first_command_us_ >= static_cast<int64_t>(options_.hold_s * 1e6);
  if (!release && !timed_out) return;
  held_ = false;
  release_us_ = now_us;
}

void RobotEmulator::Cycle(int64_t now_us, bool safe_torque_off, bool release) {
  const bool received = TakeCommand(now_us);
  if (received) ++counters_.cycles_with_command;
  UpdateHold(now_us, release);
  const double since_release_s = !held_ && release_us_ >= 0 ? (now_us - release_us_) * 1e-6 : -1.0;
  const RadioState& radio = radio_.At(since_release_s);
  safe_torque_off = safe_torque_off || !(radio.channel[8] >= 1.0f);
  // The sensors are read at the tick and their packet leaves before the physics of the cycle is stepped, as on the
  // robot: the user PC gets the whole cycle to answer, and what it answers is applied from the next tick on.
  FillRobotStatePacket(sensed_, torque_limit_, radio, safe_torque_off, &packet_);
  SendState();  // every cycle, command or not, as the robot's 2 kHz loop
  if (counters_.cycles % 2 == 0) SendBoardSample();  // the board node runs at 1 kHz

  torque_ = delay_.Push(gate_.Update(now_us, safe_torque_off));
  if (safe_torque_off) torque_.fill(0.0);  // the switch cuts the drives' power, whatever is still in the pipeline
  counters_.drive_clamps += ClampToDrives(options_.drives, true_velocity_, &torque_, &torque_limit_);
  sim_->SetMotorTorques(torque_);
  if (!held_) sim_->Step();

  sim_->ReadRobotOutput(&sensed_);  // what the sensors will read at the next tick
  for (int m = 0; m < kNumMotors; ++m) true_velocity_[m] = sensed_.motor_velocity[m];
  sensors_.Corrupt(&sensed_);
  Record(now_us, received);
  ++counters_.cycles;
}

void RobotEmulator::SendState() {
  header_.Write(tx_.data());
  hw_bridge::PackCassieOut(packet_, tx_.data() + hw_bridge::kHeaderSize);
  if (udp_.Send(tx_.data(), tx_.size())) ++counters_.replies;
}

void RobotEmulator::SendBoardSample() {
  if (!board_) return;
  sim_->ReadBoardSensors(&board_sensors_);
  sensors_.Corrupt(&board_sensors_);
  hw_bridge::EncodeBoardSample(ToBoardSample(board_sensors_, board_counter_++), &frames_);
  board_->Write(frames_);
  ++counters_.board_samples;
}

void RobotEmulator::Record(int64_t now_us, bool received) {
  sim_->ReadGroundTruth(&truth_);
  const double z = truth_.pelvis_position[2];
  if (!held_) {
    if (!standing_alone_) {  // the first cycle off the gantry (or the first cycle, when never held)
      standing_alone_ = true;
      if (release_us_ < 0) release_us_ = now_us;
      release_pelvis_z_ = min_pelvis_z_ = max_pelvis_z_ = z;
    }
    min_pelvis_z_ = std::min(min_pelvis_z_, z);
    max_pelvis_z_ = std::max(max_pelvis_z_, z);
  }
  if (options_.trace_capacity == 0) return;
  TraceRow row;
  row.time_us = now_us;
  row.sim_time = static_cast<float>(sim_->time());
  row.input_state = static_cast<uint8_t>(gate_.state());
  row.received = received ? 1 : 0;
  row.held = held_ ? 1 : 0;
  for (int m = 0; m < kNumMotors; ++m) {
    row.input_torque[m] = static_cast<float>(command_.torque[m]);
    row.motor_velocity[m] = static_cast<float>(true_velocity_[m]);
  }
  if (gate_.state() != InputState::kCommand) row.input_torque.fill(0.0f);
  CopyToFloat(truth_.applied_torque, &row.applied_torque);
  CopyToFloat(truth_.pelvis_position, &row.pelvis_position);
  CopyToFloat(truth_.board_position, &row.board_position);
  trace_.Record(row);
}

int RobotEmulator::Run(const EmulatorControls& controls) {
  const int64_t start_us = MonotonicMicros();
  const int64_t end_us = options_.duration_s > 0 ? start_us + static_cast<int64_t>(options_.duration_s * 1e6) : -1;
  const int64_t trip_us =
      options_.safe_torque_off_after_s >= 0 ? start_us + static_cast<int64_t>(options_.safe_torque_off_after_s * 1e6)
                                            : -1;
  timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  while (!*controls.stop) {
    const int64_t now_us = MonotonicMicros();
    if (end_us >= 0 && now_us >= end_us) break;
    const int64_t slot_us = static_cast<int64_t>(next.tv_sec) * 1000000 + next.tv_nsec / 1000;
    const int64_t late_us = now_us - slot_us;
    counters_.max_late_us = std::max(counters_.max_late_us, late_us);
    if (late_us > options_.period_us) ++counters_.late_cycles;
    const bool safe_torque_off = *controls.safe_torque_off != 0 || (trip_us >= 0 && now_us >= trip_us);
    Cycle(now_us, safe_torque_off, *controls.release != 0);
    next.tv_nsec += options_.period_us * 1000;
    while (next.tv_nsec >= 1000000000) next.tv_nsec -= 1000000000, ++next.tv_sec;
    if (late_us > 10 * options_.period_us) clock_gettime(CLOCK_MONOTONIC, &next);  // a long stall: no catch-up burst
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  return 0;
}

}  // namespace csb::robot_emulator
