"""Tables and the log-log plot of benchmarks/scaling/run.sh.

Usage: tables.py RESULTS.tsv RESULTS.md PLOT.png

A series is one case to one end time at several sizes. Its exponent is the least-squares
slope of log(time per step) against log(mean nodes), the mean of the nodes at the start and
at the end (damBreak's count nearly doubles on the way: the mean is nearer what the steps
saw than either end). The landslide's step is compared with the water's at the same node
count, interpolated (log-log) between the two damBreak runs of the same kind (the shortest
end time) whose node counts bracket it, or the two nearest beyond the ends: the default
linear solver changes with the size (ldlt, then mumps), so a power law fitted over all
sizes does not follow the water's times where the switch bends them.
"""

import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

tsvPath, mdPath, pngPath = sys.argv[1:4]
notes = []
rows = []
with open(tsvPath) as f:
    lines = [line for line in f]
for line in lines:
    if line.startswith("#"):
        notes.append(line[1:].strip())
rows = list(csv.DictReader([line for line in lines if not line.startswith("#")], delimiter="\t"))


def num(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError, TypeError):
        return None


def label(row):
    if row["case"] == "damBreak":
        return "a/" + row["level"]
    return row["level"] + " m"


def fit(points):
    """Slope and intercept of log y against log x (least squares), or None."""
    if len(points) < 2:
        return None
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx == 0:
        return None
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return slope, my - slope * mx


ok = [r for r in rows if r["status"] == "ok"]
for r in ok:
    r["meanNodes"] = 0.5 * (num(r, "nodesStart") + num(r, "nodesEnd"))
    steps = num(r, "steps")
    r["perStep"] = num(r, "wall") / steps
    # The process's user CPU per step: on a loaded machine it counts only the time the
    # solver ran, so it moves less with the load than the wall time does.
    r["userPerStep"] = num(r, "user") / steps
    parts = {k: num(r, k) for k in ("meshing", "assembly", "linearSolve", "analysis", "factorization", "solves")}
    r["parts"] = {k: (v / steps if v is not None else None) for k, v in parts.items()}
    r["rest"] = r["perStep"] - sum(r["parts"][k] for k in ("meshing", "assembly", "linearSolve"))

# A run repeated (run.sh -repeat N): the repetition with the shortest elapsed time, the
# whole process, stands for it.
shortest, repeats = {}, {}
for r in ok:
    key = (r["case"], r["level"], r["endTime"])
    repeats[key] = repeats.get(key, 0) + 1
    if key not in shortest or (num(r, "elapsed"), num(r, "wall")) < (
        num(shortest[key], "elapsed"),
        num(shortest[key], "wall"),
    ):
        shortest[key] = r
ok = [r for r in ok if shortest[(r["case"], r["level"], r["endTime"])] is r]
for r in ok:
    r["runs"] = repeats[(r["case"], r["level"], r["endTime"])]

series = {}
for r in ok:
    series.setdefault((r["case"], r["endTime"]), []).append(r)

out = []
out.append("# Scaling benchmark: results\n")
out.append("Written by `benchmarks/scaling/run.sh`; see README.md for the reading.\n")
for n in notes:
    out.append("- " + n)
out.append(
    "- times per step in ms: the solver's own summary (wall / steps; meshing, assembly, linear "
    "solve; the linear solve split into analysis (ordering, symbolic), numeric factorization "
    "and solves by the solver's clocks); `rest` = the other parts of the step (motion, "
    "function objects, volume audit, output); `elapsed` the whole process; peak RSS from "
    "/usr/bin/time -v, per node at the end"
)
if any(r["runs"] > 1 for r in ok):
    out.append("- each run repeated (`runs`): its row is the repetition with the shortest elapsed time")
out.append("")

header = (
    "| case | size | end [s] | runs | nodes start | nodes end | added | merged | steps (retries) | iter/step "
    "| fact/step | ms/step | user CPU ms/step | meshing | assembly | analysis | factorization | solves | rest "
    "| elapsed [s] | peak RSS [MiB] | RSS/node [KiB] |"
)
out.append(header)
out.append("|" + "---|" * 3 + "---:|" * (header.count("|") - 4))
kept = {id(r) for r in ok}


def ms(v):
    return "-" if v is None else f"{1000 * v:.2f}"


for r in rows:
    if r["status"] == "ok" and id(r) not in kept:
        continue
    if r["status"] != "ok":
        out.append(
            f"| {r['case']} | {label(r)} | {r['endTime']} | 1 | {r['nodesStart']} | - | - | - | "
            f"{r['steps']} | - | - | - | - | - | - | - | - | - | - | {r['elapsed']} | - | - | {r['status']}"
        )
        continue
    steps = int(r["steps"])
    rss = num(r, "maxRssKiB")
    p = r["parts"]
    linear = [p["analysis"], p["factorization"], p["solves"]]
    if any(v is None for v in linear):
        linear = ["(linear " + ms(p["linearSolve"]) + ")", "", ""]
    else:
        linear = [ms(v) for v in linear]
    out.append(
        f"| {r['case']} | {label(r)} | {r['endTime']} | {r['runs']} | {r['nodesStart']} | {r['nodesEnd']} | "
        f"{r['added']} | {r['merged']} | {steps} ({r['retries']}) | {r['iterPerStep']} | "
        f"{num(r, 'factorizations') / steps:.2f} | {ms(r['perStep'])} | {ms(r['userPerStep'])} | "
        f"{ms(p['meshing'])} | "
        f"{ms(p['assembly'])} | {linear[0]} | {linear[1]} | {linear[2]} | {ms(r['rest'])} | "
        f"{r['elapsed']} | {rss / 1024:.1f} | {rss / num(r, 'nodesEnd'):.2f} |"
    )

out.append("\n## Fitted exponents: time per step ~ (mean nodes)^p\n")
out.append("| series | sizes | p (step) | p (user CPU) | p (meshing) | p (assembly) | p (linear solve) | p (factorization) | p (per factorization) |")
out.append("|---|---|---:|---:|---:|---:|---:|---:|---:|")
fits = {}
for (case, end), rs in series.items():
    rs.sort(key=lambda r: r["meanNodes"])

    def exponent(get):
        points = [(r["meanNodes"], get(r)) for r in rs]
        if any(y is None or y <= 0 for _, y in points):
            return None
        return fit(points)

    f = exponent(lambda r: r["perStep"])
    if f is None:
        continue
    fits[(case, end)] = f
    cells = [f"{f[0]:.2f}"]
    g = exponent(lambda r: r["userPerStep"])
    cells.append("-" if g is None else f"{g[0]:.2f}")
    for key in ("meshing", "assembly", "linearSolve", "factorization"):
        g = exponent(lambda r, key=key: r["parts"][key])
        cells.append("-" if g is None else f"{g[0]:.2f}")
    g = exponent(lambda r: (num(r, "factorization") / num(r, "factorizations")) if num(r, "factorization") else None)
    cells.append("-" if g is None else f"{g[0]:.2f}")
    out.append(f"| {case} to {end} s | {', '.join(label(r) for r in rs)} | " + " | ".join(cells) + " |")
out.append("\nTarget (issue 13): p <= 1.3 for damBreak from a/16 to a/128.\n")

def interpolated(points, x):
    """y at x on the log-log line through the two points of `points` (sorted by x) that
    bracket x, or the two nearest beyond the ends."""
    k = 1
    while k < len(points) - 1 and points[k][0] < x:
        k += 1
    (x0, y0), (x1, y1) = points[k - 1], points[k]
    slope = math.log(y1 / y0) / math.log(x1 / x0)
    return y0 * (x / x0) ** slope


water = [k for k in series if k[0] == "damBreak" and len(series[k]) >= 2]
if water and "landslide" in {k[0] for k in series}:
    # The water of the shortest end time: its steps are of the same early kind.
    wk = min(water, key=lambda k: float(k[1]))
    points = [(r["meanNodes"], r["perStep"]) for r in series[wk]]
    out.append(f"## The landslide's step against water's at the same node count (damBreak to {wk[1]} s, interpolated)\n")
    out.append("| landslide spacing | mean nodes | landslide ms/step | water ms/step (interpolated) | ratio | iter/step | fact/step |")
    out.append("|---|---:|---:|---:|---:|---:|---:|")
    for r in [r for r in ok if r["case"] == "landslide"]:
        w = interpolated(points, r["meanNodes"])
        out.append(
            f"| {r['level']} m | {r['meanNodes']:.0f} | {ms(r['perStep'])} | {ms(w)} | "
            f"**{r['perStep'] / w:.2f}** | {r['iterPerStep']} | {num(r, 'factorizations') / int(r['steps']):.2f} |"
        )
    out.append("\nTarget (issue 13): ratio <= 3.\n")

with open(mdPath, "w") as f:
    f.write("\n".join(out) + "\n")

fig, ax = plt.subplots(figsize=(7, 5))
markers = {"damBreak": "o", "landslide": "s"}
for (case, end), rs in sorted(series.items()):
    xs = [r["meanNodes"] for r in rs]
    ys = [1000 * r["perStep"] for r in rs]
    f = fits.get((case, end))
    name = f"{case} to {end} s" + (f": p = {f[0]:.2f}" if f else "")
    line = ax.loglog(xs, ys, markers.get(case, "x"), label=name)[0]
    if f:
        grid = [min(xs), max(xs)]
        ax.loglog(grid, [1000 * math.exp(f[1]) * x ** f[0] for x in grid], "-", color=line.get_color(), lw=1)
if ok:
    x0 = min(r["meanNodes"] for r in ok)
    y0 = min(1000 * r["perStep"] for r in ok)
    x1 = max(r["meanNodes"] for r in ok)
    ax.loglog([x0, x1], [y0, y0 * (x1 / x0) ** 1.3], "k:", lw=1, label="nodes^1.3 (target)")
ax.set_xlabel("mean nodes in the run")
ax.set_ylabel("wall time per step [ms]")
ax.set_title("pfemFoamLikeSolver: time per step against nodes (2 shared cores)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(pngPath, dpi=110)
