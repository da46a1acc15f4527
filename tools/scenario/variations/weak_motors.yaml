# Held out: every motor at 90 % of its torque (the same command gives 90 %, up to 90 % of its limit).
motor_torque_scale: [0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9, 0.9]
