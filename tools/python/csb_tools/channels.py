"""LCM channel names of the stack: the Python twin of common/include/csb/channels.h (keep the two in step)."""

ROBOT_OUTPUT = "CASSIE_OUTPUT"          # robot_output_t, sim_bridge | hw_bridge
BOARD_SENSORS = "BOARD_SENSORS"         # board_sensors_t, sim_bridge | hw_bridge
MOTOR_COMMAND = "CASSIE_COMMAND"        # motor_command_t, controller
ROBOT_STATE = "CASSIE_STATE"            # robot_state_t, estimator
BOARD_STATE = "BOARD_STATE"             # board_state_t, estimator
OPERATOR_COMMAND = "OPERATOR_COMMAND"   # operator_command_t, tools
CONTROLLER_DEBUG = "CONTROLLER_DEBUG"   # controller_debug_t, controller
GROUND_TRUTH = "SIM_GROUND_TRUTH"       # ground_truth_t, sim_bridge only
STATUS_PREFIX = "STATUS_"               # process_status_t, "STATUS_<process>"
# The processes that publish a heartbeat, STATUS_PREFIX + name (subscribed by name: channels.h says why).
STACK_PROCESSES = ("sim_bridge", "hw_bridge", "estimator", "controller", "operator", "fault_proxy")

# LCM URL of the stack's default: multicast that never leaves the host (ttl=0), with the channels spread over
# ports 7667-8166 (mpudpm: each process wakes only for its own channels).
DEFAULT_LCM_URL = "mpudpm://239.255.76.67:7667?ttl=0"
MPUDPM_PORTS = 500  # how many ports from the first an mpudpm URL uses (LCM's default)
# Where tools/lcm-spy's relay republishes the stack's traffic for Java's lcm-spy (udpm only), outside those ports.
SPY_LCM_URL = "udpm://239.255.76.67:7666?ttl=0"

# What a robot or the simulator and the operator produce: the inputs of the estimator and the controller. A replay
# publishes only these, so that the fresh estimator and controller never hear the recorded ones' outputs.
RAW_INPUT_CHANNELS = (ROBOT_OUTPUT, BOARD_SENSORS, GROUND_TRUTH, OPERATOR_COMMAND)
