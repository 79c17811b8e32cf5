"""Validates a fleet file (prismbot-fleet/1) and says what each robot gets: its
dongle, the send rate the dongle can carry for it, its controller, path and
machine. Exits 1 with the error (naming the robots and the field) when the
file is not a valid fleet."""
import argparse
import os

from prismbot.fleet.fleet_file import CONFIG, describe, load_fleet_or_say


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("fleet", nargs="?", default=os.path.join(CONFIG, "fleet.yaml"),
                        help="the fleet file [config/fleet.yaml]")
    args = parser.parse_args(argv)
    fleet = load_fleet_or_say(args.fleet, "fleet_check")
    if fleet is None:
        return 1
    print("%s: %d robots, valid" % (args.fleet, len(fleet["robots"])))
    print(describe(fleet))
    return 0
