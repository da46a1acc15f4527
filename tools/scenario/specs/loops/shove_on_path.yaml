# Following a straight path along world +y at 0.3 m/s, shoved along it (5 N s on the pelvis, world +y: Cassie's
# lateral, the board's axis) at 5 s. A shove across the path (world x) is Cassie's sagittal direction, where the
# support is the feet's 0.16 m length: 10 N s that way tips the rider off (measured: a fall 0.3 s after it); across
# the path the wheels do not slide, so the path error comes through the heading. Bounds (shove_on_path): the speed
# it gained is taken out and the board stays on the path.
name: shove_on_path
duration: 15
initial: {speed: 0.3}
speed: 0.3
path: [[0, 0], [0, 12]]
pushes: [[5, 0.1, 0, 50, 0]]
