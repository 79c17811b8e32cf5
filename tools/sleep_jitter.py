#!/usr/bin/env python3
"""How late this machine wakes a sleeping thread: sleeps 1 ms at a time for a
while and prints how far past the millisecond each wake came (the 99th and
99.9th percentiles, the worst, and how many came more than 5 ms late). A
quiet machine that oversleeps by milliseconds (a virtual machine's vCPUs
held off by its host) stalls any real-time loop on it, whatever the loop."""
import argparse
import time


def oversleeps(duration, period=0.001):
    """Every wake's lateness past `period` (s) over `duration` s."""
    late = []
    end = time.monotonic() + duration
    while time.monotonic() < end:
        t0 = time.monotonic()
        time.sleep(period)
        late.append(time.monotonic() - t0 - period)
    return late


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--duration", type=float, default=20.0, help="s to measure [20]")
    args = parser.parse_args(argv)
    late = sorted(oversleeps(args.duration))
    n = len(late)
    print("%d wakes: 99th percentile %.2f ms late, 99.9th %.2f ms, worst %.2f ms; %d over 5 ms"
          % (n, 1e3 * late[int(0.99 * n)], 1e3 * late[int(0.999 * n)], 1e3 * late[-1],
             sum(1 for x in late if x > 0.005)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
