# A goal beyond five obstacles: the planner finds a path around them with the board's half-width (0.11 m) and a
# 0.1 m margin of clearance and turns no tighter than the board rides at the commanded speed.
name: slalom
duration: 30
initial: {speed: 0.4}
speed: 0.4
goal: [0, 7.5]
obstacles: [[-0.2, 2.0, 0.2], [0.5, 3.2, 0.2], [-0.6, 4.2, 0.15], [0.3, 5.3, 0.25], [-0.3, 6.2, 0.2]]
