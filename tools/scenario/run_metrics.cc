#include "run_metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <csb/cassie_joints.h>
#include <csb/geometry.h>

#include "json_value.h"

namespace csb::scenario {
namespace {

constexpr double kBoardHalfLength = 0.195;  // m, along the board axis: pads at +-0.135 m, 0.12 m long
constexpr double kBoardHalfWidth = 0.11;    // m, pads 0.22 m wide
constexpr int64_t kSamplePeriodUs = 10000;  // tracking figures and the time series
constexpr double kSpeedWindowS = 10.0;

double Tilt(const double* q) {
  const double czz = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  return std::acos(std::clamp(czz, -1.0, 1.0));
}

// Distance in the ground plane from the board's footprint rectangle to the obstacle's surface.
double Clearance(double bx, double by, double theta, const Obstacle& o) {
  const double dx = o.x - bx, dy = o.y - by;
  const double along = std::cos(theta) * dx + std::sin(theta) * dy;
  const double across = -std::sin(theta) * dx + std::cos(theta) * dy;
  const double ex = std::max(0.0, std::fabs(along) - kBoardHalfLength);
  const double ey = std::max(0.0, std::fabs(across) - kBoardHalfWidth);
  return std::hypot(ex, ey) - o.radius;
}

std::optional<double> Rms(double sum_sq, int n) {
  if (n <= 0) return std::nullopt;
  return std::sqrt(sum_sq / n);
}

bool IsRiding(const ScenarioSpec& s) { return s.ride; }

}  // namespace

double SignedBoardSpeed(const ground_truth_t& t) {
  const double theta = t.board_planar[2];
  return t.board_planar_rate[0] * std::cos(theta) + t.board_planar_rate[1] * std::sin(theta);
}

MetricsAccumulator::MetricsAccumulator(const ScenarioSpec& spec)
    : spec_(spec),
      upright_(spec.friction_coefficient),
      after_fall_(spec.friction_coefficient),
      path_(static_cast<int>(spec.path.size())) {
  m_.obstacle_clearance.assign(spec.obstacles.size(), std::nullopt);
  speeds_.reserve(static_cast<size_t>(spec.duration_s * 1e6 / kSamplePeriodUs) + 16);
  if (spec.path.size() >= 2) path_.Assign(spec.path, spec.path_closed);
}

bool MetricsAccumulator::OpenCsv(const std::string& path) {
  csv_ = std::fopen(path.c_str(), "w");
  if (!csv_) return false;
  std::fprintf(csv_,
               "t,x,y,theta,psi,phi_b,phi_f,speed,speed_d,heading_d,x_d,pelvis_z,tilt,est_x,est_y,est_theta,"
               "est_speed,fr_true_0,fr_true_1,fr_true_2,fr_true_3,fr_solved_0,fr_solved_1,fr_solved_2,fr_solved_3,"
               "fn_solved_0,fn_solved_1,fn_solved_2,fn_solved_3,lean,gait_amplitude,gait_offset,curvature,fell");
  for (int k = 0; k < kNumMotors; ++k) std::fprintf(csv_, ",tau_%d", k);
  std::fprintf(csv_, "\n");
  return true;
}

// One sample, whole: its truth judged, then the command and debug that answer it, each against the part of the run
// (upright or after the fall) that its truth belongs to.
void MetricsAccumulator::OnSample(const CollatedSample& s) {
  const ground_truth_t& t = *s.truth;
  if (!started_) {
    started_ = true;
    x0_ = t.board_planar[0];
    y0_ = t.board_planar[1];
    m_.pelvis_z0 = t.pelvis_position[2];
    next_sample_us_ = t.utime;
  }
  m_.sim_time_s = t.utime * 1e-6;
  DetectFall(t);
  ContactFiguresAccumulator& contacts = ContactsAt(t.utime);
  contacts.OnTruth(t);
  if (s.command) contacts.OnCommand(*s.command);
  if (s.debug) contacts.OnDebug(*s.debug);
  if (t.utime < next_sample_us_) return;
  // The grid is of simulated time from the first sample: a lost message does not shift every later row.
  while (next_sample_us_ <= t.utime) next_sample_us_ += kSamplePeriodUs;
  Sample(s);
}

// Judged on the pelvis above the board, not above the world's origin: on a slope the ground itself falls away.
double MetricsAccumulator::HeightAboveBoard(const ground_truth_t& t) {
  const double h = t.pelvis_position[2] - t.board_position[2];
  if (!started_height_) started_height_ = true, height_above_board0_ = h;
  return h;
}

void MetricsAccumulator::DetectFall(const ground_truth_t& t) {
  const double h = HeightAboveBoard(t);
  if (m_.fell) return;
  if (h < height_above_board0_ - 0.3 || Tilt(t.pelvis_orientation) > 0.7) {
    m_.fell = true;
    m_.fall_time_s = t.utime * 1e-6;
  }
}

void MetricsAccumulator::Sample(const CollatedSample& s) {
  const ground_truth_t& t = *s.truth;
  const double time = t.utime * 1e-6;
  const double x = t.board_planar[0], y = t.board_planar[1], theta = t.board_planar[2];
  const double speed = SignedBoardSpeed(t);
  double rate = 0, slope = 0, second = 0;
  const double heading_d = DesiredHeading(spec_, time, &rate);
  const double x_d =
      spec_.path_kind == PathKind::kPaperLobes ? DesiredLateral(spec_, y, &slope, &second) : x0_;
  WriteCsvRow(s, speed, heading_d, x_d);
  if (m_.fell) return;  // what follows judges the run: it stops at the fall

  m_.pelvis_height_error_max =
      std::max(m_.pelvis_height_error_max, std::fabs(HeightAboveBoard(t) - height_above_board0_));
  m_.board_displacement_max = std::max(m_.board_displacement_max, std::hypot(x - x0_, y - y0_));
  m_.lateral_drift_max = std::max(m_.lateral_drift_max, std::fabs(x - x0_));
  if (IsRiding(spec_)) {
    const double desired = DesiredSpeed(spec_, time);
    speeds_.push_back({time, speed, desired});
    speed_steps_.Add(time, speed, desired);
    // Backwards too: the speed along the asked direction reached 90 % of the asked magnitude.
    const double asked = spec_.desired_speed;
    if (!m_.rise_time_s && asked != 0 && std::copysign(1.0, asked) * speed >= 0.9 * std::fabs(asked)) {
      m_.rise_time_s = time;
    }
    const double e = speed - desired;
    if (m_.rise_time_s) speed_sq_after_rise_ += e * e, ++n_after_rise_;
  }
  if ((spec_.heading_law == HeadingLaw::kRamp && time > spec_.turn_start_s) ||
      spec_.heading_law == HeadingLaw::kSine) {
    const double e = WrapAngle(theta - heading_d);
    heading_sq_ += e * e, ++n_heading_;
  }
  if (spec_.path_kind == PathKind::kPaperLobes || spec_.name == "velocity")
    path_sq_ += (x - x_d) * (x - x_d), ++n_path_;
  SamplePath(time, x, y);
  if (IsRiding(spec_) && time >= next_loop_sample_s_) {
    next_loop_sample_s_ = time + 0.01;
    LoopErrorSample e{time, 0.0, 0.0, false, false};
    const bool along_y = spec_.heading_law == HeadingLaw::kConstant && std::fabs(spec_.heading_offset - M_PI / 2) < 1e-3;
    if (spec_.path.empty()) e.heading = WrapAngle(theta - heading_d), e.has_heading = true;
    if (!spec_.path.empty()) {
      e.lateral = last_cross_track_, e.has_lateral = true;
    } else if (along_y && spec_.path_kind == PathKind::kNone) {
      e.lateral = x - (std::isnan(spec_.reference_x) ? spec_.initial_x : spec_.reference_x), e.has_lateral = true;
    }
    loop_errors_.push_back(e);
  }
  for (size_t i = 0; i < spec_.obstacles.size(); ++i) {
    const double c = Clearance(x, y, theta, spec_.obstacles[i]);
    if (!m_.obstacle_clearance[i] || c < *m_.obstacle_clearance[i]) m_.obstacle_clearance[i] = c;
  }
  if (!spec_.obstacles.empty()) {
    bool passed = true;
    for (const Obstacle& o : spec_.obstacles) passed = passed && y > o.y + o.radius + kBoardHalfLength;
    m_.obstacles_passed = passed;
  }
  SampleEstimates(s, speed);
}

// The estimates made from this very sample against its truth; a sample whose estimate never came is left out.
void MetricsAccumulator::SampleEstimates(const CollatedSample& s, double speed) {
  const ground_truth_t& t = *s.truth;
  if (const board_state_t* b = s.board_estimate) {
    const double eh = WrapAngle(b->theta - t.board_planar[2]), es = b->speed - speed;
    est_heading_sq_ += eh * eh, est_speed_sq_ += es * es, ++n_est_;
    m_.estimator_position_drift = std::hypot(b->x - t.board_planar[0], b->y - t.board_planar[1]);
  }
  if (const robot_state_t* r = s.robot_estimate) {
    double dv2 = 0;
    for (int k = 0; k < 3; ++k) dv2 += std::pow(r->pelvis_velocity[k] - t.pelvis_velocity[k], 2);
    const double* a = r->pelvis_orientation;
    const double* b = t.pelvis_orientation;
    const double dot = std::fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    const double angle = 2.0 * std::acos(std::min(1.0, dot));
    est_vel_sq_ += dv2, est_tilt_sq_ += angle * angle, ++n_robot_est_;
    m_.estimator_pelvis_velocity_max_error =
        std::max(m_.estimator_pelvis_velocity_max_error.value_or(0.0), std::sqrt(dv2));
  }
}

// The cells of one sample's answer; a message that never came leaves its cells empty (the commas kept), never
// filled from another sample.
namespace {

void WriteEstimateCells(FILE* csv, const board_state_t* b) {
  if (b == nullptr) {
    std::fputs(",,,,", csv);
    return;
  }
  std::fprintf(csv, ",%.5f,%.5f,%.5f,%.5f", b->x, b->y, b->theta, b->speed);
}

void WriteDebugCells(FILE* csv, const controller_debug_t* d) {
  if (d == nullptr) {
    std::fputs(",,,,,,,,,,,,", csv);
    return;
  }
  for (int i = 0; i < 4; ++i) std::fprintf(csv, ",%.4f", d->friction_ratio[i]);
  for (int i = 0; i < 4; ++i) std::fprintf(csv, ",%.2f", d->normal_force[i]);
  std::fprintf(csv, ",%.5f,%.5f,%.5f,%.5f", d->lean_angle, d->gait_amplitude, d->gait_offset, d->turn_curvature);
}

void WriteCommandCells(FILE* csv, const motor_command_t* c) {
  for (int k = 0; k < kNumMotors; ++k) {
    if (c == nullptr) {
      std::fputc(',', csv);
    } else {
      std::fprintf(csv, ",%.3f", c->torque[k]);
    }
  }
}

}  // namespace

void MetricsAccumulator::WriteCsvRow(const CollatedSample& s, double speed, double heading_d, double x_d) {
  if (!csv_) return;
  const ground_truth_t& t = *s.truth;
  const double time = t.utime * 1e-6;
  std::fprintf(csv_, "%.3f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.3f,%.5f,%.5f,%.5f,%.5f", time, t.board_planar[0],
               t.board_planar[1], t.board_planar[2], t.board_planar[3], t.board_planar[4], t.board_planar[5], speed,
               IsRiding(spec_) ? DesiredSpeed(spec_, time) : 0.0, heading_d, x_d, t.pelvis_position[2],
               Tilt(t.pelvis_orientation));
  WriteEstimateCells(csv_, s.board_estimate);
  const std::array<double, 4>& ratio = (m_.fell ? after_fall_ : upright_).last_true_ratio();
  for (int i = 0; i < 4; ++i) std::fprintf(csv_, ",%.4f", ratio[i]);
  WriteDebugCells(csv_, s.debug);
  std::fprintf(csv_, ",%d", m_.fell ? 1 : 0);
  WriteCommandCells(csv_, s.command);
  std::fputc('\n', csv_);
}

void MetricsAccumulator::OnStatus(const process_status_t& s) {
  std::map<std::string, int64_t>& counters = m_.process_counters[s.process];
  for (int i = 0; i < s.num_counters; ++i) counters[s.counter_name[i]] = s.counter_value[i];
  if (s.process != "sim_bridge") return;
  auto value = [&counters](const char* name) {
    const auto it = counters.find(name);
    return it == counters.end() ? int64_t{0} : it->second;
  };
  m_.late_commands = value("commands_late");
  m_.realtime_overruns = value("realtime_overruns");
  m_.missed_deadlines = m_.late_commands + m_.realtime_overruns;
  m_.simulated_steps = value("steps");
}

// The last 10 s before the run's real end: the fall, or the last sample. A run shorter than that has no window.
void MetricsAccumulator::FinishSpeedWindow() {
  if (speeds_.empty()) return;
  const double end = m_.fell ? *m_.fall_time_s : speeds_.back().time;
  const double start = end - kSpeedWindowS;
  if (start < speeds_.front().time - 1e-9) return;
  double sum = 0, sq = 0;
  int n = 0;
  for (const SpeedSample& s : speeds_) {
    if (s.time < start - 1e-9) continue;
    const double e = s.speed - s.desired;
    sum += s.speed, sq += e * e, ++n;
  }
  if (n == 0) return;
  m_.speed_window_start_s = start;
  m_.mean_speed_last_10s = sum / n;
  m_.speed_rms_error_last_10s = std::sqrt(sq / n);
}

// Each error's trailing 1 s mean: its peak, and when its last excursion beyond the band ended.
void MetricsAccumulator::FinishLoopErrors() {
  struct Track {
    bool LoopErrorSample::*has;
    double LoopErrorSample::*value;
    double band;
    std::optional<double>*peak, *settle, *final;
  };
  const Track tracks[2] = {
      {&LoopErrorSample::has_heading, &LoopErrorSample::heading, kHeadingBand, &m_.heading_error_peak,
       &m_.heading_error_settle_time_s, &m_.heading_error_final},
      {&LoopErrorSample::has_lateral, &LoopErrorSample::lateral, kLateralBand, &m_.lateral_error_peak,
       &m_.lateral_error_settle_time_s, &m_.lateral_error_final}};
  for (const Track& k : tracks) {
    double sum = 0.0, peak = 0.0, settle = 0.0, last = 0.0;
    size_t first = 0;
    int n = 0;
    bool outside = false;
    for (size_t i = 0; i < loop_errors_.size(); ++i) {
      const LoopErrorSample& e = loop_errors_[i];
      if (!(e.*k.has)) continue;
      sum += e.*k.value, ++n;
      while (loop_errors_[first].time < e.time - 1.0 + 1e-9) {
        if (loop_errors_[first].*k.has) sum -= loop_errors_[first].*k.value, --n;
        ++first;
      }
      const double mean = std::fabs(sum / std::max(n, 1));
      peak = std::max(peak, mean);
      last = mean;
      outside = mean > k.band;
      if (outside) settle = e.time;
    }
    bool any = false;
    for (const LoopErrorSample& e : loop_errors_) any = any || e.*k.has;
    if (!any) continue;
    *k.peak = peak;
    *k.final = last;
    if (!outside) *k.settle = settle;
  }
}

void MetricsAccumulator::Finish(double wall_time_s) {
  collator_.Flush();
  FinishLoopErrors();
  m_.wall_time_s = wall_time_s;
  m_.realtime_factor = wall_time_s > 0 ? m_.sim_time_s / wall_time_s : 0;
  m_.speed_rms_error_after_rise = Rms(speed_sq_after_rise_, n_after_rise_);
  FinishSpeedWindow();
  if (!speeds_.empty()) speed_steps_.Finish(m_.fell ? *m_.fall_time_s : speeds_.back().time);
  m_.heading_rms_error = Rms(heading_sq_, n_heading_);
  m_.path_error_rms = Rms(path_sq_, n_path_);
  m_.estimator_heading_rms_error = Rms(est_heading_sq_, n_est_);
  m_.estimator_speed_rms_error = Rms(est_speed_sq_, n_est_);
  m_.estimator_pelvis_velocity_rms_error = Rms(est_vel_sq_, n_robot_est_);
  m_.estimator_pelvis_orientation_rms_error = Rms(est_tilt_sq_, n_robot_est_);
  m_.upright = upright_.figures();
  if (m_.fell) m_.after_fall = after_fall_.figures();
  if (csv_) std::fclose(csv_), csv_ = nullptr;
}

// Cross-track error of the board's centre from the path ridden (projected near the progress made, so a
// figure-eight's crossing is not jumped across), and the first time within kGoalRadius of the path's end.
void MetricsAccumulator::SamplePath(double time, double x, double y) {
  if (path_.empty()) return;
  const path_planning::PathPoint p = path_.Project(x, y, path_progress_, 0.5, 1.0);
  path_progress_ = std::max(0.0, p.s);
  last_cross_track_ = p.cross_track;
  const double e = std::fabs(p.cross_track);
  cross_track_sq_ += e * e, ++n_cross_track_;
  m_.path_cross_track_max = std::max(m_.path_cross_track_max, e);
  const path_planning::Point2 goal = path_.point(path_.size() - 1);
  const double d = std::hypot(x - goal.x, y - goal.y);
  m_.goal_distance_min = std::min(m_.goal_distance_min, d);
  // Only near the end along the path: a figure-eight ends where it starts, a closed path after most of a lap.
  const bool near_end = path_.closed() ? path_progress_ > 0.5 * path_.length() : path_progress_ > path_.length() - 1.0;
  if (m_.goal_time_s < 0 && near_end && d <= kGoalRadius) m_.goal_time_s = time;
}

// sim_bridge's sample-to-command latency (published sample -> its command received, wall clock): null when no
// sample was answered (or the simulator never reported), never zeros.
std::string MetricsAccumulator::LatencyJson() const {
  const auto sim = m_.process_counters.find("sim_bridge");
  if (sim == m_.process_counters.end()) return "null";
  const std::map<std::string, int64_t>& c = sim->second;
  const auto samples = c.find("latency_samples");
  if (samples == c.end() || samples->second <= 0) return "null";
  std::ostringstream o;
  o << "{\"samples\": " << samples->second;
  for (const char* key : {"p50", "p90", "p99", "max"}) {
    const auto it = c.find(std::string("latency_") + key + "_us");
    o << ", \"" << key << "\": ";
    if (it == c.end()) {
      o << "null";
    } else {
      o << it->second;
    }
  }
  o << "}";
  return o.str();
}

// How each sample's parts were paired by sample_seq (sample_collator.h): every count is 0 but samples in a lockstep
// run that lost nothing.
std::string MetricsAccumulator::CollationJson() const {
  const CollationCounts& c = collator_.counts();
  std::ostringstream o;
  o << "{\"samples\": " << c.samples << ", \"without_robot_estimate\": " << c.without_robot_estimate
    << ", \"without_board_estimate\": " << c.without_board_estimate << ", \"without_command\": " << c.without_command
    << ", \"without_debug\": " << c.without_debug << ", \"damping_answers\": " << c.damping_answers
    << ", \"repeated_messages\": " << c.repeated_messages << ", \"late_messages\": " << c.late_messages
    << ", \"without_truth\": " << c.without_truth << "}";
  return o.str();
}

std::string MetricsAccumulator::ToJson() const {
  std::ostringstream o;
  o.precision(6);
  auto field = [&o](const char* name, const auto& value) {
    o << "  \"" << name << "\": ";
    WriteJson(o, value);
    o << ",\n";
  };
  o << "{\n";
  field("scenario", spec_.name);
  field("scene_file", m_.scene_file);
  field("lean", spec_.lean);
  field("friction_coefficient", spec_.friction_coefficient);
  field("desired_speed", spec_.desired_speed);
  field("slope", spec_.slope);
  field("rolling_resistance", spec_.rolling_resistance);
  field("bindings", spec_.bindings);
  field("time", m_.sim_time_s);
  field("wall_time_s", m_.wall_time_s);
  field("realtime_factor", m_.realtime_factor);
  field("fell", m_.fell);
  field("fall_time_s", m_.fall_time_s);
  field("pelvis_height_error_max", m_.pelvis_height_error_max);
  field("board_displacement_max", m_.board_displacement_max);
  field("rise_time_s", m_.rise_time_s);
  field("speed_rms_error_after_rise", m_.speed_rms_error_after_rise);
  field("speed_window_start_s", m_.speed_window_start_s);
  field("speed_rms_error_last_10s", m_.speed_rms_error_last_10s);
  field("mean_speed_last_10s", m_.mean_speed_last_10s);
  field("lateral_drift_max", m_.lateral_drift_max);
  field("heading_rms_error", m_.heading_rms_error);
  field("path_error_rms", m_.path_error_rms);
  field("heading_error_peak", m_.heading_error_peak);
  field("heading_error_settle_time_s", m_.heading_error_settle_time_s);
  field("lateral_error_peak", m_.lateral_error_peak);
  field("lateral_error_settle_time_s", m_.lateral_error_settle_time_s);
  field("heading_error_final", m_.heading_error_final);
  field("lateral_error_final", m_.lateral_error_final);
  o << "  \"loop_error_bands\": {\"heading\": " << kHeadingBand << ", \"lateral\": " << kLateralBand << "},\n";
  o << "  \"variation\": " << (m_.variation_json.empty() ? std::string("null") : m_.variation_json) << ",\n";
  o << "  \"obstacles\": [";
  for (size_t i = 0; i < spec_.obstacles.size(); ++i)
    o << (i ? ", " : "") << "[" << spec_.obstacles[i].x << ", " << spec_.obstacles[i].y << ", "
      << spec_.obstacles[i].radius << "]";
  o << "],\n";
  field("min_obstacle_clearance", m_.obstacle_clearance);
  field("obstacles_passed", m_.obstacles_passed);
  // The upright part's contact figures at the top level; the part after a fall apart.
  WriteContactFiguresJson(m_.upright, "  ", true, o);
  o << "  \"after_fall\": ";
  if (m_.after_fall) {
    o << "{\n";
    WriteContactFiguresJson(*m_.after_fall, "    ", false, o);
    o << "  },\n";
  } else {
    o << "null,\n";
  }
  field("estimator_heading_rms_error", m_.estimator_heading_rms_error);
  field("estimator_speed_rms_error", m_.estimator_speed_rms_error);
  field("estimator_position_drift", m_.estimator_position_drift);
  field("estimator_pelvis_velocity_rms_error", m_.estimator_pelvis_velocity_rms_error);
  field("estimator_pelvis_velocity_max_error", m_.estimator_pelvis_velocity_max_error);
  field("estimator_pelvis_orientation_rms_error", m_.estimator_pelvis_orientation_rms_error);
  o << "  \"collation\": " << CollationJson() << ",\n";
  // The controller's stale-state damping (seq -1) after the simulation stopped, for as long as the runner went on
  // listening: a wall-clock figure.
  field("messages_without_sample", collator_.counts().messages_without_sample);
  field("late_commands", m_.late_commands);
  field("realtime_overruns", m_.realtime_overruns);
  field("missed_deadlines", m_.missed_deadlines);
  field("simulated_steps", m_.simulated_steps);
  o << "  \"sample_to_command_latency_us\": " << LatencyJson() << ",\n";
  // Path metrics: null without a path, or when the run never came near its end.
  auto number_or_null = [&o](bool valid, double v) {
    if (valid) o << v; else o << "null";
  };
  const bool has_path = !path_.empty();
  o << "  \"path_points\": " << spec_.path.size() << ",\n  \"path_cross_track_rms\": ";
  number_or_null(has_path && n_cross_track_ > 0, n_cross_track_ ? std::sqrt(cross_track_sq_ / n_cross_track_) : 0);
  o << ",\n  \"path_cross_track_max\": ";
  number_or_null(has_path && n_cross_track_ > 0, m_.path_cross_track_max);
  o << ",\n  \"goal\": ";
  if (has_path) {
    o << "[" << path_.point(path_.size() - 1).x << ", " << path_.point(path_.size() - 1).y << "]";
  } else {
    o << "null";
  }
  o << ",\n  \"goal_reached\": " << (has_path ? (m_.goal_time_s >= 0 ? "true" : "false") : "null");
  o << ",\n  \"goal_time_s\": ";
  number_or_null(m_.goal_time_s >= 0, m_.goal_time_s);
  o << ",\n  \"goal_distance_min\": ";
  number_or_null(has_path && n_cross_track_ > 0, m_.goal_distance_min);
  o << ",\n";
  o << "  \"speed_steps\": " << speed_steps_.ToJson() << ",\n";
  o << "  \"process_counters\": {";
  const char* process_sep = "";
  for (const auto& [process, counters] : m_.process_counters) {
    o << process_sep << "\n    \"" << process << "\": {";
    const char* sep = "";
    for (const auto& [name, value] : counters) {
      o << sep << "\"" << name << "\": " << value;
      sep = ", ";
    }
    o << "}";
    process_sep = ",";
  }
  o << "\n  }\n}\n";
  return o.str();
}

}  // namespace csb::scenario
