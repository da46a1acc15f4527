# Riding along world +y at 0.3 m/s, the lateral loop holding x = 0, turned by a yaw torque on the pelvis at 6 s
# (40 N m for 0.3 s). Bounds (yaw_push): the heading error it makes is taken out, and the lateral one after it.
name: yaw_push
duration: 15
initial: {speed: 0.3}
speed: 0.3
heading: {law: constant, offset: 1.5708}
torque_pushes: [[6, 0.3, 0, 0, 40]]
