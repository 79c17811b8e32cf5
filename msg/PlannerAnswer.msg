# The controller's planner on one pose, published for every pose it gets when
# its strategy plans on a worker thread (the MDP): whether a solve answered it,
# with what and how long it took. A simulated robot running faster than real
# time reads this to stay in lockstep with the planner (sim_bot's lockstep):
# it applies the planned command after the solve's own time.
Header header        # stamp: the exposure time of the pose answered
bool solved          # false: the pose started no solve (a held command period, a rejected pose)
bool sent            # the planned command went out on cmd (not after a stop)
uint16[] pwm         # the planned PWM per motor (MotorCommand's order), when solved
float64 solve_time   # s, wall time of the solve, when solved
