# Riding along world +y at 0.3 m/s, the lateral loop holding x = 0, turned by a yaw torque on the pelvis at 6 s
# (20 N m for 0.25 s; 30 N m makes the feet slide on the pads and the rider falls). Bounds (yaw_push): the push
# turned the board, and the heading and lateral errors are taken out by the run's end.
name: yaw_push
duration: 15
initial: {speed: 0.3}
speed: 0.3
heading: {law: constant, offset: 1.5708}
torque_pushes: [[6, 0.25, 0, 0, 20]]
