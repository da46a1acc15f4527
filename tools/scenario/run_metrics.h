// Everything a scenario run is judged by, from the ground truth, the estimates and the controller's debug output:
// peaks and counts on every sample (contact_figures.h), tracking figures on 10 ms samples; written as
// metrics.json and a CSV time series. Each sample's estimate, command and debug are the ones that carry its
// sample_seq (sample_collator.h), so a lockstep report is the same whatever order the messages arrive in. After a
// fall the judged figures stop at the fall time and what came after is reported apart; a figure whose window never
// happened, or a cell whose message never came, is absent (null, an empty CSV cell), never a sentinel number.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <csb/board_state_t.hpp>
#include <csb/controller_debug_t.hpp>
#include <csb/ground_truth_t.hpp>
#include <csb/motor_command_t.hpp>
#include <csb/process_status_t.hpp>
#include <csb/robot_state_t.hpp>

#include "contact_figures.h"
#include "sample_collator.h"
#include <csb/path_planning/path.h>

#include "scenario.h"
#include "speed_steps.h"

namespace csb::scenario {

struct RunMetrics {
  double sim_time_s = 0, wall_time_s = 0, realtime_factor = 0;
  std::string scene_file;  // the MJCF scene the run simulated (render draws it)
  bool fell = false;
  std::optional<double> fall_time_s;
  // Until the fall (or the end):
  double pelvis_height_error_max = 0;  // |z - z(0)|, m
  double board_displacement_max = 0;   // |(x, y) - (x, y)(0)| of the board centre, m
  double lateral_drift_max = 0;        // |x - x(0)|, m
  // Speed is signed, along the board's heading, forward positive: xd cos(theta) + yd sin(theta) (ground truth).
  std::optional<double> rise_time_s;   // first time the speed along the desired one reached 90 % of it (either sign)
  std::optional<double> speed_rms_error_after_rise;  // m/s
  // The last 10 s before the run's real end (the fall time when it fell); null when the run was shorter.
  std::optional<double> speed_window_start_s;
  std::optional<double> speed_rms_error_last_10s;  // m/s
  std::optional<double> mean_speed_last_10s;
  std::optional<double> heading_rms_error;  // after the turn starts (circle) or throughout (sinusoid), rad
  std::optional<double> path_error_rms;     // |x - x_d(y)|, m (velocity, obstacles)
  std::vector<std::optional<double>> obstacle_clearance;  // min distance board footprint - obstacle surface, m
  bool obstacles_passed = false;
  ContactFigures upright;                   // until the fall, or the whole run
  std::optional<ContactFigures> after_fall;  // from the fall to the end of the run
  // The path ridden (spec path): |cross-track| of the board's centre, the first time within 0.3 m of its end.
  double path_cross_track_max = 0;
  // How fast the loops take an error out (off-reference starts, disturbances): the heading error (no path: the
  // board's heading less the desired) and the lateral error (a path: its cross-track error; a constant law along +y:
  // x less the line held), each averaged over the trailing second (a gait cycle, which rocks the board). Peak |mean|,
  // and the end of the last excursion beyond the band (kHeadingBand, kLateralBand): 0 when it never left the band,
  // null when it was outside at the run's end (or at the fall). Null without the error.
  std::optional<double> heading_error_peak, heading_error_settle_time_s;
  std::optional<double> lateral_error_peak, lateral_error_settle_time_s;
  std::optional<double> heading_error_final, lateral_error_final;  // |mean| over the last second (or before the fall)
  std::string variation_json;  // the run's model variation (JSON object), empty: none
  double goal_time_s = -1;          // < 0: never reached (written as null)
  double goal_distance_min = 1e9;   // m
  std::optional<double> estimator_heading_rms_error, estimator_speed_rms_error, estimator_position_drift;
  std::optional<double> estimator_pelvis_velocity_rms_error, estimator_pelvis_velocity_max_error;  // m/s, 3-D
  std::optional<double> estimator_pelvis_orientation_rms_error;  // rad, angle of the relative rotation
  double pelvis_z0 = 0;
  // The processes' own counters, latest of each (sim_bridge, controller, estimator).
  std::map<std::string, std::map<std::string, int64_t>> process_counters;
  // sim_bridge's: steps taken without the controller's answer to the step before (commands_late) and steps started
  // late against the 2 kHz wall clock (realtime_overruns); missed_deadlines is their sum. 0 in lockstep.
  int64_t late_commands = 0, realtime_overruns = 0, missed_deadlines = 0, simulated_steps = 0;
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const ScenarioSpec& spec);
  MetricsAccumulator(const MetricsAccumulator&) = delete;  // the collator calls back into this object
  MetricsAccumulator& operator=(const MetricsAccumulator&) = delete;
  void SetSceneFile(const std::string& path) { m_.scene_file = path; }
  void SetVariationJson(const std::string& json) { m_.variation_json = json; }
  static constexpr double kHeadingBand = 0.1;  // rad
  static constexpr double kLateralBand = 0.1;  // m
  // The messages of the run as they arrive, in any order; each is taken with the sample it names.
  void OnTruth(const ground_truth_t& t) { collator_.OnTruth(t); }
  void OnDebug(const controller_debug_t& d) { collator_.OnDebug(d); }
  void OnCommand(const motor_command_t& c) { collator_.OnCommand(c); }
  void OnBoardEstimate(const board_state_t& b) { collator_.OnBoardEstimate(b); }
  void OnRobotEstimate(const robot_state_t& r) { collator_.OnRobotEstimate(r); }
  void OnStatus(const process_status_t& s);
  // Opens the CSV time series (header written); optional.
  bool OpenCsv(const std::string& path);
  // Takes the samples still held (complete or not) and closes the figures.
  void Finish(double wall_time_s);
  const RunMetrics& metrics() const { return m_; }
  const CollationCounts& collation() const { return collator_.counts(); }
  bool fell() const { return m_.fell; }
  std::string ToJson() const;

 private:
  struct SpeedSample {
    double time = 0, speed = 0, desired = 0;
  };
  bool AfterFall(int64_t utime) const { return m_.fell && utime * 1e-6 >= *m_.fall_time_s; }
  ContactFiguresAccumulator& ContactsAt(int64_t utime) { return AfterFall(utime) ? after_fall_ : upright_; }
  double HeightAboveBoard(const ground_truth_t& t);
  void DetectFall(const ground_truth_t& t);
  void OnSample(const CollatedSample& s);
  void Sample(const CollatedSample& s);
  void SampleEstimates(const CollatedSample& s, double speed);
  void WriteCsvRow(const CollatedSample& s, double speed, double heading_d, double x_d);
  void FinishSpeedWindow();
  void SamplePath(double time, double x, double y);
  static constexpr double kGoalRadius = 0.3;  // m: the goal is reached this close to the path's end
  std::string LatencyJson() const;
  std::string CollationJson() const;

  ScenarioSpec spec_;
  RunMetrics m_;
  ContactFiguresAccumulator upright_, after_fall_;
  double est_vel_sq_ = 0, est_tilt_sq_ = 0;
  int n_robot_est_ = 0;
  bool started_ = false;
  double x0_ = 0, y0_ = 0;
  int64_t next_sample_us_ = 0;
  struct LoopErrorSample {
    double time = 0, heading = 0, lateral = 0;
    bool has_heading = false, has_lateral = false;
  };
  std::vector<LoopErrorSample> loop_errors_;  // 10 ms samples until the fall
  double next_loop_sample_s_ = 0;
  double last_cross_track_ = 0;
  void FinishLoopErrors();
  std::vector<SpeedSample> speeds_;  // 10 ms samples until the fall, for the window taken from the real end
  double speed_sq_after_rise_ = 0, heading_sq_ = 0, path_sq_ = 0;
  int n_after_rise_ = 0, n_heading_ = 0, n_path_ = 0;
  double est_heading_sq_ = 0, est_speed_sq_ = 0;
  int n_est_ = 0;
  FILE* csv_ = nullptr;
  path_planning::Path path_;
  double path_progress_ = -1, cross_track_sq_ = 0;
  int n_cross_track_ = 0;
  SpeedStepTracker speed_steps_{0.05};  // m/s band around each desired speed
  bool started_height_ = false;
  double height_above_board0_ = 0;
  SampleCollator collator_{[this](const CollatedSample& s) { OnSample(s); }};  // last: it calls into the above
};

// Speed along the board's heading, forward positive (ground truth).
double SignedBoardSpeed(const ground_truth_t& t);

}  // namespace csb::scenario
