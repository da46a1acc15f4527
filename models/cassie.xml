<!--
  Cassie (Agility Robotics) for MuJoCo 2.2: the full closed-chain model, 35 qpos / 32 dof, 10 motors.

  Numbers: link frames, inertias and joint axes follow the public Agility-derived model (MuJoCo Menagerie
  agility_cassie); joint ranges, damping, armature, spring stiffness and torque limits are those of
  /work/shared/cassie-facts.md section 2. Geometry is made of primitives; masses come from the <inertial> elements only.

  Conventions the rest of the stack relies on:
  - Joint names of the 14 reduced joints are csb::kJointNames (left_hip_roll ... right_toe); the other joints are
    <side>_achilles_rod (ball), <side>_heel_spring, <side>_foot_crank, <side>_plantar_rod.
  - Actuators are csb::kMotorNames, in that order. ctrl is the JOINT-SIDE torque in N m: gear = 1 on the joint, the
    rotor inertia reflected through the gearbox is the joint armature (rotor inertia x gear^2), and ctrlrange is the
    joint-side torque limit csb::kMotorTorqueLimit (112.5, 112.5, 195.2, 195.2, 45).
  - Contact: only the four foot-point spheres (radius 0.02, toe and heel of each foot) collide; every other Cassie geom
    has contype = conaffinity = 0. Sites at the sphere centres are named csb::kContactPointNames.
    Collision bits used by all project models: 1 = environment (ground, obstacles), 2 = Cassie foot points,
    4 = snakeboard. Foot points: contype 2, conaffinity 5 (environment and board, never each other).
  - Loop closures: the achilles rod (0.5012 m) to the heel spring and the plantar rod (0.35012 m) to the foot are
    <connect> equality constraints; the model's reference configuration closes both loops.
  - No keyframe here: the scenes (scene_*.xml) add the board and carry the `stand` keyframe of the whole model.
-->
<mujoco model="cassie">
  <compiler angle="degree" eulerseq="zyx" autolimits="true"/>
  <!-- Contacts: elliptic friction cones (Coulomb's circle, where the pyramid's square cuts the diagonals to 0.71 mu),
       friction ten times as stiff as the normal (impratio 10) and four no-slip iterations. With the pyramidal cone and
       impratio 1 a loaded foot crept across its pad far inside the cone (about 1 mm/s at 0.5 m/s, 4 mm/s at full
       command) until it left the pad (docs/controller.md, "The simulated foot-pad contact"); rubber on a pad
       does not creep. -->
  <option timestep="0.0005" noslip_iterations="4" cone="elliptic" impratio="10"/>

  <default>
    <default class="cassie">
      <geom contype="0" conaffinity="0" condim="1" group="1" rgba="0.55 0.57 0.6 1" solref="0.005 1"/>
      <site group="4" size="0.005"/>
      <equality solref="0.005 1"/>
      <default class="hip_roll">
        <joint type="hinge" damping="1" armature="0.038125"/>
      </default>
      <default class="hip_yaw">
        <joint type="hinge" range="-22.5 22.5" damping="1" armature="0.038125"/>
      </default>
      <default class="hip_pitch">
        <joint type="hinge" range="-50 80" damping="1" armature="0.09344"/>
      </default>
      <default class="knee">
        <joint type="hinge" ref="-45" range="-164 -37" damping="1" armature="0.09344"/>
      </default>
      <default class="shin">
        <joint type="hinge" range="-20 20" stiffness="1500" damping="0.1"/>
      </default>
      <default class="tarsus">
        <joint type="hinge" ref="58" range="50 170" damping="0.1"/>
      </default>
      <default class="heel_spring">
        <joint type="hinge" stiffness="1250"/>
      </default>
      <default class="foot_crank">
        <joint type="hinge" range="-140 -30" damping="1"/>
      </default>
      <default class="plantar_rod">
        <joint type="hinge"/>
      </default>
      <default class="toe">
        <joint type="hinge" range="-140 -30" damping="1" armature="0.01225"/>
      </default>
      <default class="achilles_rod">
        <joint type="ball" damping="0.01"/>
      </default>
      <default class="foot_point">
        <geom type="sphere" size="0.02" contype="2" conaffinity="5" condim="3" friction="0.8 0.005 0.0001"
              solref="0.005 1" group="3" rgba="0.9 0.3 0.2 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="pelvis" pos="0 0 1.01" childclass="cassie">
      <inertial pos="0.05066 0.000346 0.02841" mass="10.33"
                fullinertia="0.085821 0.049222 0.08626 1.276e-05 -0.00016022 -0.000414"/>
      <freejoint name="pelvis"/>
      <geom type="ellipsoid" size="0.15 0.12 0.13" pos="0.03 0 0.03"/>
      <geom type="capsule" size="0.095" fromto="-0.04 0.14 0.01 0.02 0.14 0.01"/>
      <geom type="capsule" size="0.095" fromto="-0.04 -0.14 0.01 0.02 -0.14 0.01"/>
      <site name="imu" pos="0.03155 0 -0.07996" size="0.01"/>

      <body name="left_hip_roll" pos="0.021 0.135 0" xyaxes="0 0 -1 0 1 0">
        <inertial pos="-0.01793 0.0001 -0.04428" mass="1.82" fullinertia="0.003431 0.003793 0.002135 -6.65e-07 -0.00084 3.99e-06"/>
        <joint name="left_hip_roll" class="hip_roll" range="-15 22.5"/>
        <geom type="cylinder" size="0.045 0.04" pos="0 0 -0.035"/>
        <body name="left_hip_yaw" pos="0 0 -0.07" xyaxes="0 0 1 0 1 0">
          <inertial pos="0 -1e-05 -0.034277" mass="1.171" fullinertia="0.002443 0.002803 0.000842 -4e-08 2.462e-07 -2.71e-08"/>
          <joint name="left_hip_yaw" class="hip_yaw"/>
          <geom type="cylinder" size="0.04 0.045" pos="0 0 -0.045"/>
          <body name="left_hip_pitch" pos="0 0 -0.09" xyaxes="0 0 -1 1 0 0">
            <inertial pos="0.05946 5e-05 -0.03581" mass="5.52" fullinertia="0.010898 0.029714 0.030257 -0.0002669 -5.721e-05 9.17e-06"/>
            <joint name="left_hip_pitch" class="hip_pitch"/>
            <geom type="capsule" size="0.06" fromto="0 0 -0.05 0.12 0 -0.05"/>
            <body name="left_achilles_rod" pos="0 0 0.045" xyaxes="0.7922 -0.60599 -0.072096 0.60349 0.79547 -0.054922">
              <inertial pos="0.24719 0 0" mass="0.1567" fullinertia="3.754e-06 0.004487 0.004488 -3.74e-08 -1.61e-08 0"/>
              <joint name="left_achilles_rod" class="achilles_rod"/>
              <geom type="capsule" size="0.007" fromto="0 0 0 0.5012 0 0"/>
            </body>
            <body name="left_knee" pos="0.12 0 0.0045" xyaxes="0.70711 -0.70711 0 0.70711 0.70711 0">
              <inertial pos="0.023 0.03207 -0.002181" mass="0.7578" fullinertia="0.001376 0.0010335 0.0021637 -0.00039744 -4.085e-05 -5.374e-05"/>
              <joint name="left_knee" class="knee"/>
              <geom type="capsule" size="0.03" fromto="0 0 0 0.06068 0.04741 0"/>
              <body name="left_knee_spring" pos="0.06068 0.08241 0">
                <inertial pos="0.0836 0.0034 0" mass="0.186" fullinertia="5.215e-05 0.00041205 0.0003669 6.87e-06 0 0"/>
                <geom type="capsule" size="0.01" fromto="0 0 0 0.16 0 0"/>
              </body>
              <body name="left_shin" pos="0.06068 0.04741 0">
                <inertial pos="0.18338 0.001169 0.0002123" mass="0.577" fullinertia="0.00035939 0.014728 0.014707 -0.00020981 2.266e-05 -1.2e-07"/>
                <joint name="left_shin" class="shin"/>
                <geom type="capsule" size="0.025" fromto="0 0 0 0.43476 0.02 0"/>
                <body name="left_tarsus" pos="0.43476 0.02 0" xyaxes="0.52992 0.84805 0 -0.84805 0.52992 0">
                  <inertial pos="0.11046 -0.03058 -0.00131" mass="0.782" fullinertia="0.00039238 0.013595 0.013674 0.00023651 -4.987e-05 -4.82e-06"/>
                  <joint name="left_tarsus" class="tarsus"/>
                  <geom type="capsule" size="0.02" fromto="0.01 -0.03059 0 0.408 -0.04 0"/>
                  <body name="left_heel_spring" pos="-0.01269 -0.03059 0.00092" xyaxes="-0.91211 0.40829 0.036948 -0.40992 -0.90952 -0.068841">
                    <inertial pos="0.081 0.0022 0" mass="0.126" fullinertia="2.959e-05 0.00022231 0.0002007 7.15e-06 -6e-07 1e-07"/>
                    <joint name="left_heel_spring" class="heel_spring"/>
                    <geom type="capsule" size="0.008" fromto="0 0 0 0.11877 -0.01 0"/>
                  </body>
                  <body name="left_foot_crank" pos="0.058 -0.034 0.02275">
                    <inertial pos="0.00493 2e-05 -0.00215" mass="0.1261" fullinertia="2.6941e-05 4.9621e-05 6.3362e-05 -2.1e-09 -3.9623e-06 -1.09e-08"/>
                    <joint name="left_foot_crank" class="foot_crank"/>
                    <geom type="capsule" size="0.008" fromto="0 0 0 0.055 0 0"/>
                    <body name="left_plantar_rod" pos="0.055 0 -0.00791">
                      <inertial pos="0.17792 0 0" mass="0.1186" fullinertia="2.779e-06 0.001774 0.001775 -2.34e-08 -8.1e-09 0"/>
                      <joint name="left_plantar_rod" class="plantar_rod"/>
                      <geom type="capsule" size="0.006" fromto="0 0 0 0.35012 0 0"/>
                    </body>
                  </body>
                  <body name="left_foot" pos="0.408 -0.04 0">
                    <inertial pos="0.00474 0.02748 -0.00014" mass="0.1498" fullinertia="0.00017388 0.00016793 0.00033261 0.00011814 1.36e-06 -4e-07"/>
                    <joint name="left_toe" class="toe"/>
                    <geom type="capsule" size="0.012" fromto="-0.052821 0.092622 0 0.069746 -0.010224 0"/>
                    <geom name="left_toe_contact" class="foot_point" pos="-0.052821 0.092622 0"/>
                    <geom name="left_heel_contact" class="foot_point" pos="0.069746 -0.010224 0"/>
                    <site name="left_toe_point" pos="-0.052821 0.092622 0"/>
                    <site name="left_heel_point" pos="0.069746 -0.010224 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_roll" pos="0.021 -0.135 0" xyaxes="0 0 -1 0 1 0">
        <inertial pos="-0.01793 0.0001 -0.04428" mass="1.82" fullinertia="0.003431 0.003793 0.002135 6.65e-07 -0.00084 -3.99e-06"/>
        <joint name="right_hip_roll" class="hip_roll" range="-22.5 15"/>
        <geom type="cylinder" size="0.045 0.04" pos="0 0 -0.035"/>
        <body name="right_hip_yaw" pos="0 0 -0.07" xyaxes="0 0 1 0 1 0">
          <inertial pos="0 1e-05 -0.034277" mass="1.171" fullinertia="0.002443 0.002803 0.000842 4e-08 2.462e-07 2.71e-08"/>
          <joint name="right_hip_yaw" class="hip_yaw"/>
          <geom type="cylinder" size="0.04 0.045" pos="0 0 -0.045"/>
          <body name="right_hip_pitch" pos="0 0 -0.09" xyaxes="0 0 -1 1 0 0">
            <inertial pos="0.05946 5e-05 0.03581" mass="5.52" fullinertia="0.010898 0.029714 0.030257 -0.0002669 5.721e-05 -9.17e-06"/>
            <joint name="right_hip_pitch" class="hip_pitch"/>
            <geom type="capsule" size="0.06" fromto="0 0 0.05 0.12 0 0.05"/>
            <body name="right_achilles_rod" pos="0 0 -0.045" xyaxes="0.7922 -0.60599 0.072096 0.60349 0.79547 0.054922">
              <inertial pos="0.24719 0 0" mass="0.1567" fullinertia="3.754e-06 0.004487 0.004488 -3.74e-08 1.61e-08 0"/>
              <joint name="right_achilles_rod" class="achilles_rod"/>
              <geom type="capsule" size="0.007" fromto="0 0 0 0.5012 0 0"/>
            </body>
            <body name="right_knee" pos="0.12 0 -0.0045" xyaxes="0.70711 -0.70711 0 0.70711 0.70711 0">
              <inertial pos="0.023 0.03207 0.002181" mass="0.7578" fullinertia="0.001376 0.0010335 0.0021637 -0.00039744 4.085e-05 5.374e-05"/>
              <joint name="right_knee" class="knee"/>
              <geom type="capsule" size="0.03" fromto="0 0 0 0.06068 0.04741 0"/>
              <body name="right_knee_spring" pos="0.06068 0.08241 0">
                <inertial pos="0.0836 0.0034 0" mass="0.186" fullinertia="5.215e-05 0.00041205 0.0003669 6.87e-06 0 0"/>
                <geom type="capsule" size="0.01" fromto="0 0 0 0.16 0 0"/>
              </body>
              <body name="right_shin" pos="0.06068 0.04741 0">
                <inertial pos="0.18338 0.001169 -0.0002123" mass="0.577" fullinertia="0.00035939 0.014728 0.014707 -0.00020981 -2.266e-05 1.2e-07"/>
                <joint name="right_shin" class="shin"/>
                <geom type="capsule" size="0.025" fromto="0 0 0 0.43476 0.02 0"/>
                <body name="right_tarsus" pos="0.43476 0.02 0" xyaxes="0.52992 0.84805 0 -0.84805 0.52992 0">
                  <inertial pos="0.11046 -0.03058 0.00131" mass="0.782" fullinertia="0.00039238 0.013595 0.013674 0.00023651 4.987e-05 4.82e-06"/>
                  <joint name="right_tarsus" class="tarsus"/>
                  <geom type="capsule" size="0.02" fromto="0.01 -0.03059 0 0.408 -0.04 0"/>
                  <body name="right_heel_spring" pos="-0.01269 -0.03059 -0.00092" xyaxes="-0.91211 0.40829 -0.036948 -0.40992 -0.90952 0.068841">
                    <inertial pos="0.081 0.0022 0" mass="0.126" fullinertia="2.959e-05 0.00022231 0.0002007 7.15e-06 6e-07 -1e-07"/>
                    <joint name="right_heel_spring" class="heel_spring"/>
                    <geom type="capsule" size="0.008" fromto="0 0 0 0.11877 -0.01 0"/>
                  </body>
                  <body name="right_foot_crank" pos="0.058 -0.034 -0.02275">
                    <inertial pos="0.00493 2e-05 0.00215" mass="0.1261" fullinertia="2.6941e-05 4.9621e-05 6.3362e-05 -2.1e-09 3.9623e-06 1.09e-08"/>
                    <joint name="right_foot_crank" class="foot_crank"/>
                    <geom type="capsule" size="0.008" fromto="0 0 0 0.055 0 0"/>
                    <body name="right_plantar_rod" pos="0.055 0 0.00791">
                      <inertial pos="0.17792 0 0" mass="0.1186" fullinertia="2.779e-06 0.001774 0.001775 -2.34e-08 8.1e-09 0"/>
                      <joint name="right_plantar_rod" class="plantar_rod"/>
                      <geom type="capsule" size="0.006" fromto="0 0 0 0.35012 0 0"/>
                    </body>
                  </body>
                  <body name="right_foot" pos="0.408 -0.04 0">
                    <inertial pos="0.00474 0.02748 0.00014" mass="0.1498" fullinertia="0.00017388 0.00016793 0.00033261 0.00011814 -1.36e-06 4e-07"/>
                    <joint name="right_toe" class="toe"/>
                    <geom type="capsule" size="0.012" fromto="-0.052821 0.092622 0 0.069746 -0.010224 0"/>
                    <geom name="right_toe_contact" class="foot_point" pos="-0.052821 0.092622 0"/>
                    <geom name="right_heel_contact" class="foot_point" pos="0.069746 -0.010224 0"/>
                    <site name="right_toe_point" pos="-0.052821 0.092622 0"/>
                    <site name="right_heel_point" pos="0.069746 -0.010224 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <connect name="left_plantar_loop" class="cassie" body1="left_plantar_rod" body2="left_foot" anchor="0.35012 0 0"/>
    <connect name="left_achilles_loop" class="cassie" body1="left_achilles_rod" body2="left_heel_spring"
             anchor="0.5012 0 0"/>
    <connect name="right_plantar_loop" class="cassie" body1="right_plantar_rod" body2="right_foot"
             anchor="0.35012 0 0"/>
    <connect name="right_achilles_loop" class="cassie" body1="right_achilles_rod" body2="right_heel_spring"
             anchor="0.5012 0 0"/>
  </equality>

  <!-- ctrl = joint-side torque (N m), gear 1; user = [gear ratio, motor no-load speed rpm]. -->
  <actuator>
    <motor name="left_hip_roll_motor" joint="left_hip_roll" gear="1" ctrlrange="-112.5 112.5" user="25 2900"/>
    <motor name="left_hip_yaw_motor" joint="left_hip_yaw" gear="1" ctrlrange="-112.5 112.5" user="25 2900"/>
    <motor name="left_hip_pitch_motor" joint="left_hip_pitch" gear="1" ctrlrange="-195.2 195.2" user="16 1300"/>
    <motor name="left_knee_motor" joint="left_knee" gear="1" ctrlrange="-195.2 195.2" user="16 1300"/>
    <motor name="left_foot_motor" joint="left_toe" gear="1" ctrlrange="-45 45" user="50 5500"/>
    <motor name="right_hip_roll_motor" joint="right_hip_roll" gear="1" ctrlrange="-112.5 112.5" user="25 2900"/>
    <motor name="right_hip_yaw_motor" joint="right_hip_yaw" gear="1" ctrlrange="-112.5 112.5" user="25 2900"/>
    <motor name="right_hip_pitch_motor" joint="right_hip_pitch" gear="1" ctrlrange="-195.2 195.2" user="16 1300"/>
    <motor name="right_knee_motor" joint="right_knee" gear="1" ctrlrange="-195.2 195.2" user="16 1300"/>
    <motor name="right_foot_motor" joint="right_toe" gear="1" ctrlrange="-45 45" user="50 5500"/>
  </actuator>

  <!-- Sensor noise attributes are the robot's figures, for reference only: MuJoCo 2.2 does not apply them. -->
  <sensor>
    <framequat name="pelvis_orientation" objtype="site" objname="imu"/>
    <gyro name="pelvis_angular_velocity" site="imu" noise="5e-4"/>
    <accelerometer name="pelvis_linear_acceleration" site="imu" noise="1e-2"/>
    <jointpos name="left_shin_pos" joint="left_shin" noise="2e-4"/>
    <jointpos name="left_tarsus_pos" joint="left_tarsus" noise="2e-4"/>
    <jointpos name="left_toe_pos" joint="left_toe"/>
    <jointpos name="right_shin_pos" joint="right_shin" noise="2e-4"/>
    <jointpos name="right_tarsus_pos" joint="right_tarsus" noise="2e-4"/>
    <jointpos name="right_toe_pos" joint="right_toe"/>
  </sensor>
</mujoco>
