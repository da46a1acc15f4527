# Following a straight path along world +y at 0.3 m/s, shoved sideways (world x, across the path: 30 N s on the
# pelvis) at 5 s. Bounds (shove_on_path): the shove moves the board off the path and the path follower brings it back.
name: shove_on_path
duration: 15
initial: {speed: 0.3}
speed: 0.3
path: [[0, 0], [0, 12]]
pushes: [[5, 0.2, 150, 0, 0]]
