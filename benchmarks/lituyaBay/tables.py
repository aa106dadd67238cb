#!/usr/bin/python3
# benchmarks/lituyaBay/tables.py RESULTS.tsv RESULTS.md PLOT.png (run by run.sh): the table
# of the runs and each reported quantity against the solver's wall time, with Fritz, Hager
# & Minor's (2001) values beside them.
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

tsv, md, png = sys.argv[1:4]
with open(tsv) as f:
    rows = list(csv.DictReader(f, delimiter="\t"))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


lines = [
    "| spacing [m] | particles | steps (retries) | iterations per step | remeshes | left the domain "
    "| wave at 600 m [m] (t [s]) | wave at 885 m [m] (t [s]) | water run-up [m] (t [s]) "
    "| landslide on the headland [m] | largest drift water / landslide "
    "| solver wall [s] (linear solve, assembly, meshing) |",
    "|---|---|---|---|---|---|---|---|---|---|---|---|",
]
for r in rows:
    if r["status"] != "ok":
        lines.append(f"| {r['spacing']} | {r['particles']} | {r['steps']} steps taken | | | | | | | "
                     f"| | {r['status']} after {r['elapsed']} s |")
        continue
    lines.append(
        f"| {r['spacing']} | {r['particles']} | {r['steps']} ({r['retries']}) | {r['iterPerStep']} "
        f"| {r['remeshes']} | {r['leftDomain']} | {r['eta600']} ({r['t600']}) "
        f"| {r['eta885']} ({r['t885']}) | {r['runup']} ({r['tRunup']}) | {r['slideTop']} "
        f"| {r['driftWater']} / {r['driftSlide']} "
        f"| {r['solverWall']} ({r['linearSolve']}, {r['assembly']}, {r['meshing']}) |")
lines.append("")
lines.append("Fritz, Hager & Minor (2001): more than 200 m at 600 m after 11 s; 152 m at 885 m after "
             "16 s; water run-up 526 m after about 35 s (trimline 524 m).")
with open(md, "w") as f:
    f.write("\n".join(lines) + "\n")

ok = [r for r in rows if r["status"] == "ok"]
quantities = [("eta885", "wave at 885 m [m]", 152), ("eta600", "wave at 600 m [m]", 200),
              ("runup", "water run-up [m]", 526), ("slideTop", "landslide on the headland [m]", None)]
fig, axes = plt.subplots(1, len(quantities), figsize=(4 * len(quantities), 3.6))
for ax, (key, label, reference) in zip(axes, quantities):
    points = [(number(r["solverWall"]), number(r[key]), r["spacing"]) for r in ok]
    points = [p for p in points if p[0] is not None and p[1] is not None]
    if points:
        ax.plot([p[0] for p in points], [p[1] for p in points], "o-")
        for x, y, s in points:
            ax.annotate(f"{s} m", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=8)
    else:  # the slide stops on the bed at every spacing: say so instead of an empty frame
        ax.text(0.5, 0.5, "never reached the headland\nat " +
                ", ".join(r["spacing"] + " m" for r in ok), ha="center", va="center",
                transform=ax.transAxes, fontsize=9)
    if reference is not None:
        ax.axhline(reference, color="grey", ls=":", label=f"Fritz et al. {reference} m")
        ax.legend(fontsize=7)
    if points:
        ax.set_xscale("log")
    ax.set_xlabel("solver wall time [s]")
    ax.set_ylabel(label)
plt.tight_layout()
plt.savefig(png, dpi=100)
