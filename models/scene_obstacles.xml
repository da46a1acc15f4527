<!--
  Cassie on the snakeboard on flat ground with two spherical obstacles (radius 0.2 m) fixed in the world on the
  board's path along +y, resting on the ground: obstacle_1 at (-0.1, 2.5, 0.2), obstacle_2 at (0.1, 5.5, 0.2) m.
  Each sits 0.1 m off the straight path x = 0 to opposite sides, so the path x_d = 0.3 sin(y - y_0) passes the first
  on its +x lobe and the second on its -x lobe. They collide with the board and Cassie's feet (bit 1).
  Cassie stands sideways on the snakeboard: the board's x axis (back pad -> front pad) is along world +y, the
  heading theta_s = pi/2 at which the paper starts its runs; Cassie's left foot is on the front pad, its right foot
  on the back pad, the pelvis faces world +x. The keyframe `stand` is the approximate nominal pose; call
  csb::SolveStandingPose (sim_bridge/initial_pose.h) to close the loops and put the feet exactly on the pads.
-->
<mujoco model="cassie_snakeboard_obstacles">
  <include file="cassie.xml"/>
  <include file="snakeboard.xml"/>
  <include file="bindings.xml"/>

  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.35 0.4 0.45" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="2 2" texuniform="true" reflectance="0.1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="0 0 0.05" material="grid" friction="1 0.005 0.0001"/>
    <geom name="obstacle_1" type="sphere" size="0.2" pos="-0.1 2.5 0.2" rgba="0.85 0.2 0.2 1"/>
    <geom name="obstacle_2" type="sphere" size="0.2" pos="0.1 5.5 0.2" rgba="0.85 0.2 0.2 1"/>
  </worldbody>

  <keyframe>
    <!-- qpos: Cassie (35: pelvis pos, quat, left leg 14, right leg 14) then the board (7 free, pad_back,
         wheel_back_left, wheel_back_right, pad_front, wheel_front_left, wheel_front_right). -->
    <key name="stand" qpos="0 0 1.0959 1 0 0 0
         0.0045 0 0.4973 0.97861 -0.0164104 0.0177766 -0.204298 -1.1997 0 1.4267 0 -1.5244 1.5244 -1.5968
         -0.0045 0 0.4973 0.97874 0.0038687 -0.0151572 -0.204509 -1.1997 0 1.4267 0 -1.5244 1.5244 -1.5968
         0 0 0.06 0.70710678 0 0 0.70710678 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
