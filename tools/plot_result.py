#!/usr/bin/python3
"""Figures of riskpath results: the paper's plots from a result JSON or a comparison JSON.

A result JSON (`riskpath plan` / `evaluate`) gives one sheet of four panels: the plan view with the
risk field, curvature and heading against arc length with their limits, and the best fitness per
generation. A comparison JSON (`riskpath compare`) gives the risk of every run per optimiser and
each optimiser's median-run path on one plan view. The kind is told by the keys (`algorithms`).

Run by /usr/bin/python3 (Debian's python3-matplotlib, python3-numpy). On bad input it prints one
line on stderr and exits 1; the output is written whole (temporary file, then rename) or not at all.
"""

import argparse
import json
import math
import os
import sys
import tempfile
import textwrap
from dataclasses import dataclass
from pathlib import Path

FIGURE_SIZE_IN = (12.0, 9.0)
DPI = 100  # 1200 x 900 px
FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}
INSTALL_HINT = "apt-get install python3-matplotlib python3-numpy"
LIMIT_STYLE = {"color": "tab:red", "linestyle": "--", "linewidth": 1.2}
BROKEN_STYLE = {"color": "red", "s": 40, "linewidths": 1.5, "zorder": 6}
BROKEN_MARKERS = {"curvature": "x", "heading": "+", "distance": "1"}
PATH_COLOR = "tab:blue"
# Comparison: one colour per optimiser (13 in all; tab10 without its grey, which the global path
# uses, then black, navy, magenta, ochre), and line styles so that overlapping paths stay apart;
# the look-alikes (blue/navy, pink/magenta, brown/olive/ochre) differ in line style too.
ALGORITHM_COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink",
                    "tab:olive", "tab:cyan", "black", "navy", "#e7298a", "#a6761d"]
ALGORITHM_LINESTYLES = ["-", "--", "-."]
NOTE_WIDTH_CHARS = 52  # notes under the comparison's key, wrapped to the panel


class InputError(Exception):
    """A problem with the input or output, reported as one line."""


# ---------------------------------------------------------------------------------------- input


class Reader:
    """Typed access to a JSON object; a missing or mistyped key raises InputError naming it."""

    def __init__(self, data, source, prefix=""):
        self.data = data
        self.source = source
        self.prefix = prefix  # where `data` sits in the document, e.g. "algorithms[2]."

    def child(self, value, name):
        """A Reader of `value`, found at `name` (e.g. "waypoints[3]") below this one."""
        return Reader(value, self.source, f"{self.prefix}{name}.")

    def get(self, dotted, kind="number", optional=False):
        value = self.data
        keys = dotted.split(".")
        for depth, key in enumerate(keys):
            if not isinstance(value, dict) or key not in value:
                if optional:
                    return None
                raise InputError(f"{self.source}: missing key '{self.prefix}{'.'.join(keys[:depth + 1])}'")
            value = value[key]
        if value is None and optional:
            return None
        if not _is_kind(value, kind):
            raise InputError(f"{self.source}: '{self.prefix}{dotted}' must be {_KIND_NAMES[kind]}, "
                             f"got {json.dumps(value)[:40]}")
        return value

    def pair(self, dotted):
        """An [x, y] pair of numbers."""
        value = self.get(dotted, "list")
        if len(value) != 2 or not all(_is_kind(c, "number") for c in value):
            raise InputError(f"{self.source}: '{self.prefix}{dotted}' must be [x, y] numbers")
        return value

    def points(self, dotted, optional=False):
        """A list of [x, y] number pairs."""
        value = self.get(dotted, "list", optional)
        if value is None:
            return None
        if not all(isinstance(p, list) and len(p) == 2 and all(_is_kind(c, "number") for c in p) for p in value):
            raise InputError(f"{self.source}: '{self.prefix}{dotted}' must be a list of [x, y] number pairs")
        return value


_KIND_NAMES = {"number": "a number", "string": "a string", "list": "a list", "dict": "an object",
               "bool": "true or false"}


def _is_kind(value, kind):
    if kind == "number":
        return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    return isinstance(value, {"string": str, "list": list, "dict": dict, "bool": bool}[kind])


def load_json(file):
    try:
        with open(file, encoding="utf-8") as f:
            data = json.load(f)
    except FileNotFoundError:
        raise InputError(f"{file}: no such file") from None
    except OSError as e:
        raise InputError(f"{file}: cannot read: {e.strerror}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        where = f" at line {e.lineno}, column {e.colno}" if isinstance(e, json.JSONDecodeError) else ""
        reason = e.msg if isinstance(e, json.JSONDecodeError) else "not UTF-8 text"
        raise InputError(f"{file}: not valid JSON ({reason}{where}); riskpath plot reads the JSON of plan, evaluate, "
                         "compare or simulate") from None
    if not isinstance(data, dict):
        raise InputError(f"{file}: not a riskpath result or comparison (the JSON is not an object)")
    return data


@dataclass(frozen=True)
class Risk:
    """One risk point (path frame) and its keep-out radius."""

    x: float  # m
    y: float
    peak: float
    decay: float  # 1/m
    radius: float  # keep-out radius, m (R_V unless the risk has its own)


@dataclass(frozen=True)
class Field:
    """The risk points, their summed potential field P = sum peak exp(-decay K), the vehicle's limits."""

    risks: tuple  # Risk
    edge: bool  # K = centre distance - keep-out radius (edge) or the centre distance (center)
    radius: float  # the vehicle's R_V, m
    max_curvature: float  # 1/m
    max_heading_deg: float

    def at(self, xx, yy, np):
        total = 0.0
        for r in self.risks:
            distance = np.hypot(xx - r.x, yy - r.y)
            total = total + r.peak * np.exp(-r.decay * (distance - r.radius if self.edge else distance))
        return total

    def room(self, x, y, np):
        """Per point: the least distance to a risk's keep-out circle (<= 0 inside one), m."""
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        return np.min([np.hypot(x - r.x, y - r.y) - r.radius for r in self.risks], axis=0)


def read_field(r):
    """The `risk` of a one-risk result, or the `risks` (with `risk_distance`) of a chain's."""
    radius = r.get("limits.radius_m")
    several = r.get("risks", "list", optional=True)
    if several is None:
        distance = r.get("risk.distance", "string")
        position = r.pair("risk.position")
        risks = (Risk(position[0], position[1], r.get("risk.peak"), r.get("risk.decay"), radius),)
        where = "risk.distance"
    else:
        if not several:
            raise InputError(f"{r.source}: 'risks' is empty")
        distance = r.get("risk_distance", "string")
        risks = []
        for i, entry in enumerate(several):
            e = r.child(entry, f"risks[{i}]")
            position = e.pair("position")
            risks.append(Risk(position[0], position[1], e.get("peak"), e.get("decay"), e.get("radius_m")))
        risks = tuple(risks)
        where = "risk_distance"
    if distance not in ("edge", "center"):
        raise InputError(f"{r.source}: '{where}' must be \"edge\" or \"center\", got \"{distance}\"")
    return Field(risks, distance == "edge", radius, r.get("limits.max_curvature"), r.get("limits.max_heading_deg"))


@dataclass(frozen=True)
class View:
    """Path frame -> the plan view's axes: a rotation by `angle` (rad, CCW) and a shift."""

    angle: float
    origin: tuple
    xlabel: str
    ylabel: str
    note: str

    def apply(self, x, y, np):
        c, s = math.cos(self.angle), math.sin(self.angle)
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        return self.origin[0] + c * x - s * y, self.origin[1] + s * x + c * y


def read_view(r):
    """Geodetic: metres east/north of the start (path +X is the azimuth b clockwise from north, so
    east = x sin b - y cos b, north = x cos b + y sin b: a rotation by 90 deg - b). Local: the
    scenario's own x, y (a rotation by the heading, plus the origin)."""
    kind = r.get("frame.type", "string")
    if kind == "geodetic":
        azimuth = r.get("frame.azimuth_deg")
        lon, lat = r.get("frame.origin.lon_deg"), r.get("frame.origin.lat_deg")
        note = (f"origin (start) {abs(lon):.6f}°{'E' if lon >= 0 else 'W'} {abs(lat):.6f}°{'N' if lat >= 0 else 'S'}, "
                f"global path azimuth {azimuth:g}°")
        return View(math.radians(90.0 - azimuth), (0.0, 0.0), "east of the start (m)", "north of the start (m)", note)
    if kind == "local":
        heading = r.get("frame.heading_deg")
        origin = r.pair("frame.origin")
        trivial = heading == 0 and origin == [0, 0]
        note = "path frame" if trivial else f"scenario frame: start ({origin[0]:g}, {origin[1]:g}) m, heading {heading:g}°"
        return View(math.radians(heading), tuple(origin), "x (m)", "y (m)", note)
    raise InputError(f"{r.source}: 'frame.type' must be \"local\" or \"geodetic\", got \"{kind}\"")


@dataclass(frozen=True)
class Path_:
    """A sampled avoidance path (path frame) and its control polygons: the paper's one of 11
    points, or one of 6 per segment of a chain."""

    s: list
    x: list
    y: list
    heading_deg: list  # relative to the global path (the road's direction where it bends)
    curvature: list
    control: list  # polygons, each a list of [x, y]; none along a road that bends


def read_path(r):
    """The path of a result, or None for an infeasible plan (which carries none)."""
    waypoints = r.get("waypoints", "list", optional=True)
    if waypoints is None:
        if r.get("status", "string") == "ok":
            raise InputError(f"{r.source}: missing key 'waypoints'")
        return None
    if not waypoints:
        raise InputError(f"{r.source}: 'waypoints' is empty")
    columns = {key: [] for key in ("s", "x", "y", "heading_deg", "curvature")}
    for i, w in enumerate(waypoints):
        point = r.child(w, f"waypoints[{i}]")
        for key, values in columns.items():
            values.append(point.get(key))
    if r.get("chain.frame", "string", optional=True) == "frenet":
        control = []  # a chain along a road that bends: its control points are (s, d), not the plane's
    elif r.get("chain", "dict", optional=True) is None:
        control = [r.points("control_points")]
        if len(control[0]) != 11:
            raise InputError(f"{r.source}: 'control_points' must hold 11 points, got {len(control[0])}")
    else:
        segments = r.get("control_points", "list")
        control = [_polygon(r, segment, i) for i, segment in enumerate(segments)]
    return Path_(control=control, **columns)


def _polygon(r, segment, i):
    """Segment i's six control points of a chain."""
    if not (isinstance(segment, list) and len(segment) == 6
            and all(isinstance(p, list) and len(p) == 2 and all(_is_kind(c, "number") for c in p) for p in segment)):
        raise InputError(f"{r.source}: 'control_points[{i}]' must be a segment's 6 [x, y] points")
    return segment


@dataclass(frozen=True)
class Result:
    title: str
    status: str
    field: Field
    view: View
    path: object  # Path_ or None
    metrics: object  # dict or None
    reasons: list
    optimizer: object  # dict or None
    road: object  # the global path where it bends: a list of [x, y] (path frame), or None


def read_result(r, title):
    status = r.get("status", "string")
    field, view = read_field(r), read_view(r)
    path = read_path(r)
    metrics = None
    if path is not None:
        metrics = {key: r.get(f"metrics.{key}") for key in
                   ("risk", "length_m", "max_curvature", "max_heading_deg", "min_distance_m")}
        metrics["violations"] = [r.child(v, f"metrics.violations[{i}]").get("message", "string")
                                 for i, v in enumerate(r.get("metrics.violations", "list"))]
    optimizer = None
    if r.get("optimizer", "dict", optional=True) is not None:
        history = r.get("optimizer.history", "list")
        if not all(h is None or _is_kind(h, "number") for h in history):
            raise InputError(f"{r.source}: 'optimizer.history' must hold numbers or null")
        algorithm = r.get("optimizer.algorithm", "string")
        # the GA's result gives its population; the default planner's (fast) its samples and starts
        sizes = (f"population {r.get('optimizer.population'):g}" if algorithm == "iga" else
                 f"{r.get('optimizer.samples'):g} samples, {r.get('optimizer.starts'):g} starts")
        optimizer = {"algorithm": algorithm, "seed": r.get("optimizer.seed"), "sizes": sizes, "history": history}
    reasons = r.get("reasons", "list", optional=True) or []
    return Result(title, status, field, view, path, metrics, [str(x) for x in reasons], optimizer,
                  r.points("global_path", optional=True))


@dataclass(frozen=True)
class Algorithm:
    name: str
    risks: list  # feasible runs only
    runs: int
    within_limits_share: object  # ref32 only (its "feasible" means collision-free); None for the others
    median: object  # number or None
    median_path: object  # list of [x, y] or None


@dataclass(frozen=True)
class Comparison:
    title: str
    budget: float
    runs: float
    best_known: object  # (risk, method) or None
    field: Field
    view: View
    algorithms: list


def read_comparison(r, title):
    algorithms = []
    for i, a in enumerate(r.get("algorithms", "list")):
        entry = r.child(a, f"algorithms[{i}]")
        runs = entry.get("runs", "list")
        risks = [entry.child(run, f"runs[{j}]").get("risk", optional=True) for j, run in enumerate(runs)]
        algorithms.append(Algorithm(entry.get("name", "string"), [x for x in risks if x is not None], len(runs),
                                    entry.get("summary.within_limits_share", optional=True),
                                    entry.get("summary.median", optional=True),
                                    entry.points("median_path", optional=True)))
    if not algorithms:
        raise InputError(f"{r.source}: 'algorithms' is empty")
    best = None  # absent, or its risk null: no best-known line
    if r.get("best_known.risk", optional=True) is not None:
        best = (r.get("best_known.risk"), r.get("best_known.method", "string", optional=True) or "")
    name = r.get("scenario", "string")
    return Comparison(title or name, r.get("budget_evaluations"), r.get("runs"), best, read_field(r), read_view(r),
                      algorithms)


# -------------------------------------------------------------------------------------- drawing


def plan_extent(points, circles, pad):
    """Bounding box (x0, x1, y0, y1) of view points and the risks' keep-out circles (x, y, r), padded."""
    xs = [p[0] for p in points] + [c[0] + sign * c[2] for c in circles for sign in (-1, 1)]
    ys = [p[1] for p in points] + [c[1] + sign * c[2] for c in circles for sign in (-1, 1)]
    return min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad


def risk_circles(f, view, np):
    """Each risk's keep-out circle in the view: (x, y, radius)."""
    return [(*(float(v) for v in view.apply(r.x, r.y, np)), r.radius) for r in f.risks]


def draw_field(ax, fig, f, view, extent, np):
    """The summed risk field as a filled contour over (a generous margin around) the extent, with
    colorbar; each risk point and its keep-out circle. Returns the risks' centres in the view."""
    w, h = extent[1] - extent[0], extent[3] - extent[2]
    size = max(w, h)
    gx = np.linspace(extent[0] - size, extent[1] + size, 400)
    gy = np.linspace(extent[2] - size, extent[3] + size, 400)
    back = View(-view.angle, (0.0, 0.0), "", "", "")  # the view's rotation undone (shift first)

    def field_at(vx, vy):
        px, py = back.apply(vx - view.origin[0], vy - view.origin[1], np)
        return f.at(px, py, np)

    xx, yy = np.meshgrid(gx, gy)
    p = field_at(xx, yy)
    visible = field_at(*np.meshgrid(np.linspace(extent[0], extent[1], 50), np.linspace(extent[2], extent[3], 50)))
    levels = np.linspace(visible.min(), visible.max(), 13)
    filled = ax.contourf(xx, yy, p, levels=levels, cmap="YlOrRd", alpha=0.55, extend="both", zorder=0)
    radius = "its keep-out radius" if len(f.risks) > 1 else "R_V"
    label = f"risk P = Σ A·exp(−α(d − {radius}))" if f.edge else "risk P = Σ A·exp(−α d)"
    if len(f.risks) == 1:
        label = label.replace("Σ ", "")
    fig.colorbar(filled, ax=ax, label=f"{label}, d: distance to the risk (m)", format="%.3f", fraction=0.04,
                 aspect=25, pad=0.01)
    centres = []
    for i, (r, (cx, cy, _)) in enumerate(zip(f.risks, risk_circles(f, view, np))):
        one = len(f.risks) == 1
        ax.plot(cx, cy, marker="X", color="darkred", markersize=11, linestyle="none", zorder=7,
                label=f"risk point (A {r.peak:g}, α {r.decay:g} 1/m)" if one else ("risk points" if i == 0 else None))
        ax.add_patch(circle((cx, cy), r.radius, edgecolor="darkred", facecolor="none", linestyle=":", linewidth=1.2,
                            label=f"keep-out: R_V {r.radius:g} m around the risk" if one
                            else ("keep-out circles" if i == 0 else None)))
        if not one:
            ax.annotate(f"{i}: A {r.peak:g}, α {r.decay:g}, r {r.radius:g} m", (cx, cy), textcoords="offset points",
                        xytext=(6, 6), fontsize=7, color="darkred")
        centres.append((cx, cy))
    return centres


def circle(centre, radius, **style):
    from matplotlib.patches import Circle
    return Circle(centre, radius, **style)


def draw_global_path(ax, view, x_start, x_end, np, road=None):
    """The straight global path past both ends, or the road where it bends (its points, path frame)."""
    if road:
        gx, gy = view.apply([p[0] for p in road], [p[1] for p in road], np)
        ax.plot(gx, gy, color="dimgray", linestyle="-.", linewidth=1.3, zorder=2, label="global path (the road)")
        return
    margin = 0.15 * (x_end - x_start)
    gx, gy = view.apply([x_start - margin, x_end + margin], [0.0, 0.0], np)
    ax.plot(gx, gy, color="dimgray", linestyle="-.", linewidth=1.3, zorder=2, label="global path")


def finish_plan_axes(ax, view, extent, title, legend="best"):
    """Limits, labels, title; `legend` "best" (inside), "below" (under the axes) or None (drawn elsewhere)."""
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(view.xlabel)
    ax.set_ylabel(view.ylabel)
    ax.set_title(f"{title}\n{view.note}", fontsize=10)
    ax.grid(True, alpha=0.3)
    if legend == "below":
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.07), ncol=2, fontsize=8)
    elif legend == "best":
        ax.legend(loc="best", fontsize=8, framealpha=0.85)


def broken_masks(path, f, np):
    """Per waypoint: which limit it breaks (|k| > k_max, |heading| > limit, inside a keep-out circle)."""
    k = np.abs(np.asarray(path.curvature))
    heading = np.abs(np.asarray(path.heading_deg))
    return {"curvature": k > f.max_curvature, "heading": heading > f.max_heading_deg,
            "distance": f.room(path.x, path.y, np) <= 0.0}


def path_ends(result):
    """The path frame's abscissae of the global path's stretch to draw: the path's, or the risks' span."""
    path, f = result.path, result.field
    if path:
        return min(0.0, min(path.x)), max(path.x)
    return 0.0, 2.0 * max(r.x for r in f.risks)


def draw_result_plan(ax, fig, result, legend_below, np):
    f, view, path = result.field, result.view, result.path
    x_start, x_end = path_ends(result)
    points = [] if result.road else list(zip(*view.apply([x_start, x_end], [0.0, 0.0], np)))
    if result.road and not path:  # no path: the road near the risks
        near = [p for p in result.road if any(math.hypot(p[0] - r.x, p[1] - r.y) < 3 * r.radius + 20 for r in f.risks)]
        points += list(zip(*view.apply([p[0] for p in near], [p[1] for p in near], np)))
    if path:
        for polygon in path.control:
            points += list(zip(*view.apply([p[0] for p in polygon], [p[1] for p in polygon], np)))
        points += list(zip(*view.apply(path.x, path.y, np)))
    extent = plan_extent(points, risk_circles(f, view, np), pad=0.1 * (x_end - x_start) + 1.0)
    centres = draw_field(ax, fig, f, view, extent, np)
    draw_global_path(ax, view, x_start, x_end, np, result.road)
    if path is None:
        ax.text(0.5, 0.5, "no feasible path\n" + "\n".join(result.reasons), transform=ax.transAxes, ha="center",
                va="center", fontsize=12, color="darkred", bbox={"facecolor": "white", "alpha": 0.85})
    else:
        draw_path(ax, path, f, view, centres, np)
    finish_plan_axes(ax, view, extent, "Plan view, to scale", "below" if legend_below else "best")


def draw_path(ax, path, f, view, centres, np):
    """Avoidance path, control polygon(s), vehicle circle at the closest approach to the nearest
    keep-out circle, broken limits."""
    px, py = view.apply(path.x, path.y, np)
    ax.plot(px, py, color=PATH_COLOR, linewidth=2.4, zorder=4, label="avoidance path")
    chain = len(path.control) > 1
    for n, polygon in enumerate(path.control):
        cx, cy = view.apply([p[0] for p in polygon], [p[1] for p in polygon], np)
        label = "control polygon P0..P10" if not chain else ("control polygons, one per segment" if n == 0 else None)
        ax.plot(cx, cy, color="black", linewidth=0.8, linestyle="--", marker="o", markersize=4 if not chain else 3,
                zorder=3, label=label)
        if not chain:
            for i, (x, y) in enumerate(zip(cx, cy)):
                ax.annotate(f"P{i}", (x, y), textcoords="offset points", xytext=(3, 4), fontsize=7)
    rooms = [np.hypot(np.asarray(path.x) - r.x, np.asarray(path.y) - r.y) - r.radius for r in f.risks]
    nearest = int(np.argmin([room.min() for room in rooms]))
    i = int(np.argmin(rooms[nearest]))
    d = rooms[nearest][i] + f.risks[nearest].radius
    centre = centres[nearest]
    ax.add_patch(circle((px[i], py[i]), f.radius, edgecolor=PATH_COLOR, facecolor=PATH_COLOR, alpha=0.18,
                        linewidth=1.5, zorder=5, label=f"vehicle circle R_V at the closest approach"))
    ax.plot([px[i], centre[0]], [py[i], centre[1]], color=PATH_COLOR, linewidth=1.0, linestyle=":", zorder=5)
    ax.annotate(f"{d:.2f} m", ((px[i] + centre[0]) / 2, (py[i] + centre[1]) / 2), textcoords="offset points",
                xytext=(4, -10), fontsize=8, color=PATH_COLOR)
    for limit, mask in broken_masks(path, f, np).items():
        if mask.any():
            ax.scatter(px[mask], py[mask], label=f"breaks the {limit} limit", marker=BROKEN_MARKERS[limit],
                       **BROKEN_STYLE)


def draw_profile(ax, path, values, limit, ylabel, title, mask, np):
    """A quantity against arc length with its ±limit dashed and labelled; samples breaking it in red.
    `limit` is (value, name, unit)."""
    value, name, unit = limit
    for sign, va in ((1, "bottom"), (-1, "top")):
        ax.axhline(sign * value, **LIMIT_STYLE)
        ax.annotate(f"{'+' if sign > 0 else '−'}{name} {value:.4g}{unit}", xy=(0.99, sign * value),
                    xycoords=("axes fraction", "data"), ha="right", va=va, fontsize=8, color=LIMIT_STYLE["color"])
    ax.axhline(0.0, color="gray", linewidth=0.6)
    if path is None:
        ax.text(0.5, 0.5, "no feasible path", transform=ax.transAxes, ha="center", va="center", color="darkred")
    else:
        s, v = np.asarray(path.s), np.asarray(values)
        ax.plot(s, v, color=PATH_COLOR, linewidth=1.6)
        if mask.any():
            ax.scatter(s[mask], v[mask], label="breaks the limit", marker="x", **BROKEN_STYLE)
            ax.legend(loc="lower left", fontsize=8)
        ax.set_xlim(0.0, float(s[-1]))
        value = max(value, float(np.abs(v).max()))
    ax.set_ylim(-1.25 * value, 1.25 * value)
    ax.set_xlabel("arc length s (m)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)


def draw_history(ax, result, np):
    opt = result.optimizer
    ax.set_title("Best risk per generation", fontsize=10)
    if opt is None:
        ax.text(0.5, 0.5, "no optimiser history\n(evaluated curve)", transform=ax.transAxes, ha="center",
                va="center", fontsize=11, color="dimgray")
        ax.set_xticks([])
        ax.set_yticks([])
        return
    history = np.array([np.nan if h is None else h for h in opt["history"]], dtype=float)
    generations = np.arange(len(history))
    ax.set_title(f"Best risk per generation ({opt['algorithm']}, {opt['sizes']}, seed {opt['seed']:g})", fontsize=10)
    ax.set_xlabel("generation (0 = initial)" if opt["algorithm"] == "iga" else "round (0 = the first starts)")
    ax.set_ylabel("best feasible risk")
    ax.grid(True, alpha=0.3)
    feasible = np.isfinite(history)
    if not feasible.any():
        ax.set_xlim(0, max(len(history) - 1, 1))
        ax.set_yticks([])
        ax.text(0.5, 0.5, "no feasible candidate\nin any generation", transform=ax.transAxes, ha="center",
                va="center", color="darkred")
        return
    ax.step(generations, history, where="post", color=PATH_COLOR, linewidth=1.6, label="best-ever risk")
    first = int(np.argmax(feasible))
    if first > 0:
        ax.axvspan(0, first, color="gray", alpha=0.2, label=f"no feasible yet (to generation {first})")
    ax.annotate(f"final {history[-1]:.4f}", (generations[-1], history[-1]), textcoords="offset points",
                xytext=(-70, 10), fontsize=8)
    ax.legend(loc="upper right", fontsize=8)


SUMMARY_WIDTH_CHARS = 150  # the sheet's title, wrapped


def result_summary(result):
    if result.metrics is None:
        return textwrap.fill(f"{result.title}: no feasible path ({'; '.join(result.reasons)})", SUMMARY_WIDTH_CHARS)
    m, f = result.metrics, result.field
    verdict = "feasible" if not m["violations"] else "infeasible: " + "; ".join(m["violations"])
    # past several risks the distance is to the one whose keep-out circle the path comes nearest
    keep_out = f"R_V {f.radius:g} m" if len(f.risks) == 1 else "to the risk whose keep-out circle is nearest"
    return (textwrap.fill(f"{result.title}: {verdict}", SUMMARY_WIDTH_CHARS) +
            f"\nrisk {m['risk']:.4f} (K {'edge' if f.edge else 'center'}), "
            f"length {m['length_m']:.2f} m, max |k| {m['max_curvature']:.4f} of {f.max_curvature:.4f} 1/m, "
            f"max heading {m['max_heading_deg']:.1f}° of {f.max_heading_deg:g}°, "
            f"min distance {m['min_distance_m']:.2f} m ({keep_out})")


def wide(extent_points):
    xs, ys = [p[0] for p in extent_points], [p[1] for p in extent_points]
    return (max(xs) - min(xs)) >= (max(ys) - min(ys))


def result_figure(plt, result, np):
    """Wide plan views take the top row; tall ones (e.g. heading north) the left column."""
    f, view, path = result.field, result.view, result.path
    ends = list(zip(*view.apply(list(path_ends(result)), [0.0, 0.0], np)))
    if result.road and path:  # the path's own extent
        ends = list(zip(*view.apply(path.x, path.y, np)))
    fig = plt.figure(figsize=FIGURE_SIZE_IN, dpi=DPI, layout="constrained")
    tall = not wide(ends)
    if not tall:
        grid = fig.add_gridspec(2, 3, height_ratios=[1.35, 1.0])
        axes = [fig.add_subplot(grid[0, :])] + [fig.add_subplot(grid[1, i]) for i in range(3)]
    else:
        grid = fig.add_gridspec(3, 2, width_ratios=[1.0, 1.2])
        axes = [fig.add_subplot(grid[:, 0])] + [fig.add_subplot(grid[i, 1]) for i in range(3)]
    masks = broken_masks(path, f, np) if path else {"curvature": None, "heading": None}
    draw_result_plan(axes[0], fig, result, tall, np)
    draw_profile(axes[1], path, path.curvature if path else None, (f.max_curvature, "k_max", " 1/m"), "curvature k (1/m)",
                 "Curvature against arc length", masks["curvature"], np)
    draw_profile(axes[2], path, path.heading_deg if path else None, (f.max_heading_deg, "limit", "°"), "heading (deg)",
                 "Heading relative to the global path", masks["heading"], np)
    draw_history(axes[3], result, np)
    fig.suptitle(result_summary(result), fontsize=11)
    return fig


def algorithm_styles(count):
    """A (colour, line style) per optimiser: 13 distinct colours, line styles cycling so that
    neighbours differ where paths overlap (and pairs stay distinct past 13)."""
    return [(ALGORITHM_COLORS[i % len(ALGORITHM_COLORS)], ALGORITHM_LINESTYLES[i % len(ALGORITHM_LINESTYLES)])
            for i in range(count)]


def comparison_figure(plt, comparison, np):
    """Left: every optimiser's median-run path on one plan view (top) and the risk of every feasible
    run (bottom); right: the key to both, and notes (how the best known was found)."""
    c, f, view = comparison, comparison.field, comparison.view
    fig = plt.figure(figsize=FIGURE_SIZE_IN, dpi=DPI, layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=[2.3, 1.0], height_ratios=[1.0, 1.15])
    plan, box, key = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[:, 1])
    styles = algorithm_styles(len(c.algorithms))
    x_end = 2.0 * max(r.x for r in f.risks)
    points = list(zip(*view.apply([0.0, x_end], [0.0, 0.0], np)))
    for a in c.algorithms:
        if a.median_path:
            points += list(zip(*view.apply([p[0] for p in a.median_path], [p[1] for p in a.median_path], np)))
    extent = plan_extent(points, risk_circles(f, view, np), pad=0.1 * x_end + 1.0)
    draw_field(plan, fig, f, view, extent, np)
    draw_global_path(plan, view, 0.0, x_end, np)
    for a, (color, linestyle) in zip(c.algorithms, styles):
        label = f"{a.name}  {a.median:.4f}" if a.median is not None else f"{a.name}  no feasible run"
        if a.median_path:
            px, py = view.apply([p[0] for p in a.median_path], [p[1] for p in a.median_path], np)
            plan.plot(px, py, color=color, linestyle=linestyle, linewidth=1.6, zorder=4, label=label)
        else:  # still in the key, so that colours match the box plot
            plan.plot([], [], color=color, linestyle=linestyle, linewidth=1.6, label=label)
    finish_plan_axes(plan, view, extent, "Median-run path of each optimiser (to scale)", legend=None)
    draw_risk_boxes(box, c, styles, np)
    draw_comparison_key(key, plan, box, c)
    fig.suptitle(f"{c.title}: {len(c.algorithms)} optimisers, {c.runs:g} runs each, "
                 f"{c.budget:g} evaluations per run", fontsize=11)
    return fig


def draw_risk_boxes(ax, c, styles, np):
    """Horizontal box plot of each optimiser's feasible-run risks, the runs as jittered points, first
    optimiser on top; names (feasible runs / runs) on the y axis; the best known dashed, with the gap
    to it on the top axis."""
    rng = np.random.default_rng(0)
    rows = range(len(c.algorithms), 0, -1)
    for row, a, (color, _) in zip(rows, c.algorithms, styles):
        if not a.risks:
            ax.text(0.5, row, "no feasible run", transform=ax.get_yaxis_transform(), va="center", ha="center",
                    fontsize=8, color="darkred")
            continue
        line = {"color": color, "linewidth": 1.2}
        ax.boxplot([a.risks], positions=[row], vert=False, widths=0.6, showfliers=False, boxprops=line,
                   whiskerprops=line, capprops=line, medianprops={"color": color, "linewidth": 2.4})
        ax.scatter(a.risks, row + rng.uniform(-0.18, 0.18, len(a.risks)), s=12, color=color, alpha=0.75, zorder=3)
    ax.set_yticks(list(rows))
    ax.set_yticklabels([f"{a.name}{'*' if a.within_limits_share is not None else ''} ({len(a.risks)}/{a.runs})"
                        for a in c.algorithms], fontsize=9)
    ax.set_ylim(0.4, len(c.algorithms) + 0.6)
    if c.best_known is not None:
        best = c.best_known[0]
        ax.axvline(best, color="black", linestyle="--", linewidth=1.0, zorder=2, label=f"best known {best:.4f}")
        gap = ax.secondary_xaxis("top", functions=(lambda r: (r / best - 1.0) * 100.0,
                                                    lambda g: best * (1.0 + g / 100.0)))
        gap.set_xlabel("gap to the best known (%)", fontsize=9)
    ax.set_xlabel("risk of a feasible run (lower is better)")
    ax.set_title("Risk per optimiser (feasible runs / runs; infeasible runs excluded)", fontsize=10)
    ax.grid(True, axis="x", alpha=0.3)


def draw_comparison_key(ax, plan, box, c):
    """The legend of the plan view and the box plot on its own panel (the optimisers first, as in the
    box plot), then the notes below it."""
    ax.axis("off")
    handles, labels = plan.get_legend_handles_labels()
    best_handles, best_labels = box.get_legend_handles_labels()
    optimisers = len(c.algorithms)
    ax.legend(handles[-optimisers:] + best_handles + handles[:-optimisers],
              labels[-optimisers:] + best_labels + labels[:-optimisers], loc="upper left", bbox_to_anchor=(0.0, 1.0),
              borderaxespad=0.0, fontsize=8.5, handlelength=2.6, frameon=False, alignment="left",
              title="optimiser, risk of its median run", title_fontsize=9)
    notes = [f"{a.name}*: feasible means collision-free, its own criterion; {a.within_limits_share * 100:.0f}% "
             "of its runs also keep the curvature and heading limits" for a in c.algorithms
             if a.within_limits_share is not None]
    if c.best_known is not None and c.best_known[1]:
        notes.append(f"best known: {c.best_known[1]}")
    ax.text(0.0, 0.0, "\n\n".join(textwrap.fill(note, NOTE_WIDTH_CHARS) for note in notes), transform=ax.transAxes,
            ha="left", va="bottom", fontsize=7, color="dimgray", linespacing=1.3)


# ------------------------------------------------------------------------------------- report


def layout_report(fig):
    """What the figure shows where, for tests: its size, and per axes (child axes such as the gap
    axis included) its box, whether its frame is drawn, the tick labels drawn and the legend entries
    with their colours. Boxes are [x0, y0, x1, y1] in pixels of the figure, origin bottom left."""
    from matplotlib.colors import to_hex
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()

    def box(artist):
        extent = artist.get_window_extent(renderer)
        return [round(v, 1) for v in (extent.x0, extent.y0, extent.x1, extent.y1)]

    def drawn_tick_labels(axis):
        low, high = sorted(axis.get_view_interval())
        tolerance = 1e-9 * max(1.0, abs(high - low))
        return [label for tick in axis.get_major_ticks() if low - tolerance <= tick.get_loc() <= high + tolerance
                for label in (tick.label1, tick.label2) if label.get_visible() and label.get_text()]

    def colour(handle):  # a line's colour, else a patch's edge (the keep-out circle has no face)
        return to_hex(handle.get_color() if hasattr(handle, "get_color") else handle.get_edgecolor())

    def legend(ax):
        found = ax.get_legend()
        if found is None:
            return None
        handles = getattr(found, "legend_handles", None) or found.legendHandles  # the name since matplotlib 3.7
        return {"box": box(found), "entries": [
            {"label": text.get_text(), "color": colour(handle),
             "linestyle": handle.get_linestyle() if hasattr(handle, "get_linestyle") else None}
            for text, handle in zip(found.get_texts(), handles)]}

    def describe(ax):
        return {"title": ax.get_title() if hasattr(ax, "get_title") else "", "box": box(ax), "frame": ax.axison,
                "tick_labels": [{"text": label.get_text(), "box": box(label)}
                                for axis in (ax.xaxis, ax.yaxis) for label in drawn_tick_labels(axis)],
                "legend": legend(ax)}

    every_axes = [child for ax in fig.axes for child in [ax, *ax.child_axes]]
    width, height = fig.canvas.get_width_height()
    return {"size_px": [width, height], "axes": [describe(ax) for ax in every_axes]}


def write_report(fig, file):
    try:
        with open(file, "w", encoding="utf-8") as f:
            json.dump(layout_report(fig), f, indent=1, ensure_ascii=False)
    except OSError as e:
        raise InputError(f"{file}: cannot write: {e.strerror}") from None


# ----------------------------------------------------------------------------------------- main


def load_plotting():
    """matplotlib (Agg) and numpy, or InputError saying what to install."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError as e:
        raise InputError(f"{sys.executable} cannot import {e.name or 'matplotlib'}: {INSTALL_HINT}") from None
    return plt, np


def output_format(out):
    fmt = FORMATS.get(out.suffix.lower())
    if fmt is None:
        raise InputError(f"{out}: unsupported figure format '{out.suffix}' (use .png, .svg or .pdf)")
    return fmt


def save_atomic(fig, out, fmt):
    """Saves to a temporary file beside `out`, then renames it: whole or not at all."""
    directory = out.parent if str(out.parent) else Path(".")
    try:
        fd, temp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp", dir=directory)
    except OSError as e:
        raise InputError(f"{out}: cannot write: {e.strerror}") from None
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format=fmt, dpi=DPI, metadata={"Software": "riskpath"} if fmt == "png" else None)
        os.replace(temp, out)
    except OSError as e:
        Path(temp).unlink(missing_ok=True)
        raise InputError(f"{out}: cannot write: {e.strerror}") from None
    except BaseException:
        Path(temp).unlink(missing_ok=True)
        raise


def save_in_place(fig, out, fmt):
    """Writes into `out` as it is (the riskpath CLI's staged temporary file, renamed by the CLI)."""
    try:
        with open(out, "wb") as f:
            fig.savefig(f, format=fmt, dpi=DPI, metadata={"Software": "riskpath"} if fmt == "png" else None)
    except OSError as e:
        raise InputError(f"{out}: cannot write: {e.strerror}") from None


def render(json_file, out, title, in_place=False, report=None):
    fmt = output_format(out)
    plt, np = load_plotting()
    data = load_json(json_file)
    reader = Reader(data, Path(json_file).name)
    try:
        fig = build_figure(plt, np, data, reader, json_file, title)
    except (KeyError, IndexError, TypeError, ValueError, AttributeError) as e:
        # a damaged file the readers did not catch: name what is wrong, never a traceback
        what = f"missing key {e}" if isinstance(e, KeyError) else f"{type(e).__name__}: {e}"
        raise InputError(f"{reader.source}: not a complete riskpath result, comparison or trace ({what})") from None
    (save_in_place if in_place else save_atomic)(fig, out, fmt)
    if report:
        write_report(fig, report)
    plt.close(fig)


def build_figure(plt, np, data, reader, json_file, title):
    if "algorithms" in data:
        return comparison_figure(plt, read_comparison(reader, title), np)
    elif "status" in data:
        return result_figure(plt, read_result(reader, title or Path(json_file).name), np)
    elif "trace" in data:
        import plot_simulation  # the `riskpath simulate` sheet, beside this script
        return plot_simulation.simulation_figure(plt, np, data, title or Path(json_file).name, InputError, reader.source)
    else:
        raise InputError(f"{reader.source}: not a riskpath result (no 'status'), comparison (no 'algorithms') "
                         "or simulation (no 'trace')")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("json_file", help="result JSON (plan/evaluate) or comparison JSON (compare)")
    parser.add_argument("-o", "--out", help="figure file, .png, .svg or .pdf (default: JSON_FILE with .png)")
    parser.add_argument("--title", default="", help="name shown in the title (default: the scenario or file name)")
    parser.add_argument("--in-place", action="store_true",
                        help="write into --out as it is (the caller stages and renames it)")
    parser.add_argument("--report", metavar="FILE",
                        help="also write the figure's layout (axes, tick labels, legend entries and colours, in "
                             "pixels) as JSON to FILE, for tests")
    args = parser.parse_args(argv)
    out = Path(args.out) if args.out else Path(args.json_file).with_suffix(".png")
    try:
        render(args.json_file, out, args.title, args.in_place, args.report)
    except InputError as e:
        print(e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
