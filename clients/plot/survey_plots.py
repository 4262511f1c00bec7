#!/usr/bin/env python3
"""Figures of `mpcg compare --suite` (docs/survey.md): paths.png, every
scenario's path with each scheme's track, and mean_abs_d.png, the mean |d|
after settle and the worst turn overshoot per scenario and scheme.

Usage: survey_plots.py DIR   (DIR holds survey.json and the run directories)
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = 5


def read_columns(path, names):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [[float(row[n]) for row in rows] for n in names]


def draw_paths(out, survey):
    scenarios = survey["scenarios"]
    rows = math.ceil(len(scenarios) / COLUMNS)
    fig, axes = plt.subplots(rows, COLUMNS, figsize=(3.2 * COLUMNS, 2.6 * rows), squeeze=False)
    for ax in axes.flat[len(scenarios):]:
        ax.axis("off")
    for ax, scenario in zip(axes.flat, scenarios):
        directory = os.path.join(out, scenario["name"])
        x, y = read_columns(os.path.join(directory, "path.csv"), ["x", "y"])
        ax.plot(x, y, color="0.6", lw=2.5, label="path")
        for scheme in survey["schemes"]:
            track = os.path.join(directory, scheme, "track.csv")
            if os.path.exists(track):
                tx, ty = read_columns(track, ["x", "y"])
                ax.plot(tx, ty, lw=0.8, label=scheme)
        ax.set_title(scenario["name"], fontsize=8)
        ax.set_aspect("equal", adjustable="datalim")
        ax.tick_params(labelsize=6)
    axes.flat[0].legend(fontsize=6, loc="upper left")
    fig.suptitle("Survey paths (x, y in m)")
    fig.tight_layout(rect=(0, 0, 1, 0.98))  # room for the title
    fig.savefig(os.path.join(out, "paths.png"), dpi=90)
    plt.close(fig)


def metric(run, key):
    value = run.get("survey", {}).get(key)
    return math.nan if value is None else value


def draw_bars(out, survey):
    names = [s["name"] for s in survey["scenarios"]]
    schemes = survey["schemes"]
    width = 0.8 / len(schemes)
    fig, axes = plt.subplots(2, 1, figsize=(max(8.0, 0.4 * len(names)), 8))
    for ax, key, label in zip(
        axes,
        ["mean_abs_d_after_settle_m", "worst_turn_overshoot_m"],
        ["mean |d| after settle [m]", "worst turn overshoot [m]"],
    ):
        for j, scheme in enumerate(schemes):
            values = [metric(s["runs"][scheme], key) for s in survey["scenarios"]]
            ax.bar([i + j * width for i in range(len(names))], values, width, label=scheme)
        ax.set_ylabel(label)
        ax.set_yscale("log")
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(names))])
        ax.set_xticklabels(names, rotation=90, fontsize=6)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "mean_abs_d.png"), dpi=90)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    with open(os.path.join(out, "survey.json")) as f:
        survey = json.load(f)
    draw_paths(out, survey)
    draw_bars(out, survey)
    print(f"wrote {out}/paths.png and mean_abs_d.png")


if __name__ == "__main__":
    main()
