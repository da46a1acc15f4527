<!--
  Bindings: each of Cassie's feet held to its pad, as human snakeboards have (sim_bridge/cassie_board_sim/
  foot_bindings.h). Include after cassie.xml and snakeboard.xml. A binding holds the foot at its toe and heel points
  (the two contact points of the foot), each a ball-joint constraint (connect) between the pad and the foot: the
  points can neither slide on the pad nor lift from it, and the foot keeps its freedom to roll about the line
  between them, as on friction. The constraints are inactive here: with a binding_strength above 0 (sim_bridge
  --bindings N) the simulation engages them at the standing pose, the points held where they stand, and releases a
  foot's binding for good when one of its points carries more than N/2 newtons for 5 ms. The default, 0, is the
  paper's friction contact. solimp: stiffer than MuJoCo's default, so that a binding stretches by less than 5 mm
  under a pull that lifts the robot. The anchors given here are placeholders; the engagement sets them.

  | binding             | pad       | foot point      |
  |---------------------|-----------|-----------------|
  | binding_front_toe   | pad_front | left_toe_point  |
  | binding_front_heel  | pad_front | left_heel_point |
  | binding_back_toe    | pad_back  | right_toe_point |
  | binding_back_heel   | pad_back  | right_heel_point|
-->
<mujoco model="bindings">
  <custom>
    <numeric name="binding_strength" data="0"/>
  </custom>
  <equality>
    <connect name="binding_front_toe" body1="pad_front" body2="left_foot" anchor="0 0 0" active="false"
             solimp="0.99 0.999 0.001"/>
    <connect name="binding_front_heel" body1="pad_front" body2="left_foot" anchor="0 0 0" active="false"
             solimp="0.99 0.999 0.001"/>
    <connect name="binding_back_toe" body1="pad_back" body2="right_foot" anchor="0 0 0" active="false"
             solimp="0.99 0.999 0.001"/>
    <connect name="binding_back_heel" body1="pad_back" body2="right_foot" anchor="0 0 0" active="false"
             solimp="0.99 0.999 0.001"/>
  </equality>
</mujoco>
