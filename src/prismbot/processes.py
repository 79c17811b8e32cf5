"""The processes a tool started, found below its own child and never by name
machine-wide: two test runs on one machine must not find (or kill) each
other's drivers. Linux /proc only."""
import os


def _parents():
    """{pid: parent pid} of every process now."""
    parent = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
            # The command may hold spaces and parentheses: the fields follow its last ')'.
            parent[int(entry)] = int(stat.rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue  # gone meanwhile
    return parent


def command_line(pid):
    """The process' arguments joined by spaces ("" when it is gone)."""
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as f:
            return f.read().replace(b"\0", b" ").decode(errors="replace").strip()
    except OSError:
        return ""


def descendants(pid):
    """Every process below `pid` (its children, theirs, ...), nearest first."""
    parent = _parents()
    children = {}
    for p, pp in parent.items():
        children.setdefault(pp, []).append(p)
    out, frontier = [], [pid]
    while frontier:
        nxt = []
        for p in frontier:
            for c in sorted(children.get(p, [])):
                out.append(c)
                nxt.append(c)
        frontier = nxt
    return out


def below(pid, *words):
    """The processes below `pid` whose command line holds every one of `words`."""
    return [p for p in descendants(pid) if all(w in command_line(p) for w in words)]
