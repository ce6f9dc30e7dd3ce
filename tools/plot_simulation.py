"""The simulation sheet of `riskpath simulate` (docs/simulation.md), drawn by plot_result.py for a
JSON with a `trace`: the plan view of the driven path against the planned paths, the risk and its
estimates; the cross-track error, the front-wheel angle and the lateral acceleration over time,
with their limits.
"""

from math import comb

FIGURE_SIZE_IN = (13.0, 9.0)
LIMIT_STYLE = {"color": "tab:red", "linestyle": "--", "linewidth": 1.1}


def _get(data, dotted, error, source):
    value = data
    for key in dotted.split("."):
        if not isinstance(value, dict) or key not in value:
            raise error(f"{source}: missing key '{dotted}'")
        value = value[key]
    return value


def _bezier(points, np, samples=200):
    """Points of the Bezier curve with control points `points` ([[x, y], ...])."""
    p = np.asarray(points, dtype=float)
    n = len(p) - 1
    u = np.linspace(0.0, 1.0, samples)[:, None]
    return sum(comb(n, i) * (1 - u) ** (n - i) * u ** i * p[i] for i in range(n + 1))


def _avoidance_spans(trace):
    """(t_begin, t_end) of each stretch driven on an avoidance path."""
    spans, begin = [], None
    for row in trace:
        on = row["path"] == "avoidance"
        if on and begin is None:
            begin = row["t_s"]
        if not on and begin is not None:
            spans.append((begin, row["t_s"]))
            begin = None
    if begin is not None:
        spans.append((begin, trace[-1]["t_s"]))
    return spans


def _time_axes(ax, spans, ylabel, title):
    for i, (a, b) in enumerate(spans):
        ax.axvspan(a, b, color="tab:green", alpha=0.08, label="on an avoidance path" if i == 0 else None)
    ax.set_xlabel("t (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=7, framealpha=0.85)


def simulation_figure(plt, np, data, title, error, source):
    """The figure of one simulation JSON; raises `error` naming a missing key."""
    trace = _get(data, "trace", error, source)
    if not isinstance(trace, list) or not trace:
        raise error(f"{source}: 'trace' is empty")
    summary = _get(data, "summary", error, source)
    radius = _get(data, "limits.radius_m", error, source)
    # One risk (`risk`, keep-out R_V), or several (`risks`, each with its keep-out radius_m).
    risks = ([(r["position"], r["radius_m"]) for r in data["risks"]] if "risks" in data
             else [(_get(data, "risk.position", error, source), radius)])
    settings = _get(data, "simulation", error, source)
    plans = _get(data, "plans", error, source)
    t = np.array([r["t_s"] for r in trace])
    x = np.array([r["x"] for r in trace])
    y = np.array([r["y"] for r in trace])
    spans = _avoidance_spans(trace)

    fig = plt.figure(figsize=FIGURE_SIZE_IN)
    grid = fig.add_gridspec(2, 3, height_ratios=(1.25, 1.0))
    ax = fig.add_subplot(grid[0, :])
    if "global_path" in data:  # a road that bends
        road = np.array(data["global_path"])
        inside = (road[:, 0] >= x.min() - 5) & (road[:, 0] <= x.max() + 5)
        ax.plot(road[inside, 0], road[inside, 1], color="dimgray", linestyle="-.", linewidth=1.2, label="global path")
    else:
        ax.plot([x.min() - 1, x.max() + 1], [0, 0], color="dimgray", linestyle="-.", linewidth=1.2, label="global path")
    for i, p in enumerate(plans):
        if p.get("action") == "planned" and p.get("path"):
            q = np.array(p["path"])
            ax.plot(q[:, 0], q[:, 1], linestyle="--", linewidth=1.2, label=f"plan {i} (t = {p['t_s']:.2f} s)")
        elif p.get("action") == "planned" and p.get("control_points"):
            cp = p["control_points"]
            q = np.vstack([_bezier(cp[:6], np), _bezier(cp[5:], np)])
            ax.plot(q[:, 0], q[:, 1], linestyle="--", linewidth=1.2, label=f"plan {i} (t = {p['t_s']:.2f} s)")
        if p.get("action") == "planned" and not p.get("on_global_path", True):
            v = p["vehicle"]  # the state the replan started from, with its heading
            heading = np.radians(v["heading_deg"])
            ax.annotate("", xy=(v["x"] + 1.5 * np.cos(heading), v["y"] + 1.5 * np.sin(heading)), xytext=(v["x"], v["y"]),
                        arrowprops=dict(arrowstyle="->", color="purple", linewidth=1.5))
            ax.plot(v["x"], v["y"], marker="o", color="purple", linestyle="none",
                    label=f"replanned from the curve (t = {p['t_s']:.2f} s)")
        ex, ey = p["estimate"]
        ax.plot(ex, ey, marker="+", markersize=10, color="saddlebrown", linestyle="none",
                label="risk estimates" if i == 0 else None)
    ax.plot(x, y, color="black", linewidth=1.6, label="driven (rear axle)")
    from matplotlib.patches import Circle
    def circle_name(keep_out):
        return f"R_V {keep_out:g} m" if keep_out == radius else f"keep-out {keep_out:g} m"
    for k, (risk, keep_out) in enumerate(risks):
        ax.add_patch(Circle(risk, keep_out, edgecolor="darkred", facecolor="none", linestyle=":",
                            label=(f"{circle_name(keep_out)} around the true risk" if len(risks) == 1
                                   else "keep-out circles of the true risks") if k == 0 else None))
        ax.plot(*risk, marker="X", color="darkred", markersize=10, linestyle="none",
                label=("true risk" if len(risks) == 1 else "true risks") if k == 0 else None)
    braking = [r for r in trace if r["braking"]]
    if braking:
        ax.plot(braking[-1]["x"], braking[-1]["y"], marker="s", color="red", linestyle="none", label="stopped")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x along the global path at the start (m)")
    ax.set_ylabel("y (m, left of it)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=7, framealpha=0.85, ncol=2)
    clear = "clear" if summary["clear"] else "NOT clear"
    keep_out = summary.get("closest_keep_out_m", radius)
    circle = circle_name(keep_out) if len(risks) == 1 else f"risk {summary['closest_risk']}'s {keep_out:g} m"
    ax.set_title(f"{title}: {summary['outcome']}, min distance {summary['min_distance_m']:.3f} m "
                 f"({clear} of {circle}), {summary['plans_made']} plan(s)", fontsize=10)

    ax = fig.add_subplot(grid[1, 0])
    ax.plot(t, [r["cross_track_m"] for r in trace], color="tab:blue", label="cross-track error")
    tol = settings["rejoin_tolerance_m"]
    ax.axhline(tol, **LIMIT_STYLE, label=f"rejoin tolerance ±{tol:g} m")
    ax.axhline(-tol, **LIMIT_STYLE)
    _time_axes(ax, spans, "cross-track error (m)", f"max |e| {summary['max_cross_track_m']:.3f} m")

    ax = fig.add_subplot(grid[1, 1])
    ax.plot(t, [r["steer_deg"] for r in trace], color="tab:purple", label="front-wheel angle δ")
    limit = settings["max_steer_deg"]
    ax.axhline(limit, **LIMIT_STYLE, label=f"±δ_max {limit:g}°")
    ax.axhline(-limit, **LIMIT_STYLE)
    _time_axes(ax, spans, "δ (deg)", f"steering, rate limit {settings['max_steer_rate_deg_s']:g}°/s")

    ax = fig.add_subplot(grid[1, 2])
    ax.plot(t, [r["lateral_accel_mps2"] for r in trace], color="tab:orange", label="v² |tan δ| / L")
    ax.axhline(summary["lateral_accel_limit_mps2"], **LIMIT_STYLE,
               label=f"a_y,max {summary['lateral_accel_limit_mps2']:.2f} m/s²")
    planner = summary["planner_lateral_accel_limit_mps2"]
    if abs(planner - summary["lateral_accel_limit_mps2"]) > 1e-9:
        ax.axhline(planner, color="tab:gray", linestyle=":", label=f"planner's v² k_max {planner:.2f} m/s²")
    _time_axes(ax, spans, "lateral acceleration (m/s²)",
               f"max {summary['max_lateral_accel_mps2']:.2f} m/s²"
               + ("" if summary["within_lateral_accel_limit"] else
                  f", over the limit by {summary['lateral_accel_excess_mps2']:.2f}"))
    fig.tight_layout()
    return fig
