# Started off the pose reference: 0.3 m beside the line x = 0 the lateral loop holds and heading 0.3 rad off it
# (pi/2 + 0.3), at the desired 0.3 m/s. Bounds (tools/scenario/bounds.yaml, off_reference): each error inside its band
# (0.1 m, 0.1 rad, a 1 s mean; 0.05 m/s) by the times given.
name: off_reference
duration: 15
initial: {x: 0.3, y: 0, heading: 1.8708, speed: 0.3}
speed: 0.3
heading: {law: constant, offset: 1.5708}
reference_x: 0.0
