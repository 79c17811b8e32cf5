"""The design search's pictures: a robot's body with its motors and spin
axes, and the Pareto plot of every design over the task's objectives."""


def both_ways_turn(result):
    """m: the tightest radius the robot can turn both ways (the wider of its
    tightest left and right turns)."""
    return max(result["tightest_turn_m"])


def objectives(result):
    """(error to minimise, speed to maximise, turn radius to minimise)."""
    return result["worst_error_m"], result["speed_mps"], both_ways_turn(result)


def pareto_front(results):
    """Indices of the results no other one beats on every objective."""
    obj = [objectives(r) for r in results]
    front = []
    for i, (e, s, t) in enumerate(obj):
        dominated = any(e2 <= e and s2 >= s and t2 <= t and (e2, s2, t2) != (e, s, t)
                        for j, (e2, s2, t2) in enumerate(obj) if j != i)
        if not dominated:
            front.append(i)
    return front


def draw_robot(robot, path, design, title):
    """The body's outline (the task's rectangle, x forward), each motor at its
    position with its spin axis as an arrow and its name, output and kind."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    hl, hw = 1e3 * design["half_length"], 1e3 * design["half_width"]
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.add_patch(Rectangle((-hl, -hw), 2 * hl, 2 * hw, fill=False, lw=1.5, color="k"))
    ax.annotate("", xy=(hl * 1.35, 0), xytext=(hl * 1.05, 0),
                arrowprops=dict(arrowstyle="->", color="0.5"))
    ax.text(hl * 1.38, 0, "x (forward)", va="center", fontsize=8, color="0.4")
    for i, m in enumerate(robot["motors"]):
        x, y = 1e3 * m["position"][0], 1e3 * m["position"][1]
        color = "C0" if m["like"] == "left" else "C3"
        ax.add_patch(plt.Circle((x, y), 2.5, color=color, alpha=0.35))
        ax.annotate("", xy=(x + 6 * m["axis"][0], y + 6 * m["axis"][1]), xytext=(x, y),
                    arrowprops=dict(arrowstyle="->", color=color, lw=1.5))
        ax.text(x, y - 4.5, "%s %s (%s)" % (m["name"], m["output"], m["like"]), ha="center",
                fontsize=7)
    span = 1.6 * max(hl, hw) + 6
    ax.set_xlim(-span, span)
    ax.set_ylim(-span, span)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(title, fontsize=9)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def plot_pareto(results, front, path, title):
    """Error against speed for every design, coloured by its tightest turn
    both ways; the Pareto front (over all three) ringed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    err = [1e3 * r["worst_error_m"] for r in results]
    spd = [1e3 * r["speed_mps"] for r in results]
    turn = [min(1e3 * both_ways_turn(r), 300.0) for r in results]
    sc = ax.scatter(spd, err, c=turn, cmap="viridis", s=18)
    ax.scatter([spd[i] for i in front], [err[i] for i in front], facecolors="none",
               edgecolors="r", s=70, label="Pareto front (error, speed, turn)")
    fig.colorbar(sc, ax=ax, label="tightest turn both ways (mm, capped at 300)")
    ax.set_xlabel("speed, nominal member (mm/s)")
    ax.set_ylabel("worst member's RMS cross-track (mm)")
    ax.set_title("%s: %d designs" % (title, len(results)))
    ax.legend(loc="best", fontsize=8)
    if err and max(err) > 5 * min(err):
        ax.set_yscale("log")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)

