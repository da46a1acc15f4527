// Runs the real sim_bridge (lockstep, sensor noise on), estimator and controller (--mode stand) binaries over LCM in
// a private network namespace: the balance controller closes the loop on the estimate, a lateral push sets the
// board rolling, and every estimate is compared with the simulator's ground truth of the same sample.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <csb/lcm_util/lcm.h>
#include <csb/board_state_t.hpp>
#include <csb/cassie_joints.h>
#include <csb/channels.h>
#include <csb/ground_truth_t.hpp>
#include <csb/lcm_util/lcm_handle.h>
#include <csb/lcm_util/status_publisher.h>
#include <csb/process/child_process.h>
#include <csb/process_status_t.hpp>
#include <csb/robot_state_t.hpp>

namespace csb {
namespace {

constexpr const char* kUrl = channel::kDefaultLcmUrl;
constexpr double kDuration = 20.0;  // simulated s
constexpr double kSettle = 0.05;    // s: the first samples (filter start, drop onto the pads) are not compared
// The scenario runner's push (100 N along the board for 0.1 s), at 6 s: the board then rolls at about 0.27 m/s.
constexpr char kPush[] = "6,0.1,0,100,0";
constexpr double kRadToDeg = 180.0 / M_PI;

double Wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

struct ErrorStats {
  double sum_sq = 0.0, worst = 0.0;
  int n = 0;
  void Add(double e) {
    sum_sq += e * e;
    worst = std::max(worst, std::abs(e));
    ++n;
  }
  double Rms() const { return n ? std::sqrt(sum_sq / n) : 0.0; }
};

struct Comparison {
  ErrorStats attitude_deg, tilt_deg, yaw_deg, velocity, angular_velocity, joint_angle;
  ErrorStats heading_deg, speed, pad_angle_deg, psi_deg;
  int compared = 0;
  int ok_statuses = 0, stale_statuses = 0, other_statuses = 0;  // estimator status while comparing
  double truth_speed_max = 0.0, truth_heading_change_deg = 0.0, truth_pelvis_z_min = 1e9;
};

Eigen::Quaterniond Quat(const double (&wxyz)[4]) { return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); }

double YawOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

// Observer of the loop: the controller answers each estimate; this only records the estimate against the truth.
class Observer {
 public:
  explicit Observer(lcm::LCM* lcm) {
    lcm->subscribe(channel::kGroundTruth, &Observer::OnTruth, this);
    lcm->subscribe(channel::kRobotState, &Observer::OnRobotState, this);
    lcm->subscribe(channel::kBoardState, &Observer::OnBoardState, this);
    lcm->subscribe(std::string(channel::kStatusPrefix) + "estimator", &Observer::OnStatus, this);
  }

  Comparison result;

 private:
  // Truth, robot state and board state of one sample are compared once all three have come: over mpudpm each
  // channel has its own socket, so they arrive in any order.
  void OnTruth(const lcm::ReceiveBuffer*, const std::string&, const ground_truth_t* m) {
    if (!have_start_heading_) start_heading_ = m->board_planar[2];
    have_start_heading_ = true;
    Keep(&truth_, m->sample_seq, *m);
  }
  void OnRobotState(const lcm::ReceiveBuffer*, const std::string&, const robot_state_t* m) {
    Keep(&robot_, m->sample_seq, *m);
  }
  void OnBoardState(const lcm::ReceiveBuffer*, const std::string&, const board_state_t* m) {
    Keep(&board_, m->sample_seq, *m);
  }
  template <typename T>
  void Keep(std::map<int64_t, T>* messages, int64_t seq, const T& m) {
    (*messages)[seq] = m;
    if (messages->size() > 200) messages->erase(messages->begin());
    const auto t = truth_.find(seq);
    const auto r = robot_.find(seq);
    const auto b = board_.find(seq);
    if (t == truth_.end() || r == robot_.end() || b == board_.end()) return;
    Compare(t->second, r->second, b->second);
    truth_.erase(t), robot_.erase(r), board_.erase(b);
  }
  void OnStatus(const lcm::ReceiveBuffer*, const std::string&, const process_status_t* m) {
    if (!comparing_) return;
    // In lockstep the simulator may be slower than real time, so a wall-time gap (STALE_INPUT) is no fault here.
    if (m->state == process_status_t::STATE_OK) {
      ++result.ok_statuses;
    } else if (m->state == process_status_t::STATE_STALE_INPUT) {
      ++result.stale_statuses;
    } else {
      ++result.other_statuses;
      std::printf("estimator status %d: %s\n", m->state, m->detail.c_str());
    }
  }

  void Compare(const ground_truth_t& g, const robot_state_t& est, const board_state_t& be) {
    const double t = 1e-6 * static_cast<double>(g.utime);
    comparing_ = t >= kSettle;
    if (!comparing_) return;
    Comparison& r = result;
    ++r.compared;
    const Eigen::Quaterniond qe = Quat(est.pelvis_orientation), qt = Quat(g.pelvis_orientation);
    const double attitude = Eigen::AngleAxisd(qt.conjugate() * qe).angle();
    // Tilt: the angle between the world vertical seen in the estimated and in the true pelvis frame.
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up_e = qe.normalized().conjugate() * up, up_t = qt.normalized().conjugate() * up;
    const double tilt = std::atan2(up_e.cross(up_t).norm(), up_e.dot(up_t));
    const double velocity = (Eigen::Vector3d(est.pelvis_velocity) - Eigen::Vector3d(g.pelvis_velocity)).norm();
    const double heading = Wrap(be.theta - g.board_planar[2]);
    const double truth_speed = std::hypot(g.board_planar_rate[0], g.board_planar_rate[1]);
    r.attitude_deg.Add(attitude * kRadToDeg);
    r.tilt_deg.Add(tilt * kRadToDeg);
    r.yaw_deg.Add(Wrap(YawOf(qe) - YawOf(qt)) * kRadToDeg);
    r.velocity.Add(velocity);
    r.angular_velocity.Add(
        (Eigen::Vector3d(est.pelvis_angular_velocity) - Eigen::Vector3d(g.pelvis_angular_velocity)).norm());
    for (int i = 0; i < kNumLegJoints; ++i) r.joint_angle.Add(est.joint_position[i] - g.joint_position[i]);
    r.heading_deg.Add(heading * kRadToDeg);
    r.speed.Add(be.speed - truth_speed);
    r.pad_angle_deg.Add(std::max(std::abs(be.phi_b - g.board_planar[4]), std::abs(be.phi_f - g.board_planar[5])) *
                        kRadToDeg);
    r.psi_deg.Add(Wrap(be.psi - g.board_planar[3]) * kRadToDeg);
    if (r.compared % 4000 == 0) {  // one line per 2 simulated seconds, for the log
      std::printf("t %5.1f  pelvis z %.3f  attitude err %.3f deg (tilt %.4f)  velocity err %.4f m/s  heading err "
                  "%.3f deg  psi err %.3f deg  board speed %.3f (est %.3f)\n",
                  t, g.pelvis_position[2], attitude * kRadToDeg, tilt * kRadToDeg, velocity, heading * kRadToDeg,
                  Wrap(be.psi - g.board_planar[3]) * kRadToDeg, truth_speed, be.speed);
    }
    r.truth_speed_max = std::max(r.truth_speed_max, truth_speed);
    r.truth_heading_change_deg =
        std::max(r.truth_heading_change_deg, std::abs(Wrap(g.board_planar[2] - start_heading_)) * kRadToDeg);
    r.truth_pelvis_z_min = std::min(r.truth_pelvis_z_min, g.pelvis_position[2]);
  }

  std::map<int64_t, ground_truth_t> truth_;
  std::map<int64_t, robot_state_t> robot_;
  std::map<int64_t, board_state_t> board_;
  bool comparing_ = false;
  bool have_start_heading_ = false;
  double start_heading_ = 0.0;
};

void Print(const char* name, const ErrorStats& s, const char* unit) {
  std::printf("  %-26s RMS %9.5f  worst %9.5f %s\n", name, s.Rms(), s.worst, unit);
}

TEST(EstimatorProcess, EstimatesTrackGroundTruthWhileTheControllerBalances) {
  // sim_bridge samples the board with every second robot sample; the estimator pairs the two by sample number as
  // the scenario runner has it do (over mpudpm they arrive on separate sockets, in any order).
  process::ChildProcess estimator({CSB_ESTIMATOR_BIN, "--lcm-url", kUrl, "--board-every", "2"},
                                  "estimator_process_estimator.log");
  ASSERT_TRUE(estimator.started());
  process::ChildProcess controller({CSB_CONTROLLER_BIN, "--lcm-url", kUrl, "--mode", "stand"},
                                   "estimator_process_controller.log");
  ASSERT_TRUE(controller.started());
  csb::Lcm lcm(kUrl);
  ASSERT_TRUE(lcm.good());
  Observer observer(&lcm);
  HandleAvailable(&lcm, 300);  // let the estimator and the controller subscribe before the first sample
  process::ChildProcess sim({CSB_SIM_BRIDGE_BIN, "--lockstep", "--duration", std::to_string(kDuration), "--seed", "3",
                             "--push", kPush, "--lcm-url", kUrl},
                            "estimator_process_sim_bridge.log");
  ASSERT_TRUE(sim.started());
  const int64_t deadline = MonotonicMicros() + CSB_TEST_TIME_SCALE * 120 * 1000000LL;  // sanitizers run slower
  while (sim.Running() && MonotonicMicros() < deadline) HandleAvailable(&lcm, 5);
  ASSERT_EQ(sim.Wait(5.0), 0) << process::ReadFile("estimator_process_sim_bridge.log");
  HandleAvailable(&lcm, 200);
  controller.Signal(SIGTERM);
  estimator.Signal(SIGTERM);
  controller.Wait(5.0);
  EXPECT_EQ(estimator.Wait(5.0), 0) << process::ReadFile("estimator_process_estimator.log");

  const Comparison& r = observer.result;
  std::printf("estimator statuses: %d OK, %d stale (wall-time gaps), %d other\n", r.ok_statuses, r.stale_statuses,
              r.other_statuses);
  std::printf("compared %d samples; truth: lowest pelvis %.3f m, max board speed %.3f m/s, max heading change "
              "%.2f deg\n",
              r.compared, r.truth_pelvis_z_min, r.truth_speed_max, r.truth_heading_change_deg);
  Print("pelvis attitude", r.attitude_deg, "deg");
  Print("pelvis tilt", r.tilt_deg, "deg");
  Print("pelvis yaw", r.yaw_deg, "deg");
  Print("pelvis velocity", r.velocity, "m/s");
  Print("pelvis angular velocity", r.angular_velocity, "rad/s");
  Print("joint angles", r.joint_angle, "rad");
  Print("board heading", r.heading_deg, "deg");
  Print("board speed", r.speed, "m/s");
  Print("pad angles", r.pad_angle_deg, "deg");
  Print("psi", r.psi_deg, "deg");

  // The loop ran to the end on the estimate: every sample estimated and compared, Cassie still standing, and the
  // push made the board roll (so speed and heading were exercised).
  EXPECT_GT(r.compared, static_cast<int>(0.98 * (kDuration - kSettle) / 0.0005));
  EXPECT_GT(r.truth_pelvis_z_min, 1.0);
  EXPECT_GT(r.truth_speed_max, 0.2);
  // Bounds (docs/estimator.md, integration test). Tilt is what the balance controller feels; the IMU's own
  // orientation output pins it. The pelvis yaw follows the board heading through the feet's headings on the
  // pads, so its error is about the board heading's, while psi (their difference) stays far smaller.
  EXPECT_LT(r.tilt_deg.Rms(), 0.01);
  EXPECT_LT(r.tilt_deg.worst, 0.05);
  EXPECT_LT(r.attitude_deg.Rms(), 0.5);
  EXPECT_LT(r.attitude_deg.worst, 1.0);
  EXPECT_LT(r.velocity.Rms(), 0.02);
  EXPECT_LT(r.velocity.worst, 0.15);
  EXPECT_LT(r.angular_velocity.Rms(), 0.005);
  EXPECT_LT(r.joint_angle.worst, 0.002);  // encoder noise 2e-4 rad, quantisation 2.4e-5 rad
  EXPECT_LT(r.heading_deg.Rms(), 0.5);
  EXPECT_LT(r.heading_deg.worst, 1.0);
  EXPECT_LT(r.speed.Rms(), 0.02);
  EXPECT_LT(r.speed.worst, 0.1);
  EXPECT_LT(r.pad_angle_deg.worst, 0.1);
  EXPECT_LT(r.psi_deg.Rms(), 0.2);
  EXPECT_LT(r.psi_deg.worst, 0.5);
  EXPECT_GT(r.ok_statuses, 0);
  EXPECT_EQ(r.other_statuses, 0) << "estimator diverged or faulted while running";
}

TEST(EstimatorProcess, FromTruthWithoutSimulatorRefusesToStart) {
  process::ChildProcess relay({CSB_ESTIMATOR_BIN, "--from-truth", "--lcm-url", kUrl}, "estimator_from_truth.log");
  ASSERT_TRUE(relay.started());
  const int code = relay.Wait(10.0);
  EXPECT_NE(code, 0);
  EXPECT_NE(code, -1) << "still running after 10 s";
  EXPECT_NE(process::ReadFile("estimator_from_truth.log").find("no ground truth"), std::string::npos);
}

}  // namespace
}  // namespace csb
