# From 0.8 m/s with the turning controller alone (no drive gait): theta_d = 0.8 sin t + pi/2 (paper Fig. 8;
# built-in `sinusoid`). lean: false for the comparison.
name: sinusoid
duration: 20
initial: {speed: 0.8}
speed: 0.8
drive: false
heading: {law: sine, amplitude: 0.8, frequency: 1.0, offset: 1.5708}
lean: true
