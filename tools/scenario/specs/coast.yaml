# Coast-down (built-in `coast`): the rider stands on the board rolling out from 1 m/s with the drive gait off, the
# heading and lateral loops holding it straight. `tools/identify --coast run.lcmlog` fits the board's losses to it.
name: coast
duration: 15
initial: {speed: 1.0}
speed: 1.0
drive: false
lean: true
