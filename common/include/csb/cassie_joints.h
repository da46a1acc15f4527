// Joint, motor and contact-point ordering of Cassie, written once for the whole stack: the LCM messages, the
// reduced URDF, the MuJoCo model's actuators and every library index through these names.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace csb {

// The 10 motors, in the robot's own order (cassie_user_in_t.torque, cassie_out_t leg drives).
enum Motor : int {
  kLeftHipRollMotor = 0, kLeftHipYawMotor, kLeftHipPitchMotor, kLeftKneeMotor, kLeftFootMotor,
  kRightHipRollMotor, kRightHipYawMotor, kRightHipPitchMotor, kRightKneeMotor, kRightFootMotor,
};
inline constexpr int kNumMotors = 10;
inline constexpr int kMotorsPerLeg = 5;

// The 14 leg joints of the reduced (controller) model, 7 per leg, left leg first.
enum Joint : int {
  kLeftHipRoll = 0, kLeftHipYaw, kLeftHipPitch, kLeftKnee, kLeftShin, kLeftTarsus, kLeftToe,
  kRightHipRoll, kRightHipYaw, kRightHipPitch, kRightKnee, kRightShin, kRightTarsus, kRightToe,
};
inline constexpr int kNumLegJoints = 14;
inline constexpr int kJointsPerLeg = 7;
inline constexpr int kNumFloatingBaseDofs = 6;
inline constexpr int kNumReducedDofs = kNumFloatingBaseDofs + kNumLegJoints;  // nv of the reduced model: 20

// Joint names as they appear in the reduced URDF and in the MuJoCo model.
inline constexpr std::array<std::string_view, kNumLegJoints> kJointNames = {
    "left_hip_roll",  "left_hip_yaw",  "left_hip_pitch",  "left_knee",  "left_shin",  "left_tarsus",  "left_toe",
    "right_hip_roll", "right_hip_yaw", "right_hip_pitch", "right_knee", "right_shin", "right_tarsus", "right_toe",
};

// The actuated joint that each motor drives.
inline constexpr std::array<Joint, kNumMotors> kMotorJoint = {
    kLeftHipRoll,  kLeftHipYaw,  kLeftHipPitch,  kLeftKnee,  kLeftToe,
    kRightHipRoll, kRightHipYaw, kRightHipPitch, kRightKnee, kRightToe,
};

// Motor names, also the MuJoCo actuator names, in motor order.
inline constexpr std::array<std::string_view, kNumMotors> kMotorNames = {
    "left_hip_roll_motor",  "left_hip_yaw_motor",  "left_hip_pitch_motor",  "left_knee_motor",  "left_foot_motor",
    "right_hip_roll_motor", "right_hip_yaw_motor", "right_hip_pitch_motor", "right_knee_motor", "right_foot_motor",
};

// Joint encoders of robot_output_t.joint_position: shin, tarsus, foot per leg.
enum Encoder : int {
  kLeftShinEncoder = 0, kLeftTarsusEncoder, kLeftFootEncoder,
  kRightShinEncoder, kRightTarsusEncoder, kRightFootEncoder,
};
inline constexpr int kNumEncoders = 6;

// Springs of robot_state_t.spring_deflection.
enum Spring : int { kLeftShinSpring = 0, kLeftHeelSpring, kRightShinSpring, kRightHeelSpring };
inline constexpr int kNumSprings = 4;

// The four foot contact points (two per foot, toe and heel), in every 4- or 12-element array of the stack.
enum ContactPoint : int { kLeftToePoint = 0, kLeftHeelPoint, kRightToePoint, kRightHeelPoint };
inline constexpr int kNumContactPoints = 4;
inline constexpr std::array<std::string_view, kNumContactPoints> kContactPointNames = {
    "left_toe_point", "left_heel_point", "right_toe_point", "right_heel_point"};

// Joint-side torque limits of the drives (N m), motor order: the robot clamps to these.
inline constexpr std::array<double, kNumMotors> kMotorTorqueLimit = {
    112.5, 112.5, 195.2, 195.2, 45.0, 112.5, 112.5, 195.2, 195.2, 45.0};

// Gear ratios (joint side / motor side), motor order.
inline constexpr std::array<double, kNumMotors> kMotorGearRatio = {25, 25, 16, 16, 50, 25, 25, 16, 16, 50};

// Range of both hip-yaw joints, rad, symmetric about zero: +-22.5 deg (pi / 8) in the reduced URDF and the MuJoCo
// model; gait amplitudes and clamps stay inside it.
inline constexpr double kHipYawRange = 0.39269908169872414;

}  // namespace csb
