# The two motor PWM values the Prism bot firmware takes, raw (0..65535; the
# learned range is 0..30000). left drives motor M4, right drives motor M1.
Header header
uint16 left
uint16 right
