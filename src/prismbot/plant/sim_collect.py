"""One simulated collection: prismbot_sim_collect's bag of a plant file, the
way every experiment here runs it (quiet, its stdout dropped), so that its
options are spelled in one place."""
import subprocess


def options(repeats=None, levels=None, commands=None, return_to=None):
    """prismbot_sim_collect's design options: steps per pair, the PWM levels
    (a list of numbers), a commands file (one PWM per motor a line) and how
    the robot is brought back from the edge ("seen": by the steps seen)."""
    out = []
    if repeats is not None:
        out += ["--repeats", str(int(repeats))]
    if levels is not None:
        out += ["--levels", ",".join("%d" % v for v in levels)]
    if commands is not None:
        out += ["--commands", commands]
    if return_to is not None:
        out += ["--return", return_to]
    return out


def collect(program, plant, bag, seed, design=(), check=True):
    """Collects the plant file into the bag with prismbot_sim_collect
    (`program`) on `seed`, with the design's options (options()). check:
    a failure raises; else the CompletedProcess is returned (its stderr kept:
    the plant solver's reason when it cannot make the robot)."""
    r = subprocess.run([program, "--out", bag, "--plant", plant, "--seed", str(seed), "--quiet"] +
                       list(design), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if check and r.returncode != 0:
        raise RuntimeError("prismbot_sim_collect %s: %s" % (
            plant, (r.stderr.strip().splitlines() or ["exit %d" % r.returncode])[-1]))
    return r
