"""What a results page says about how it was made: the commit and the CPU
(figures move with the CPU, so every page names it)."""
import os
import platform
import subprocess


def cpu():
    """The CPU's model name (/proc/cpuinfo), or what the platform says."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def commit():
    """The short commit of this checkout, or "unknown" outside git."""
    here = os.path.dirname(os.path.realpath(__file__))
    try:
        return subprocess.run(["git", "-C", here, "rev-parse", "--short", "HEAD"], check=True,
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              universal_newlines=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def made_by(script, argv, started):
    """A results page's first words: the command as run, the commit, the CPU
    and its cores, the day it started (a datetime)."""
    import sys
    return "Made by `scripts/%s %s` at commit %s on %s (%d cores), %s" % (
        script, " ".join(argv if argv is not None else sys.argv[1:]), commit(), cpu(),
        os.cpu_count() or 0, started.strftime("%Y-%m-%d"))
