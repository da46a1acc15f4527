# 15 s straight, then theta_d = 0.2 (t - 15) + pi/2 (paper Fig. 6; built-in `circle`).
name: circle
duration: 40
speed: 0.5
heading: {law: ramp, rate: 0.2, start: 15, offset: 1.5708}
