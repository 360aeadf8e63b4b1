#!/usr/bin/python3
"""Draws the paper's figures from the data `trajlab reproduce paper` wrote (docs/reproduction.md).

    /usr/bin/python3 plot_paper_figures.py OUT [--figures DIR] [--formats png,pdf]

OUT is the command's output directory (manifest.json, data/<env>/...). For every environment:
  fig<N>_<env>       Figs. 4 / 5: (a) map, (b) A* path, (c) safety corridor, (d) trajectory
  fig3_<env>         Fig. 3: (a) uniform and (b) trapezoidal velocity profiles, (c) both
                     trajectories on the same corridor
  overshoot_<env>    §2.2-2.3: the minimum-snap trajectory through the A* waypoints with its
                     collisions and corridor exits marked, beside the Bezier trajectory
Needs Debian's python3-matplotlib and python3-numpy (scripts/install-deps.sh).
"""

import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

# One palette for every figure: the paper's colours where it names them (light-blue corridor,
# green optimised trajectory; Fig. 3c blue and orange), dark obstacles.
OBSTACLE = 0.16          # grey level of occupied cells (0 black, 1 white)
CORRIDOR_FACE = "#7fb8e6"
CORRIDOR_EDGE = "#3a7ab8"
PATH = "#1f4e9c"
WAYPOINT = "#d62728"
TRAJECTORY = "#2ca02c"
MIN_SNAP = "#9467bd"
COLLISION = "#e6194b"
UNIFORM = "#1f77b4"
TRAPEZOIDAL = "#ff7f0e"

plt.rcParams.update({
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "legend.fontsize": 8.5,
    "figure.dpi": 100,
    "savefig.dpi": 200,
    "svg.fonttype": "none",
})


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def read_pgm(path):
    """Binary P5 PGM -> uint8 array, row 0 = top of the image."""
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        tokens.append(data[pos:end])
        pos = end
    if tokens[0] != b"P5":
        raise ValueError(f"{path}: not a binary PGM")
    width, height = int(tokens[1]), int(tokens[2])
    pixels = np.frombuffer(data, dtype=np.uint8, count=width * height, offset=pos + 1)
    return pixels.reshape(height, width)


def read_trajectory(path):
    with open(path, encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


class Environment:
    def __init__(self, out_dir, entry):
        self.name = entry["name"]
        self.title = entry["title"]
        d = os.path.join(out_dir, entry["dir"])
        self.home = read_json(os.path.join(d, "home.json"))
        self.image = read_pgm(os.path.join(d, "map.pgm"))
        self.path = read_json(os.path.join(d, "path.json"))
        self.corridor = read_json(os.path.join(d, "corridor.json"))
        self.profiles = read_json(os.path.join(d, "profiles.json"))
        self.excursion = read_json(os.path.join(d, "excursion.json"))
        self.runs = {name: read_trajectory(os.path.join(d, f"trajectory_{name}.csv"))
                     for name in entry["runs"]}
        self.figure = self.home.get("paper_figure", -1)


# ------------------------------------------------------------------ drawing helpers
def draw_map(ax, env):
    grey = np.where(env.image < 128, OBSTACLE, 1.0)
    x0, x1, y0, y1 = env.home["extent"]
    ax.imshow(grey, cmap="gray", vmin=0.0, vmax=1.0, extent=(x0, x1, y0, y1),
              origin="upper", interpolation="nearest", zorder=0)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.tick_params(length=2)


def draw_endpoints(ax, env):
    sx, sy = env.home["start"]
    gx, gy = env.home["goal"]
    ax.plot(sx, sy, "o", ms=7, mfc="#ffd92f", mec="black", mew=0.8, zorder=6)
    ax.plot(gx, gy, "*", ms=11, mfc="#ffd92f", mec="black", mew=0.8, zorder=6)


def draw_corridor(ax, env, alpha=0.35):
    for box in env.corridor["boxes"]:
        (x0, y0), (x1, y1) = box["min"], box["max"]
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=CORRIDOR_FACE,
                               edgecolor=CORRIDOR_EDGE, linewidth=0.7, alpha=alpha, zorder=1))


def draw_path(ax, env, dense=True):
    if dense:
        cells = np.array(env.path["search"]["waypoints"])
        ax.plot(cells[:, 0], cells[:, 1], "-", color=PATH, lw=1.0, zorder=3)
    w = np.array(env.path["simplified"]["waypoints"])
    ax.plot(w[:, 0], w[:, 1], "o", ms=3.5, mfc="white", mec=WAYPOINT, mew=1.0, zorder=4)


def draw_trajectory(ax, samples, color, lw=1.8, zorder=5, ls="-"):
    ax.plot(samples["x"], samples["y"], ls, color=color, lw=lw, zorder=zorder,
            solid_capstyle="round")


def save(fig, figures_dir, stem, formats):
    for ext in formats:
        fig.savefig(os.path.join(figures_dir, f"{stem}.{ext}"), bbox_inches="tight",
                    pad_inches=0.03)
    plt.close(fig)
    return [f"{stem}.{ext}" for ext in formats]


LEGEND_MAP = [
    Patch(facecolor=str(OBSTACLE), label="obstacle"),
    Line2D([], [], marker="o", ls="none", mfc="#ffd92f", mec="black", ms=7, label="start"),
    Line2D([], [], marker="*", ls="none", mfc="#ffd92f", mec="black", ms=11, label="goal"),
]
LEGEND_PATH = Line2D([], [], color=PATH, lw=1.0, label="A* path")
LEGEND_WAYPOINTS = Line2D([], [], marker="o", ls="none", mfc="white", mec=WAYPOINT, ms=4,
                          label="A* waypoints")
LEGEND_CORRIDOR = Patch(facecolor=CORRIDOR_FACE, edgecolor=CORRIDOR_EDGE, alpha=0.5,
                        label="safety corridor")


# ------------------------------------------------------------------ Figs. 4 and 5
def plot_environment_figure(env, figures_dir, formats):
    fig, axes = plt.subplots(1, 4, figsize=(15.5, 4.6), constrained_layout=True)
    titles = ["(a) Environment map", "(b) A* path", "(c) Safety corridor",
              "(d) Optimised trajectory"]
    for ax, title in zip(axes, titles):
        draw_map(ax, env)
        draw_endpoints(ax, env)
        ax.set_title(title)
    for ax in axes[1:]:
        ax.set_ylabel("")
    draw_path(axes[1], env)
    draw_corridor(axes[2], env)
    draw_path(axes[2], env)
    draw_corridor(axes[3], env)
    draw_path(axes[3], env, dense=False)
    draw_trajectory(axes[3], env.runs["bezier"], TRAJECTORY)
    handles = LEGEND_MAP + [LEGEND_PATH, LEGEND_WAYPOINTS, LEGEND_CORRIDOR,
                            Line2D([], [], color=TRAJECTORY, lw=1.8,
                                   label="optimised trajectory (Bezier minimum snap)")]
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=len(handles), frameon=False)
    number = env.figure if env.figure > 0 else "?"
    fig.suptitle(f"Fig. {number} (trajlab stand-in): {env.title}, "
                 f"{env.home['width']}×{env.home['height']} cells at {env.home['resolution']} m")
    return save(fig, figures_dir, f"fig{number}_{env.name}", formats)


# ------------------------------------------------------------------ Fig. 3
def speed(samples):
    return np.hypot(samples["vx"], samples["vy"])


def plot_profile(ax, profile, samples, color, title, v_max, fastest=None):
    t, v = np.array(profile["time"]), np.array(profile["speed"])
    ax.plot(t, v, "-", color=color, lw=1.8, label="allocated profile")
    scale = profile.get("final_time_scale", 1.0) or 1.0
    if scale != 1.0:
        # What the QP was finally given: every duration scaled by the time optimiser
        # (min_scale's smallest feasible factor, or the x1.5 retries).
        ax.plot(t * scale, v / scale, "-", color=color, lw=1.0, alpha=0.45,
                label=f"allocation × {scale:.3g} (time optimiser)")
    ax.plot(samples["t"], speed(samples), "--", color="0.25", lw=1.0,
            label="‖v(t)‖ of the optimised trajectory")
    end = max(t[-1] * scale, samples["t"][-1])
    if fastest is not None:
        # The same corridor with per-segment minimum time (timeopt min_time).
        ax.plot(fastest["t"], speed(fastest), "-", color="0.1", lw=0.9,
                label="‖v(t)‖ with min_time")
        end = max(end, fastest["t"][-1])
    ax.axhline(v_max, color="0.55", lw=0.8, ls=":")
    ax.text(0.99, v_max, " v_max", transform=ax.get_yaxis_transform(), ha="right",
            va="bottom", color="0.4", fontsize=8)
    ax.set_xlim(0, end)
    ax.set_ylim(0, v_max * 1.75)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("speed (m/s)")
    ax.set_title(title)
    ax.legend(loc="upper right", frameon=False)
    ax.grid(alpha=0.25, lw=0.5)


def zoom_to_corridor(ax, env, margin=0.6):
    """Equal-aspect window around the corridor, so two close trajectories can be told apart."""
    boxes = env.corridor["boxes"]
    x0 = min(b["min"][0] for b in boxes) - margin
    x1 = max(b["max"][0] for b in boxes) + margin
    y0 = min(b["min"][1] for b in boxes) - margin
    y1 = max(b["max"][1] for b in boxes) + margin
    half = max(x1 - x0, y1 - y0) / 2
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    ex0, ex1, ey0, ey1 = env.home["extent"]
    ax.set_xlim(max(ex0, cx - half), min(ex1, cx + half))
    ax.set_ylim(max(ey0, cy - half), min(ey1, cy + half))


def plot_fig3(env, figures_dir, formats):
    fig = plt.figure(figsize=(14.5, 4.4), constrained_layout=True)
    grid = fig.add_gridspec(1, 3, width_ratios=[1.25, 1.25, 1.0])
    a, b, c = (fig.add_subplot(grid[0, i]) for i in range(3))
    v_max = env.profiles["v_max"]
    plot_profile(a, env.profiles["uniform"], env.runs["uniform"], UNIFORM,
                 "(a) Uniform time allocation", v_max, env.runs.get("uniform_min_time"))
    plot_profile(b, env.profiles["trapezoidal"], env.runs["bezier"], TRAPEZOIDAL,
                 "(b) Trapezoidal time allocation", v_max, env.runs.get("bezier_min_time"))
    draw_map(c, env)
    draw_corridor(c, env, alpha=0.22)
    draw_trajectory(c, env.runs["uniform"], UNIFORM, lw=1.5)
    draw_trajectory(c, env.runs["bezier"], TRAPEZOIDAL, lw=1.5)
    draw_endpoints(c, env)
    zoom_to_corridor(c, env)
    c.set_title("(c) Trajectories of the two allocations")
    c.legend(handles=[Line2D([], [], color=UNIFORM, lw=1.5, label="uniform"),
                      Line2D([], [], color=TRAPEZOIDAL, lw=1.5, label="trapezoidal"),
                      LEGEND_CORRIDOR],
             loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, frameon=False)
    fig.suptitle(f"Fig. 3 (trajlab): time allocation on the corridor of the {env.title.lower()}")
    return save(fig, figures_dir, f"fig3_{env.name}", formats)


# ------------------------------------------------------------------ overshoot figure
def mark_intervals(ax, samples, intervals, color, lw, label_point):
    t = samples["t"]
    for interval in intervals:
        inside = (t >= interval["begin_s"] - 1e-9) & (t <= interval["end_s"] + 1e-9)
        if inside.sum() >= 2:
            ax.plot(samples["x"][inside], samples["y"][inside], "-", color=color, lw=lw,
                    zorder=7, solid_capstyle="round")
        if label_point:
            px, py = interval["worst_point"]
            ax.plot(px, py, "x", color=color, ms=8, mew=2.0, zorder=8)


def plot_overshoot(env, figures_dir, formats):
    fig, (a, b) = plt.subplots(1, 2, figsize=(10.5, 5.4), constrained_layout=True)
    snap, bez = env.excursion["min_snap"], env.excursion["bezier"]
    for ax in (a, b):
        draw_map(ax, env)
        draw_corridor(ax, env, alpha=0.18)
        draw_path(ax, env, dense=False)
        draw_endpoints(ax, env)
    b.set_ylabel("")
    draw_trajectory(a, env.runs["min_snap"], MIN_SNAP, lw=1.5)
    mark_intervals(a, env.runs["min_snap"], snap["corridor_exits"], "#ff9f1c", 3.2, False)
    mark_intervals(a, env.runs["min_snap"], snap["collisions"], COLLISION, 3.2, True)
    a.set_title(f"(a) §2.2 minimum snap through the A* waypoints\n"
                f"{len(snap['collisions'])} collisions (min clearance "
                f"{snap['min_clearance_m']:.2f} m), {snap['max_outside_corridor_m']:.2f} m "
                f"outside the corridor")
    draw_trajectory(b, env.runs["bezier"], TRAJECTORY, lw=1.8)
    b.set_title(f"(b) Bezier minimum snap in the corridor (§2.3)\n"
                f"{len(bez['collisions'])} collisions (min clearance {bez['min_clearance_m']:.2f} m), "
                f"{bez['max_outside_corridor_m']:.2f} m outside the corridor")
    handles = LEGEND_MAP + [LEGEND_WAYPOINTS, LEGEND_CORRIDOR,
                            Line2D([], [], color=MIN_SNAP, lw=1.5, label="minimum snap (§2.2)"),
                            Line2D([], [], color="#ff9f1c", lw=3.2, label="outside the corridor"),
                            Line2D([], [], color=COLLISION, lw=3.2, marker="x", mew=2,
                                   label="in an obstacle (deepest ×)"),
                            Line2D([], [], color=TRAJECTORY, lw=1.8, label="Bezier (§2.3)")]
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=5, frameon=False)
    fig.suptitle(f"Overshoot of the §2.2 trajectory: {env.title}")
    return save(fig, figures_dir, f"overshoot_{env.name}", formats)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="output directory of `trajlab reproduce paper`")
    parser.add_argument("--figures", help="where to write the figures (default OUT/figures)")
    parser.add_argument("--formats", default="png,pdf", help="comma-separated file types")
    args = parser.parse_args()
    figures_dir = args.figures or os.path.join(args.out, "figures")
    formats = [f.strip() for f in args.formats.split(",") if f.strip()]
    os.makedirs(figures_dir, exist_ok=True)
    manifest = read_json(os.path.join(args.out, "manifest.json"))
    written = []
    for entry in manifest["environments"]:
        if not {"bezier", "uniform", "min_snap"} <= set(entry.get("runs", [])):
            print(f"plot: skipping {entry['name']}: not every run produced a trajectory",
                  file=sys.stderr)
            continue
        env = Environment(args.out, entry)
        written += plot_environment_figure(env, figures_dir, formats)
        written += plot_fig3(env, figures_dir, formats)
        written += plot_overshoot(env, figures_dir, formats)
    print(f"plot: wrote {len(written)} files to {figures_dir}: {' '.join(written)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
