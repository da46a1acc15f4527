# Riding along world +y at 0.3 m/s over a patch of lower friction: the feet on the pads at mu 0.27 (0.8 assumed by
# the controller, which is not told) from 5 s to 9 s. Bounds (low_friction_patch): upright, the speed regained, no drift. At mu 0.2 the
# rider falls 2.3 s into the patch (measured).
name: low_friction_patch
duration: 15
initial: {speed: 0.3}
speed: 0.3
heading: {law: constant, offset: 1.5708}
low_friction: [5, 4, 0.27]
