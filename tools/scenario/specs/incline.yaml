# Riding up a 1 degree slope at 0.3 m/s (built-in `incline`).
name: incline
duration: 30
scene: incline
slope: 0.0175
speed: 0.3
