# One step of a system-identification run, published when it starts.
# header.stamp: when the step's command was sent (the step's start).
Header header
uint32 index       # steps sent so far in this run
uint16[] pwm       # PWM held for the step, one per motor (MotorCommand's order)
float64 duration   # s the command is held
# False when the step steers the robot back from the edge of the tracked area:
# such steps are not for fitting.
bool usable
# True for a delay probe's step (the collection's delay_probes: still, then
# every motor at the top level): not for the table (usable is false), for the
# command-to-motion and stop delays.
bool probe
