<!--
  Snakeboard: a central bar with two foot-pads on vertical pivots, each pad carrying an axle with two passive wheels.
  Include this file at the top level of a scene (it adds a <worldbody> and a <sensor> section); the including
  model's compiler uses degrees (cassie.xml sets angle="degree").

  ==== Board parameters: the ONE place they are set (models/README.md repeats this table) ====
  | parameter                       | value                      | where in this file                        |
  |---------------------------------|----------------------------|-------------------------------------------|
  | l, pad pivot offset from centre | 0.135 m (pads at -l, +l)   | pad_back / pad_front body pos             |
  | bar (deck) mass, size           | 1.5 kg, 0.44 x 0.06 x 0.02 m | geom board_bar                          |
  | pad mass, size                  | 0.5 kg, 0.12 x 0.22 x 0.02 m (board x, board y, z) | geoms pad_*_top  |
  | axle (truck) mass per pad       | 0.1 kg                     | geoms pad_*_axle                          |
  | wheel mass, radius              | 0.15 kg, 0.035 m (sphere)  | geoms wheel_*                             |
  | wheel track (axle length)       | 0.16 m (wheels at +-0.08 m)| wheel body pos                            |
  | total board mass                | 3.3 kg                     |                                           |
  | pad top height above ground     | 0.09 m (board origin 0.06 m above ground) |                            |
  | pad surface friction            | 1.0 (foot-pad contact uses max(1.0, foot 0.8) = 1.0) | pad_*_top     |
  | wheel-ground friction           | 1.0 sliding, condim 3      | wheel_*                                   |
  | rolling resistance Crr          | 0.005 of each wheel's load (urethane wheels on a smooth floor) | custom numeric rolling_resistance |
  | pad pivot damping, armature     | 1 N m s/rad  , 0.001 kg m^2, range +-60 deg | joints pad_back, pad_front |
  | pad pivot friction              | 0.05 N m (a loaded pivot bearing)  | joints pad_back, pad_front        |
  | wheel bearing damping           | 2e-5 N m s/rad             | joints wheel_*                            |
  ============================================================================================

  Frames: board x runs from the back pad (joint pad_back = phi_b, at -l) to the front pad (pad_front = phi_f, at +l),
  z up; pad angles are positive counter-clockwise seen from above, zero with the axles across the board.
  "left" wheels are on the board's +y side. Wheels roll about the axle (pad y axis); the friction of the sphere-ground
  contact, which cannot roll along the axle, gives rolling without side slip.
  Losses: rolling resistance, a fraction Crr of each wheel's load, is the custom numeric `rolling_resistance`
  (0.005, the middle of urethane wheels' 0.003-0.01 on smooth floors): the simulation turns it into a dry friction
  on each wheel's axle of Crr times the wheel's last normal force times its radius
  (sim_bridge/cassie_board_sim/wheel_rolling_resistance.h says why not MuJoCo's condim-6 rolling friction);
  `--rolling-resistance` overrides it. The pad pivots have a dry friction of their own (frictionloss), the wheel
  bearings a small viscous one (damping).
-->
<mujoco model="snakeboard">
  <custom>
    <numeric name="rolling_resistance" data="0.005"/>
  </custom>
  <worldbody>
    <!-- Default pose: heading along world +y (theta_s = pi/2), the paper's start; wheels on a ground at z = 0. -->
    <body name="board" pos="0 0 0.06" quat="0.70710678 0 0 0.70710678">
      <freejoint name="board"/>
      <geom name="board_bar" type="box" size="0.22 0.03 0.01" mass="1.5" contype="4" conaffinity="3"
            rgba="0.2 0.2 0.25 1"/>
      <site name="board_imu" pos="0 0 0.01" size="0.01"/>
      <body name="pad_back" pos="-0.135 0 0.02">
        <joint name="pad_back" type="hinge" axis="0 0 1" range="-60 60" damping="1" armature="0.001"
               frictionloss="0.05"/>
        <geom name="pad_back_top" type="box" size="0.06 0.11 0.01" mass="0.5" contype="4" conaffinity="3"
              condim="3" friction="1.0 0.005 0.0001" rgba="0.15 0.45 0.8 1"/>
        <geom name="pad_back_axle" type="capsule" fromto="0 -0.08 -0.045 0 0.08 -0.045" size="0.008" mass="0.1"
              contype="0" conaffinity="0" rgba="0.6 0.6 0.6 1"/>
        <site name="pad_back_center" pos="0 0 0.01" size="0.005"/>
        <body name="wheel_back_left" pos="0 0.08 -0.045">
          <joint name="wheel_back_left" type="hinge" axis="0 1 0" damping="2e-5"/>
          <geom name="wheel_back_left" type="sphere" size="0.035" mass="0.15" contype="4" conaffinity="3"
                condim="3" friction="1.0 0.005 0.0001" rgba="0.9 0.8 0.2 1"/>
        </body>
        <body name="wheel_back_right" pos="0 -0.08 -0.045">
          <joint name="wheel_back_right" type="hinge" axis="0 1 0" damping="2e-5"/>
          <geom name="wheel_back_right" type="sphere" size="0.035" mass="0.15" contype="4" conaffinity="3"
                condim="3" friction="1.0 0.005 0.0001" rgba="0.9 0.8 0.2 1"/>
        </body>
      </body>
      <body name="pad_front" pos="0.135 0 0.02">
        <joint name="pad_front" type="hinge" axis="0 0 1" range="-60 60" damping="1" armature="0.001"
               frictionloss="0.05"/>
        <geom name="pad_front_top" type="box" size="0.06 0.11 0.01" mass="0.5" contype="4" conaffinity="3"
              condim="3" friction="1.0 0.005 0.0001" rgba="0.8 0.3 0.15 1"/>
        <geom name="pad_front_axle" type="capsule" fromto="0 -0.08 -0.045 0 0.08 -0.045" size="0.008" mass="0.1"
              contype="0" conaffinity="0" rgba="0.6 0.6 0.6 1"/>
        <site name="pad_front_center" pos="0 0 0.01" size="0.005"/>
        <body name="wheel_front_left" pos="0 0.08 -0.045">
          <joint name="wheel_front_left" type="hinge" axis="0 1 0" damping="2e-5"/>
          <geom name="wheel_front_left" type="sphere" size="0.035" mass="0.15" contype="4" conaffinity="3"
                condim="3" friction="1.0 0.005 0.0001" rgba="0.9 0.8 0.2 1"/>
        </body>
        <body name="wheel_front_right" pos="0 -0.08 -0.045">
          <joint name="wheel_front_right" type="hinge" axis="0 1 0" damping="2e-5"/>
          <geom name="wheel_front_right" type="sphere" size="0.035" mass="0.15" contype="4" conaffinity="3"
                condim="3" friction="1.0 0.005 0.0001" rgba="0.9 0.8 0.2 1"/>
        </body>
      </body>
    </body>
  </worldbody>

  <sensor>
    <gyro name="board_gyro" site="board_imu"/>
    <accelerometer name="board_accelerometer" site="board_imu"/>
    <framequat name="board_orientation" objtype="site" objname="board_imu"/>
    <framepos name="board_position" objtype="site" objname="board_imu"/>
    <jointpos name="pad_back_pos" joint="pad_back"/>
    <jointpos name="pad_front_pos" joint="pad_front"/>
    <jointvel name="wheel_back_left_vel" joint="wheel_back_left"/>
    <jointvel name="wheel_back_right_vel" joint="wheel_back_right"/>
    <jointvel name="wheel_front_left_vel" joint="wheel_front_left"/>
    <jointvel name="wheel_front_right_vel" joint="wheel_front_right"/>
  </sensor>
</mujoco>
