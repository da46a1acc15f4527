# 1.5 ms between command and torque beyond the 3 ms the controller predicts over, which it does not measure.
transport_delay: 0.0015
