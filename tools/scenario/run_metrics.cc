#include "run_metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <csb/cassie_joints.h>

namespace csb::scenario {
namespace {

constexpr double kBoardHalfLength = 0.195;  // m, along the board axis: pads at +-0.135 m, 0.12 m long
constexpr double kBoardHalfWidth = 0.11;    // m, pads 0.22 m wide
// The simulated foot-pad friction is the scenario's mu, so a contact cannot hold a ratio above it: a ratio at the
// cone (within 2 %) is a sliding contact. (MuJoCo's pyramidal cone lets the ratio reach a little above mu along
// the diagonals; that counts too.)
constexpr double kAtTheCone = 0.98;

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

double Wrap(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

MetricsAccumulator::MetricsAccumulator(const ScenarioSpec& spec) : spec_(spec) {
  m_.obstacle_clearance.assign(spec.obstacles.size(), 1e9);
}

bool MetricsAccumulator::OpenCsv(const std::string& path) {
  csv_ = std::fopen(path.c_str(), "w");
  if (!csv_) return false;
  std::fprintf(csv_,
               "t,x,y,theta,psi,phi_b,phi_f,speed,speed_d,heading_d,x_d,pelvis_z,tilt,est_x,est_y,est_theta,"
               "est_speed,fr_true_0,fr_true_1,fr_true_2,fr_true_3,fr_solved_0,fr_solved_1,fr_solved_2,fr_solved_3,"
               "fn_solved_0,fn_solved_1,fn_solved_2,fn_solved_3,lean,gait_amplitude,gait_offset,curvature");
  for (int k = 0; k < kNumMotors; ++k) std::fprintf(csv_, ",tau_%d", k);
  std::fprintf(csv_, "\n");
  return true;
}

void MetricsAccumulator::OnTruth(const ground_truth_t& t) {
  if (!started_) {
    started_ = true;
    x0_ = t.board_planar[0];
    y0_ = t.board_planar[1];
    m_.pelvis_z0 = t.pelvis_position[2];
    next_sample_us_ = t.utime;
  }
  if (t.utime < next_sample_us_) return;
  next_sample_us_ = t.utime + 10000;
  Sample(t);
}

void MetricsAccumulator::Sample(const ground_truth_t& t) {
  const double time = t.utime * 1e-6;
  m_.sim_time_s = time;
  const double x = t.board_planar[0], y = t.board_planar[1], theta = t.board_planar[2];
  // Signed, along the board's heading: a board rolling backwards is slow, not fast.
  const double speed = t.board_planar_rate[0] * std::cos(theta) + t.board_planar_rate[1] * std::sin(theta);
  const double z = t.pelvis_position[2], tilt = Tilt(t.pelvis_orientation);
  // Judged on the pelvis above the board, not above the world's origin: on a slope the ground itself falls away.
  const double height_above_board = z - t.board_position[2];
  if (!started_height_) started_height_ = true, height_above_board0_ = height_above_board;
  if (!m_.fell && (height_above_board < height_above_board0_ - 0.3 || tilt > 0.7)) {
    m_.fell = true;
    m_.fall_time_s = time;
  }
  m_.pelvis_height_error_max =
      std::max(m_.pelvis_height_error_max, std::fabs(height_above_board - height_above_board0_));
  m_.board_displacement_max = std::max(m_.board_displacement_max, std::hypot(x - x0_, y - y0_));
  m_.lateral_drift_max = std::max(m_.lateral_drift_max, std::fabs(x - x0_));

  const bool riding = spec_.name != "stand" && spec_.name != "push";
  if (riding) {
    const double desired = DesiredSpeed(spec_, time);
    if (!m_.fell) speed_steps_.Add(time, speed, desired);
    if (m_.rise_time_s < 0 && speed >= 0.9 * spec_.desired_speed) m_.rise_time_s = time;
    const double e = speed - desired;
    if (m_.rise_time_s >= 0) speed_sq_after_rise_ += e * e, ++n_after_rise_;
    if (time >= spec_.duration_s - 10.0) speed_sq_last10_ += e * e, speed_sum_last10_ += speed, ++n_last10_;
  }
  double rate = 0;
  const double heading_d = DesiredHeading(spec_, time, &rate);
  if ((spec_.name == "circle" && time > spec_.turn_start_s) || spec_.name == "sinusoid") {
    const double e = Wrap(theta - heading_d);
    heading_sq_ += e * e, ++n_heading_;
  }
  double slope = 0, second = 0;
  const double x_d = spec_.name == "obstacles" ? DesiredLateral(spec_, y, &slope, &second) : x0_;
  if (spec_.name == "obstacles" || spec_.name == "velocity") path_sq_ += (x - x_d) * (x - x_d), ++n_path_;
  for (size_t i = 0; i < spec_.obstacles.size(); ++i)
    m_.obstacle_clearance[i] = std::min(m_.obstacle_clearance[i], Clearance(x, y, theta, spec_.obstacles[i]));
  if (!spec_.obstacles.empty()) {
    bool passed = true;
    for (const Obstacle& o : spec_.obstacles) passed = passed && y > o.y + o.radius + kBoardHalfLength;
    m_.obstacles_passed = passed;
  }

  std::array<double, 4> fr_true{};
  bool exceeded = false;
  for (int i = 0; i < 4; ++i) {
    const double fn = t.foot_force[3 * i + 2];
    if (t.foot_in_contact[i] && fn > 5.0) {
      fr_true[i] = std::hypot(t.foot_force[3 * i], t.foot_force[3 * i + 1]) / fn;
      m_.friction_ratio_max_true[i] = std::max(m_.friction_ratio_max_true[i], fr_true[i]);
      exceeded = exceeded || fr_true[i] >= kAtTheCone * spec_.friction_coefficient;
    }
    if (time >= 1.0) m_.normal_force_min_true = std::min(m_.normal_force_min_true, t.foot_in_contact[i] ? fn : 0.0);
    if (debug_.utime > 0) {
      m_.friction_ratio_max_solved[i] = std::max(m_.friction_ratio_max_solved[i], debug_.friction_ratio[i]);
      m_.normal_force_min_solved = std::min(m_.normal_force_min_solved, debug_.normal_force[i]);
    }
  }
  if (exceeded) {
    ++m_.slip_events;
    if (m_.friction_exceed_time_s < 0) m_.friction_exceed_time_s = time;
  }
  if (debug_.qp_status == 1) ++m_.qp_fallbacks;
  for (int k = 0; k < kNumMotors; ++k)
    m_.torque_limit_ratio_max =
        std::max(m_.torque_limit_ratio_max, std::fabs(command_.torque[k]) / kMotorTorqueLimit[k]);

  if (have_est_) {
    const double eh = Wrap(board_est_.theta - theta), es = board_est_.speed - speed;
    est_heading_sq_ += eh * eh, est_speed_sq_ += es * es, ++n_est_;
    m_.estimator_position_drift = std::hypot(board_est_.x - x, board_est_.y - y);
  }

  if (have_robot_est_) {
    double dv2 = 0;
    for (int k = 0; k < 3; ++k) dv2 += std::pow(robot_est_.pelvis_velocity[k] - t.pelvis_velocity[k], 2);
    const double* a = robot_est_.pelvis_orientation;
    const double* b = t.pelvis_orientation;
    const double dot = std::fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    const double angle = 2.0 * std::acos(std::min(1.0, dot));
    est_vel_sq_ += dv2, est_tilt_sq_ += angle * angle, ++n_robot_est_;
    m_.estimator_pelvis_velocity_max_error = std::max(m_.estimator_pelvis_velocity_max_error, std::sqrt(dv2));
  }

  if (csv_) {
    std::fprintf(csv_, "%.3f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.3f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f", time, x,
                 y, theta, t.board_planar[3], t.board_planar[4], t.board_planar[5], speed,
                 riding ? DesiredSpeed(spec_, time) : 0.0, heading_d, x_d, z, tilt, board_est_.x, board_est_.y,
                 board_est_.theta, board_est_.speed);
    for (int i = 0; i < 4; ++i) std::fprintf(csv_, ",%.4f", fr_true[i]);
    for (int i = 0; i < 4; ++i) std::fprintf(csv_, ",%.4f", debug_.friction_ratio[i]);
    for (int i = 0; i < 4; ++i) std::fprintf(csv_, ",%.2f", debug_.normal_force[i]);
    std::fprintf(csv_, ",%.5f,%.5f,%.5f,%.5f", debug_.lean_angle, debug_.gait_amplitude, debug_.gait_offset,
                 debug_.turn_curvature);
    for (int k = 0; k < kNumMotors; ++k) std::fprintf(csv_, ",%.3f", command_.torque[k]);
    std::fprintf(csv_, "\n");
  }
}

void MetricsAccumulator::OnStatus(const process_status_t& s) {
  std::map<std::string, int64_t>& counters = m_.process_counters[s.process];
  for (int i = 0; i < s.num_counters; ++i) counters[s.counter_name[i]] = s.counter_value[i];
  if (s.process == "sim_bridge") {
    m_.missed_deadlines = 0;
    for (const char* name : {"commands_late", "realtime_overruns"}) {
      const auto it = counters.find(name);
      if (it != counters.end()) m_.missed_deadlines += it->second;
    }
  }
}

void MetricsAccumulator::Finish(double wall_time_s) {
  m_.wall_time_s = wall_time_s;
  m_.realtime_factor = wall_time_s > 0 ? m_.sim_time_s / wall_time_s : 0;
  auto rms = [](double sq, int n) { return n > 0 ? std::sqrt(sq / n) : 0.0; };
  m_.speed_rms_error_after_rise = rms(speed_sq_after_rise_, n_after_rise_);
  m_.speed_rms_error_last_10s = rms(speed_sq_last10_, n_last10_);
  m_.mean_speed_last_10s = n_last10_ > 0 ? speed_sum_last10_ / n_last10_ : 0.0;
  m_.heading_rms_error = rms(heading_sq_, n_heading_);
  m_.path_error_rms = rms(path_sq_, n_path_);
  m_.estimator_heading_rms_error = rms(est_heading_sq_, n_est_);
  m_.estimator_speed_rms_error = rms(est_speed_sq_, n_est_);
  m_.estimator_pelvis_velocity_rms_error = rms(est_vel_sq_, n_robot_est_);
  m_.estimator_pelvis_orientation_rms_error = rms(est_tilt_sq_, n_robot_est_);
  if (csv_) std::fclose(csv_), csv_ = nullptr;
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

std::string MetricsAccumulator::ToJson() const {
  std::ostringstream o;
  o.precision(6);
  auto arr = [&o](const auto& a) {
    o << "[";
    for (size_t i = 0; i < a.size(); ++i) o << (i ? ", " : "") << a[i];
    o << "]";
  };
  o << "{\n  \"scenario\": \"" << spec_.name << "\",\n";
  o << "  \"lean\": " << (spec_.lean ? "true" : "false") << ",\n";
  o << "  \"friction_coefficient\": " << spec_.friction_coefficient << ",\n";
  o << "  \"time\": " << m_.sim_time_s << ",\n  \"wall_time_s\": " << m_.wall_time_s << ",\n";
  o << "  \"realtime_factor\": " << m_.realtime_factor << ",\n";
  o << "  \"fell\": " << (m_.fell ? "true" : "false") << ",\n  \"fall_time_s\": " << m_.fall_time_s << ",\n";
  o << "  \"pelvis_height_error_max\": " << m_.pelvis_height_error_max << ",\n";
  o << "  \"board_displacement_max\": " << m_.board_displacement_max << ",\n";
  o << "  \"rise_time_s\": " << m_.rise_time_s << ",\n";
  o << "  \"speed_rms_error_after_rise\": " << m_.speed_rms_error_after_rise << ",\n";
  o << "  \"speed_rms_error_last_10s\": " << m_.speed_rms_error_last_10s << ",\n";
  o << "  \"mean_speed_last_10s\": " << m_.mean_speed_last_10s << ",\n";
  o << "  \"lateral_drift_max\": " << m_.lateral_drift_max << ",\n";
  o << "  \"heading_rms_error\": " << m_.heading_rms_error << ",\n";
  o << "  \"path_error_rms\": " << m_.path_error_rms << ",\n";
  o << "  \"obstacles\": [";
  for (size_t i = 0; i < spec_.obstacles.size(); ++i)
    o << (i ? ", " : "") << "[" << spec_.obstacles[i].x << ", " << spec_.obstacles[i].y << ", " << spec_.obstacles[i].radius << "]";
  o << "],\n";
  o << "  \"min_obstacle_clearance\": ";
  arr(m_.obstacle_clearance);
  o << ",\n  \"obstacles_passed\": " << (m_.obstacles_passed ? "true" : "false") << ",\n";
  o << "  \"friction_ratio_max_true\": ";
  arr(m_.friction_ratio_max_true);
  o << ",\n  \"friction_ratio_max_solved\": ";
  arr(m_.friction_ratio_max_solved);
  o << ",\n  \"friction_exceed_time_s\": " << m_.friction_exceed_time_s << ",\n";
  o << "  \"slip_events\": " << m_.slip_events << ",\n";
  o << "  \"normal_force_min_solved\": " << m_.normal_force_min_solved << ",\n";
  o << "  \"normal_force_min_true\": " << m_.normal_force_min_true << ",\n";
  o << "  \"torque_limit_ratio_max\": " << m_.torque_limit_ratio_max << ",\n";
  o << "  \"qp_fallbacks\": " << m_.qp_fallbacks << ",\n";
  o << "  \"estimator_heading_rms_error\": " << m_.estimator_heading_rms_error << ",\n";
  o << "  \"estimator_speed_rms_error\": " << m_.estimator_speed_rms_error << ",\n";
  o << "  \"estimator_position_drift\": " << m_.estimator_position_drift << ",\n";
  o << "  \"estimator_pelvis_velocity_rms_error\": " << m_.estimator_pelvis_velocity_rms_error << ",\n";
  o << "  \"estimator_pelvis_velocity_max_error\": " << m_.estimator_pelvis_velocity_max_error << ",\n";
  o << "  \"estimator_pelvis_orientation_rms_error\": " << m_.estimator_pelvis_orientation_rms_error << ",\n";
  o << "  \"missed_deadlines\": " << m_.missed_deadlines << ",\n";
  o << "  \"sample_to_command_latency_us\": " << LatencyJson() << ",\n";
  o << "  \"slope\": " << spec_.slope << ",\n";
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
