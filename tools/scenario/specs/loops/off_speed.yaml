# Started 0.2 m/s off the speed: rolling at 0.5 m/s with 0.3 m/s asked, along world +y. Bounds (off_speed): inside
# 0.05 m/s of 0.3 by the time given (coasting, the board's losses alone would take it through 0.3 and on to rest).
name: off_speed
duration: 15
initial: {speed: 0.5}
speed: 0.3
heading: {law: constant, offset: 1.5708}
