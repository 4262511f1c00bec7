#!/usr/bin/env python3
"""Figures of `mpcg compare DIR`: the paper's Fig. 4a/5a (paths over the
waypoints), Fig. 4b/5b (MPC's commanded and actual yaw rate with the bounds)
and Fig. 6 (the baselines' actual yaw rate with the bounds).

Usage: compare_plots.py DIR   (DIR holds compare.json and one log.csv per scheme)
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

from log_csv import read_log  # noqa: E402  (beside this script)

COLOURS = {"mpc": "tab:red", "lcf": "tab:blue", "ilos": "tab:green", "los": "tab:purple"}


def plot_paths(directory, compare, logs):
    waypoints = compare["settings"]["waypoints"]
    fig, ax = plt.subplots(figsize=(8, 6))
    ax.plot([p[0] for p in waypoints], [p[1] for p in waypoints], "k--", lw=1, label="lines")
    ax.plot([p[0] for p in waypoints], [p[1] for p in waypoints], "o", color="tab:olive",
            label="waypoints")
    for name, log in logs.items():
        ax.plot(log["x"], log["y"], color=COLOURS.get(name), lw=1.2, label=name.upper() + "-PID")
    mpc = logs.get("mpc")
    if mpc and "fix" in mpc:
        rejected = [i for i, f in enumerate(mpc["fix"]) if f == 2]
        if rejected:
            ax.plot([mpc["fix_x"][i] for i in rejected], [mpc["fix_y"][i] for i in rejected], "x",
                    color="0.4", label="fixes rejected by the gate (MPC run)")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title("Paths over the lawnmower (%s)" % compare["scenario"])
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "paths.png"), dpi=120)
    plt.close(fig)


def bounds(ax, t, bound):
    for sign in (1, -1):
        ax.plot([t[0], t[-1]], [sign * bound] * 2, "r-.", lw=1)


def plot_mpc_yaw_rate(directory, compare, log):
    bound = compare["bound_deg"]
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(log["t"], [math.degrees(v) for v in log["r_ref"]], color="tab:blue", lw=1,
            label="r_ref (MPC)")
    ax.plot(log["t"], [math.degrees(v) for v in log["r"]], color="tab:red", lw=1, label="r (actual)")
    bounds(ax, log["t"], bound)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("yaw rate [deg/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("MPC-PID: reference and actual yaw rate, bounds +-%g deg/s" % bound)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "yaw_rate_mpc.png"), dpi=120)
    plt.close(fig)


def plot_baseline_yaw_rates(directory, compare, logs):
    bound = compare["bound_deg"]
    fig, ax = plt.subplots(figsize=(9, 4))
    t_all = []
    for name, log in logs.items():
        if name == "mpc":
            continue
        ax.plot(log["t"], [math.degrees(v) for v in log["r"]], color=COLOURS.get(name), lw=1,
                label=name.upper() + "-PID actual r")
        t_all = log["t"] if len(log["t"]) > len(t_all) else t_all
    if t_all:
        bounds(ax, t_all, bound)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("yaw rate [deg/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("Heading-PID schemes: actual yaw rate, bounds +-%g deg/s" % bound)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "yaw_rate_baselines.png"), dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    directory = sys.argv[1]
    with open(os.path.join(directory, "compare.json")) as handle:
        compare = json.load(handle)
    logs = {name: read_log(os.path.join(directory, compare["schemes"][name]["log"]))
            for name in compare["order"]}
    plot_paths(directory, compare, logs)
    if "mpc" in logs:
        plot_mpc_yaw_rate(directory, compare, logs["mpc"])
    plot_baseline_yaw_rates(directory, compare, logs)


if __name__ == "__main__":
    main()
