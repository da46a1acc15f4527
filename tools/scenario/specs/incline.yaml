# Riding up a gentle slope (0.003 rad) at 0.3 m/s (built-in `incline`); the gait climbs up to about 0.0045 rad.
name: incline
duration: 30
scene: incline
slope: 0.003
speed: 0.3
