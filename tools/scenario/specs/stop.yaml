# Ride at 0.5 m/s, then brake to rest at 15 s and stay there (built-in `stop`).
name: stop
duration: 30
speed: [[0, 0.5], [15, 0.0]]   # (time s, speed m/s)
