# Waypoints that turn the board from its start heading (world +y) onto world +x and ride 3 m along it: the
# corners become arcs of radius 1.7 m, the path's end a stop.
name: waypoints_x
duration: 22
initial: {speed: 0.4}
speed: 0.4
path: [[0, 0], [0, 1], [1, 2], [5, 2]]
