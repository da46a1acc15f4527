# 1.5 ms between command and torque beyond the drives' 3 ms, which the controller does not measure (it predicts over
# 4 ms: the drives' 3 and 1 of the 0-2 ms a link or drive may add).
transport_delay: 0.0015
