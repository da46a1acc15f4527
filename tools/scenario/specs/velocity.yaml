# Velocity tracking from rest along world +y, the lateral loop holding x = 0 (paper Fig. 5; built-in `velocity`).
name: velocity
duration: 30
speed: 0.5
heading: {law: constant, offset: 1.5708}
