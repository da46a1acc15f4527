# Started off every reference at once: 0.3 m beside the line x = 0 the lateral loop holds, heading 0.3 rad off it
# (pi/2 + 0.3), rolling at 0.1 m/s with 0.3 m/s asked (0.2 m/s off). Bounds (tools/scenario/bounds.yaml,
# off_reference): each error inside its band by the times given.
name: off_reference
duration: 15
initial: {x: 0.3, y: 0, heading: 1.8708, speed: 0.1}
speed: 0.3
heading: {law: constant, offset: 1.5708}
reference_x: 0.0
