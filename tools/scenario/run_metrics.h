// Everything a scenario run is judged by, accumulated from the ground truth, the estimates and the controller's
// debug output, sampled every 10 ms of simulated time; written as metrics.json and a CSV time series.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <csb/board_state_t.hpp>
#include <csb/controller_debug_t.hpp>
#include <csb/ground_truth_t.hpp>
#include <csb/motor_command_t.hpp>
#include <csb/process_status_t.hpp>
#include <csb/robot_state_t.hpp>

#include "scenario.h"
#include "speed_steps.h"

namespace csb::scenario {

struct RunMetrics {
  double sim_time_s = 0, wall_time_s = 0, realtime_factor = 0;
  bool fell = false;
  double fall_time_s = -1;
  double pelvis_height_error_max = 0;      // |z - z(0)|, m
  double board_displacement_max = 0;       // |(x, y) - (x, y)(0)| of the board centre, m
  double rise_time_s = -1;                 // first time the speed reached 90 % of the desired speed
  double speed_rms_error_after_rise = 0;   // m/s
  double speed_rms_error_last_10s = 0;     // m/s
  double mean_speed_last_10s = 0;
  double lateral_drift_max = 0;            // |x - x(0)|, m
  double heading_rms_error = 0;            // after the turn starts (circle) or throughout (sinusoid), rad
  double path_error_rms = 0;               // |x - x_d(y)|, m
  std::vector<double> obstacle_clearance;  // min distance board footprint - obstacle surface, m
  bool obstacles_passed = false;
  std::array<double, 4> friction_ratio_max_true{};    // |f_t| / f_n from the simulated contact forces
  std::array<double, 4> friction_ratio_max_solved{};  // the balance QP's forces
  double friction_exceed_time_s = -1;     // first time a true ratio reached the scenario's mu (0.98 mu): sliding
  int slip_events = 0;                    // 10 ms samples with a true ratio at or above 0.98 mu
  double normal_force_min_solved = 1e9;
  double normal_force_min_true = 1e9;  // after the first second, once the springs have taken the weight
  double torque_limit_ratio_max = 0;      // max |tau_k| / limit_k
  int qp_fallbacks = 0;
  double estimator_heading_rms_error = 0, estimator_speed_rms_error = 0, estimator_position_drift = 0;
  double estimator_pelvis_velocity_rms_error = 0, estimator_pelvis_velocity_max_error = 0;  // m/s, 3-D
  double estimator_pelvis_orientation_rms_error = 0;  // rad, angle of the relative rotation
  double pelvis_z0 = 0;
  // The processes' own counters, latest of each (sim_bridge, controller, estimator).
  std::map<std::string, std::map<std::string, int64_t>> process_counters;
  // Steps the simulator took without the controller's answer to the step before (sim_bridge's stale_commands)
  // plus steps it started late against the 2 kHz wall clock (realtime_overruns): 0 in lockstep by construction.
  int64_t missed_deadlines = 0;
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const ScenarioSpec& spec);
  void OnTruth(const ground_truth_t& t);
  void OnDebug(const controller_debug_t& d) { debug_ = d; }
  void OnCommand(const motor_command_t& c) { command_ = c; }
  void OnBoardEstimate(const board_state_t& b) { board_est_ = b; have_est_ = true; }
  void OnRobotEstimate(const robot_state_t& r) { robot_est_ = r; have_robot_est_ = true; }
  void OnStatus(const process_status_t& s);
  // Opens the CSV time series (header written); optional.
  bool OpenCsv(const std::string& path);
  void Finish(double wall_time_s);
  const RunMetrics& metrics() const { return m_; }
  bool fell() const { return m_.fell; }
  std::string ToJson() const;

 private:
  void Sample(const ground_truth_t& t);
  std::string LatencyJson() const;

  ScenarioSpec spec_;
  RunMetrics m_;
  controller_debug_t debug_{};
  motor_command_t command_{};
  board_state_t board_est_{};
  bool have_est_ = false;
  robot_state_t robot_est_{};
  bool have_robot_est_ = false;
  double est_vel_sq_ = 0, est_tilt_sq_ = 0;
  int n_robot_est_ = 0;
  bool started_ = false;
  double x0_ = 0, y0_ = 0;
  int64_t next_sample_us_ = 0;
  double speed_sq_after_rise_ = 0, speed_sq_last10_ = 0, speed_sum_last10_ = 0, heading_sq_ = 0, path_sq_ = 0;
  int n_after_rise_ = 0, n_last10_ = 0, n_heading_ = 0, n_path_ = 0;
  double est_heading_sq_ = 0, est_speed_sq_ = 0;
  int n_est_ = 0;
  FILE* csv_ = nullptr;
  SpeedStepTracker speed_steps_{0.05};  // m/s band around each desired speed
  bool started_height_ = false;
  double height_above_board0_ = 0;
};

}  // namespace csb::scenario
