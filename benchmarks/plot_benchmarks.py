#!/usr/bin/python3
"""Plots a cgrasp benchmark database (from ompl_benchmark_statistics) as PNG files.

Usage: /usr/bin/python3 benchmarks/plot_benchmarks.py results.db OUTDIR

Writes OUTDIR/success.png (success rate per planner), OUTDIR/time.png (planning time per
planner, log scale) and OUTDIR/cost.png (path cost after cgrasp's certified
simplification). Needs Debian's python3-matplotlib (use /usr/bin/python3).
"""
import os
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def planner_runs(db, column):
    rows = db.execute(
        f"SELECT p.name, r.{column} FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id"
    ).fetchall()
    out = {}
    for name, value in rows:
        out.setdefault(name.replace("geometric_", ""), []).append(value)
    return dict(sorted(out.items()))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    db = sqlite3.connect(sys.argv[1])
    outdir = sys.argv[2]
    os.makedirs(outdir, exist_ok=True)
    experiments = db.execute("SELECT COUNT(*) FROM experiments").fetchone()[0]

    solved = planner_runs(db, "solved")
    names = list(solved)
    rates = [100.0 * sum(v) / len(v) for v in solved.values()]
    fig, ax = plt.subplots(figsize=(max(4, 1.2 * len(names)), 3.5))
    ax.bar(names, rates, color="#4c72b0")
    ax.set_ylim(0, 105)
    ax.set_ylabel("success rate (%)")
    ax.set_title(f"Success over {experiments} experiments")
    for i, r in enumerate(rates):
        ax.text(i, r + 1, f"{r:.0f}", ha="center", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "success.png"), dpi=120)

    for column, label, filename in (
        ("time", "planning time (s)", "time.png"),
        ("simplified_path_cost", "simplified path cost (state-space metric)", "cost.png"),
    ):
        data = planner_runs(db, column)
        series = [[v for v in data[n] if v is not None] for n in names]
        fig, ax = plt.subplots(figsize=(max(4, 1.2 * len(names)), 3.5))
        ax.boxplot(series, labels=names, showfliers=True)
        if column == "time":
            ax.set_yscale("log")
        ax.set_ylabel(label)
        ax.set_title(f"{label} over {experiments} experiments")
        fig.tight_layout()
        fig.savefig(os.path.join(outdir, filename), dpi=120)
    print(f"wrote success.png, time.png and cost.png to {outdir}")


if __name__ == "__main__":
    main()
