#!/usr/bin/env python3
"""Figures of a tuning directory (paper Fig. 2a-d and 3), as PNG files.

    tune_plots.py DIR [--bench BENCH.json]

Reads DIR/figures/figure_runs.json and each run's log.csv and summary.json
there (written by `mpcg tune` / `mpcg tune plot`), and optionally the output of
`mpcg bench --json` for the solve-time box plots. Writes DIR/figures/*.png.
Needs numpy and matplotlib (Debian: python3-numpy, python3-matplotlib).
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402

from log_csv import read_log  # noqa: E402  (beside this script)

TRIANGLE_EVERY_S = 5.0  # heading triangles along the paths, as in the paper's figures


def read_runs(figures):
    with open(os.path.join(figures, "figure_runs.json")) as f:
        runs = json.load(f)
    for run in runs:
        base = os.path.join(figures, "runs", run["name"])
        run["log"] = read_log(os.path.join(base, "log.csv"))
        with open(os.path.join(base, "summary.json")) as f:
            run["waypoints"] = json.load(f)["scenario"]["waypoints"]
    return runs


def arrowhead(psi):
    """A narrow isosceles triangle pointing along heading psi (from +x,
    counter-clockwise). An equilateral one would not show its direction:
    it looks the same turned by 120 degrees."""
    c, s = math.cos(psi), math.sin(psi)
    shape = [(1.0, 0.0), (-0.6, 0.45), (-0.6, -0.45), (1.0, 0.0)]  # pointing along +x
    return [(c * u - s * v, s * u + c * v) for u, v in shape]


def heading_triangles(ax, log, color):
    """Black-edged triangles pointing along the heading every few seconds."""
    t, x, y, psi = log["t"], log["x"], log["y"], log["psi"]
    next_t = 0.0
    for k in range(len(t)):
        if t[k] + 1e-9 < next_t:
            continue
        next_t += TRIANGLE_EVERY_S
        ax.plot(x[k], y[k], marker=arrowhead(psi[k]), markersize=9, color=color,
                markeredgecolor="black", markeredgewidth=0.6, linestyle="none")


def plot_paths(runs, title, out):
    fig, ax = plt.subplots(figsize=(7, 7))
    for i, run in enumerate(runs):
        color = f"C{i % 10}"
        log = run["log"]
        ax.plot(log["x"], log["y"], color=color, label=run["label"])
        heading_triangles(ax, log, color)
    wp = runs[0]["waypoints"]
    ax.plot([p[0] for p in wp], [p[1] for p in wp], "k--", label="reference line")
    ys = [v for run in runs for v in run["log"]["y"]]
    ax.set_ylim(min(ys) - 2.0, max(ys) + 2.0)
    ax.set_xlabel("x [m] (east)")
    ax.set_ylabel("y [m] (north)")
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_yaw_rates(runs, title, out):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for i, run in enumerate(runs):
        log = run["log"]
        ax.plot(log["t"], [math.degrees(v) for v in log["r"]], color=f"C{i % 10}",
                label=run["label"], linewidth=1.0)
    bound = math.degrees(runs[0]["r_max"])
    ax.axhline(bound, color="red", linestyle="--", label="yaw-rate bound")
    ax.axhline(-bound, color="red", linestyle="--")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("r [deg/s]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_solve_times(bench_file, out):
    """Boxes from the percentiles `mpcg bench --json` keeps: p25-p75 box,
    median line, p05-p95 whiskers."""
    with open(bench_file) as f:
        bench = json.load(f)
    cells = bench["cells"]
    models = sorted({c["model"] for c in cells}, key=lambda m: m != "linear")
    fig, axes = plt.subplots(len(models), 1, figsize=(12, 4 * len(models)), squeeze=False)
    for ax, model in zip(axes[:, 0], models):
        mine = sorted((c for c in cells if c["model"] == model),
                      key=lambda c: (c["Nsteps"], c["Tp"]))
        stats = [{"med": c["median_ms"], "q1": c["p25_ms"], "q3": c["p75_ms"],
                  "whislo": c["p05_ms"], "whishi": c["p95_ms"], "fliers": [],
                  "label": f'{c["Nsteps"]}/{c["Tp"]:g}'} for c in mine]
        ax.bxp(stats, showfliers=False)
        ax.set_yscale("log")
        ax.set_xlabel("Nsteps / Tp [s]")
        ax.set_ylabel("solve time per sample [ms]")
        ax.set_title(f"{model} model: per-sample solve time, {bench.get('repeat', '?')} runs per "
                     "cell (box p25-p75, whiskers p05-p95)")
        ax.tick_params(axis="x", labelrotation=90)
        ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def ic_text(run):
    return f'd0 = {run["d0"]:g} m, beta0 = {run["beta0"]:.4f} rad'


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", help="tuning output directory")
    parser.add_argument("--bench", help="JSON file written by `mpcg bench --json`")
    args = parser.parse_args()
    figures = os.path.join(args.dir, "figures")
    runs = read_runs(figures)
    written = []
    groups = {}
    for run in runs:
        groups.setdefault(run["group"], []).append(run)
    stage1 = sorted(g for g in groups if g.startswith("stage1-ic"))
    for k, group in enumerate(stage1):
        letter = "ab"[k] if k < 2 else str(k)
        ic = ic_text(groups[group][0])
        written.append(plot_paths(groups[group], f"Best response per Tp, {ic}",
                                  os.path.join(figures, f"fig2{letter}_paths_{group}.png")))
    if stage1:
        # The paper's Fig. 2c shows the d0 = 5 m runs: the last IC by convention.
        group = groups[stage1[-1]]
        written.append(plot_yaw_rates(group, f"Yaw rate, best response per Tp, {ic_text(group[0])}",
                                      os.path.join(figures, "fig2c_yaw_rates.png")))
    if args.bench:
        written.append(plot_solve_times(args.bench, os.path.join(figures, "fig2d_solve_times.png")))
    if "stage2" in groups:
        run = groups["stage2"][0]
        written.append(plot_paths(
            groups["stage2"],
            f'Best 6 cost weights at Tp = {run["Tp"]:g} s, Nsteps = {run["Nsteps"]}, {ic_text(run)}',
            os.path.join(figures, "fig3_stage2_paths.png")))
    for path in written:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
