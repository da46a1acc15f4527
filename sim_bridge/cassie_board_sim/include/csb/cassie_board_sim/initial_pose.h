// The standing initial pose of Cassie on the snakeboard: loops closed, feet flat on the pads, springs at rest.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace csb {

struct InitialPoseResult {
  bool ok = false;                       // solved, and both residuals below kStandingPoseTolerance
  double max_loop_residual_m = 0;        // largest distance between the two anchors of a loop-closure constraint
  double max_foot_height_error_m = 0;    // largest |distance of a contact sphere from its pad top|
  std::string error;                     // why ok is false (missing model element, no convergence)
};

// Residual bound, in metres, for the loop closures and the foot-on-pad heights.
inline constexpr double kStandingPoseTolerance = 1e-4;

// Solves the standing pose of a scene made of models/cassie.xml and models/snakeboard.xml (scene_*.xml) and writes
// it into d->qpos, with qvel, act and ctrl zero, followed by mj_forward. Starting from the keyframe `stand`:
//  1. the board is put at rest on its wheels on the scene's ground plane (board z axis along the plane normal,
//     heading and pad angles from the keyframe);
//  2. the pelvis position and the leg joints (all but the shin and heel springs, held at rest) are solved by
//     least squares (Ceres) so that the achilles and plantar loops close, each foot's toe and heel spheres touch
//     its pad top (left foot on pad_front, right foot on pad_back) and each foot is centred on its pad, staying
//     as close to the keyframe as these allow. The pelvis orientation is kept from the keyframe.
// On failure (missing keyframe, body, site or geom; no convergence) d holds the best pose found and ok is false.
InitialPoseResult SolveStandingPose(const mjModel* m, mjData* d);

}  // namespace csb
