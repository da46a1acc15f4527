<!--
  Bindings: each of Cassie's feet held to its pad, as human snakeboards have (sim_bridge/cassie_board_sim/
  foot_bindings.h). Include after cassie.xml and snakeboard.xml. Each is a point binding at the foot's origin (a
  weld with torquescale 0: the toe and heel contacts keep the moments). The welds are inactive here: with a
  binding_strength above 0 (sim_bridge --bindings N) the simulation engages them at the standing pose, the foot
  held where it stands, and releases one for good when it carries more than N newtons for 5 ms. The default, 0,
  is the paper's friction contact. solimp: stiffer than MuJoCo's default, so that a binding stretches by less
  than 5 mm under a pull that lifts the robot.

  | binding                  | pad       | foot       |
  |--------------------------|-----------|------------|
  | binding_front            | pad_front | left_foot  |
  | binding_back             | pad_back  | right_foot |
-->
<mujoco model="bindings">
  <custom>
    <numeric name="binding_strength" data="0"/>
  </custom>
  <equality>
    <weld name="binding_front" body1="pad_front" body2="left_foot" active="false" solimp="0.99 0.999 0.001" torquescale="0"/>
    <weld name="binding_back" body1="pad_back" body2="right_foot" active="false" solimp="0.99 0.999 0.001" torquescale="0"/>
  </equality>
</mujoco>
