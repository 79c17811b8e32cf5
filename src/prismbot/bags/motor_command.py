"""The PWM per motor a prismbot message carries (MotorCommand, ExcitationStep,
PlannerAnswer, RadioLink), in the robot file's motor order, for messages of
either version: `uint16[] pwm` (since 2026-12) or the two fields `left` and
`right` of bags recorded before (rosbag builds those messages from the
definitions stored in the bag, so old bags load as they were written)."""


def pwm_of(msg):
    """The message's PWM values as a tuple of ints, one per motor."""
    pwm = getattr(msg, "pwm", None)
    if pwm is not None:
        return tuple(int(v) for v in pwm)
    return (int(msg.left), int(msg.right))

