#!/usr/bin/env python3
"""Figures of one run (`mpcg plot`, docs/plot.md): its path with the mission's
lines and arcs, d and beta, r and r_ref against the yaw-rate bound, and the
solver's time and iterations, from a log.csv.

Usage: run_plots.py LOG.csv SPEC.json OUT_DIR

SPEC.json, written by `mpcg plot`, holds what the log does not: the mission
path sampled as polylines (the guidance's own geometry, so nothing here
recomputes an arc), the yaw-rate bound and a title. The script writes
path.png, errors.png, yaw_rate.png and solver.png into OUT_DIR, and
plot.json: for each figure, the series it drew and their point counts.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

from log_csv import read_log  # noqa: E402  (beside this script)


def save(fig, out, name, drawn, series):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)
    drawn[name] = series


def plot_path(log, spec, out, drawn):
    fig, ax = plt.subplots(figsize=(8, 6))
    series = {}
    for k, segment in enumerate(spec["segments"]):
        ax.plot([p[0] for p in segment], [p[1] for p in segment], "k--", lw=1,
                label="mission (lines and arcs)" if k == 0 else None)
    series["segments"] = len(spec["segments"])
    ax.plot(log["x"], log["y"], color="tab:red", lw=1.2, label="vehicle")
    series["vehicle"] = len(log["x"])
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(spec["title"])
    save(fig, out, "path.png", drawn, series)


def plot_errors(log, spec, out, drawn):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
    top.plot(log["t"], log["d"], color="tab:blue", lw=1)
    top.set_ylabel("d [m]")
    bottom.plot(log["t"], [math.degrees(b) for b in log["beta"]], color="tab:orange", lw=1)
    bottom.set_ylabel("beta [deg]")
    bottom.set_xlabel("t [s]")
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
    top.set_title("cross-track and heading error: " + spec["title"])
    save(fig, out, "errors.png", drawn, {"d": len(log["d"]), "beta": len(log["beta"])})


def plot_yaw_rate(log, spec, out, drawn):
    bound = spec["rmax_deg"]
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(log["t"], [math.degrees(r) for r in log["r"]], color="tab:blue", lw=1, label="r")
    ax.plot(log["t"], [math.degrees(r) for r in log["r_ref"]], color="tab:red", lw=1,
            label="r_ref")
    for sign in (1, -1):
        ax.axhline(sign * bound, color="0.3", ls="--", lw=1,
                   label="+-r_max" if sign == 1 else None)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("yaw rate [deg/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title("yaw rate against its bound (%.1f deg/s)" % bound)
    save(fig, out, "yaw_rate.png", drawn,
         {"r": len(log["r"]), "r_ref": len(log["r_ref"]), "bound_deg": [bound, -bound]})


def plot_solver(log, spec, out, drawn):
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(log["t"], log["solve_ms"], color="tab:green", lw=1, label="solve time")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("solve time [ms]")
    ax.grid(True, alpha=0.3)
    series = {"solve_ms": len(log["solve_ms"])}
    if "iterations" in log:
        right = ax.twinx()
        right.plot(log["t"], log["iterations"], color="tab:purple", lw=0.8, alpha=0.7,
                   label="iterations")
        right.set_ylabel("iterations")
        series["iterations"] = len(log["iterations"])
    ax.set_title("solver")
    save(fig, out, "solver.png", drawn, series)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    log = read_log(sys.argv[1])
    with open(sys.argv[2]) as handle:
        spec = json.load(handle)
    out = sys.argv[3]
    drawn = {}
    plot_path(log, spec, out, drawn)
    plot_errors(log, spec, out, drawn)
    plot_yaw_rate(log, spec, out, drawn)
    plot_solver(log, spec, out, drawn)
    with open(os.path.join(out, "plot.json"), "w") as handle:
        json.dump({"rows": len(log["t"]), "figures": drawn}, handle, indent=1)


if __name__ == "__main__":
    main()
