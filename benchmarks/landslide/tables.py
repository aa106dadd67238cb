#!/usr/bin/python3
# Called by run.sh: turns its results.tsv into results.md and landslide.png.
#   tables.py RESULTS.tsv OUTDIR COMMAND DATE MACHINE HOST_BEFORE HOST_AFTER COMMIT BIN
#             SECONDS SWEEP_END_TIME
# Columns of results.tsv: group label particles steps retries iterPerStep factorizations
# solverWall linearSolve assembly meshing elapsed userCPU status error1 error2.
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

(tsv, out, command, date, machine, host_before, host_after, commit, bindir, seconds,
 sweep_end) = sys.argv[1:12]

names = ("group label particles steps retries iters facts wall linear assembly meshing "
         "elapsed user status e1 e2").split()
rows = []
with open(tsv) as f:
    for line in f:
        fields = line.rstrip("\n").split("\t")
        rows.append(dict(zip(names, fields)))


def num(r, k):
    try:
        return float(r[k])
    except (ValueError, KeyError):
        return float("nan")


def group(g):
    return [r for r in rows if r["group"] == g]


def per_step(r, k):
    return num(r, k) / num(r, "steps") if num(r, "steps") > 0 else float("nan")


def steps(r):
    if r["status"] != "ok":
        return f"{r['steps']} ({r['status']})"
    return f"{r['steps']} ({r['retries']})"


def f(x, spec):
    return "—" if x != x else format(x, spec)


lines = []
w = lines.append
w("# Landslide benchmark: results")
w("")
w(f"Written by `{command}` on {date}; see README.md for what the columns mean.")
w("")
w(f"- machine: {machine} (shared with other engineers: wall times move by 20-50% with the load;")
w("  `user CPU` is the solver process's user time from /usr/bin/time, less sensitive to it)")
w(f"- host speed: a fixed awk loop (1e7 additions) took {host_before} s before the runs and"
  f" {host_after} s after (0.16-0.17 s on a quiet host)")
w(f"- source: commit {commit}; applications: {bindir}; all runs together {seconds} s")
w("- `wall` is the solver's own summary (its steps, without start-up), `elapsed` and"
  " `user CPU` the whole process; `s/step` = wall / steps; `fact/step` = matrix"
  " factorizations per step; steps (retries)")
w("")

film, water = group("film"), group("water")
w("## mohrCoulombFilm (t = 0.5 s): error against the analytic profile")
w("")
w("| spacing | particles | steps (retries) | iter/step | fact/step | wall [s] | elapsed [s] |"
  " user CPU [s] | s/step | linear solve [s] | assembly [s] | largest difference [% of U_s] |")
w("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for r in film:
    w(f"| {r['label']} | {r['particles']} | {steps(r)} | {r['iters']} | {f(per_step(r, 'facts'), '.2f')} |"
      f" {r['wall']} | {r['elapsed']} | {r['user']} | {f(per_step(r, 'wall'), '.4f')} |"
      f" {r['linear']} | {r['assembly']} | {r['e1']} |")
w("")
w("## The water step at the same particle count: the film as a Newtonian of the same mu")
w("")
w("| spacing | particles | water steps (retries) | water iter/step | water fact/step | water s/step |"
  " film s/step | **ratio film/water per step** | ratio of user CPU per step | fact/step ratio |"
  " linear solve per step film / water [ms] | assembly per step film / water [ms] |")
w("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
ratios = {}
for r in water:
    m = [x for x in film if x["label"] == r["label"]]
    if not m:
        continue
    m = m[0]
    ratio = per_step(m, "wall") / per_step(r, "wall")
    cpu_ratio = per_step(m, "user") / per_step(r, "user")
    ratios[r["label"]] = ratio
    w(f"| {r['label']} | {r['particles']} | {steps(r)} | {r['iters']} | {f(per_step(r, 'facts'), '.2f')} |"
      f" {f(per_step(r, 'wall'), '.4f')} | {f(per_step(m, 'wall'), '.4f')} | **{f(ratio, '.2f')}** |"
      f" {f(cpu_ratio, '.2f')} | {f(per_step(m, 'facts') / per_step(r, 'facts'), '.2f')} |"
      f" {f(1e3 * per_step(m, 'linear'), '.1f')} / {f(1e3 * per_step(r, 'linear'), '.1f')} |"
      f" {f(1e3 * per_step(m, 'assembly'), '.1f')} / {f(1e3 * per_step(r, 'assembly'), '.1f')} |")
w("")

picard = group("waterPicard")
if picard:
    w("The same water with `refactorize everyIteration` (one factorization per iteration, as a"
      " nonlinear law forces, `PfemStepSolver.cpp`):")
    w("")
    w("| spacing | steps (retries) | iter/step | fact/step | s/step | film s/step | ratio film / this |"
      " linear solve per step [ms] | assembly per step [ms] |")
    w("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in picard:
        m = [x for x in film if x["label"] == r["label"]]
        if not m:
            continue
        m = m[0]
        w(f"| {r['label']} | {steps(r)} | {r['iters']} | {f(per_step(r, 'facts'), '.2f')} |"
          f" {f(per_step(r, 'wall'), '.4f')} | {f(per_step(m, 'wall'), '.4f')} |"
          f" {f(per_step(m, 'wall') / per_step(r, 'wall'), '.2f')} |"
          f" {f(1e3 * per_step(r, 'linear'), '.1f')} | {f(1e3 * per_step(r, 'assembly'), '.1f')} |")
    w("")

w("## inclinedPlaneSlip (t = 0.5 s, n = 100): noSlip and slip runs, slip-law check")
w("")
w("| run | spacing | particles | steps (retries) | iter/step | fact/step | wall [s] | user CPU [s] |"
  " s/step | slip law u_b vs beta (tau_nt - tau0): mean of the writes (worst write) |")
w("|---|---|---:|---:|---:|---:|---:|---:|---:|---|")
for r in [x for x in rows if x["group"] in ("noSlip", "slip")]:
    check = "—" if r["e1"] == "-" else f"{r['e1']}% ({r['e2']}%)"
    w(f"| {r['group']} | {r['label']} | {r['particles']} | {steps(r)} | {r['iters']} |"
      f" {f(per_step(r, 'facts'), '.2f')} | {r['wall']} | {r['user']} | {f(per_step(r, 'wall'), '.4f')} | {check} |")
w("")

w(f"## Iterations per step against n (film h/10 to t = {sweep_end} s; slip run H/10 to t = 0.5 s)")
w("")
w("| case | n [s] | particles | steps (retries) | iter/step | fact/step | wall [s] | user CPU [s] | s/step |")
w("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for g, name in (("nFilm", "mohrCoulombFilm h/10"), ("nSlip", "inclinedPlaneSlip slip H/10")):
    for r in group(g):
        w(f"| {name} | {r['label']} | {r['particles']} | {steps(r)} | {r['iters']} |"
          f" {f(per_step(r, 'facts'), '.2f')} | {r['wall']} | {r['user']} | {f(per_step(r, 'wall'), '.4f')} |")
w("")
w(f"## Iterations per step against andersonDepth (film h/10, n = 1e3, to t = {sweep_end} s)")
w("")
w("| andersonDepth | steps (retries) | iter/step | fact/step | wall [s] | user CPU [s] | s/step |")
w("|---:|---:|---:|---:|---:|---:|---:|")
for r in group("depth"):
    label = "0 (`solver fixedPoint`)" if r["label"] == "0" else r["label"]
    w(f"| {label} | {steps(r)} | {r['iters']} | {f(per_step(r, 'facts'), '.2f')} | {r['wall']} | {r['user']} |"
      f" {f(per_step(r, 'wall'), '.4f')} |")
w("")

w("## Aims")
w("")
for g, name in (("nFilm", "mohrCoulombFilm h/10"), ("nSlip", "inclinedPlaneSlip slip H/10")):
    for r in group(g):
        if abs(num(r, "label") - 1e3) < 1:
            it = num(r, "iters")
            w(f"- {name}, n = 1e3: {f(it, '.2f')} iterations per step (aim <= 10):"
              f" {'met' if it <= 10 else '**not met**'}")
for label, ratio in ratios.items():
    w(f"- film {label}: a step costs {ratio:.2f}x the water step (aim <= 3x):"
      f" {'met' if ratio <= 3 else '**not met**'}")
w("")
w("![error against wall time, iterations against n and andersonDepth](landslide.png)")
with open(f"{out}/results.md", "w") as fh:
    fh.write("\n".join(lines) + "\n")

fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
x = [num(r, "wall") for r in film]
y = [num(r, "e1") for r in film]
ax[0].loglog(x, y, "o-", label="mohrCoulombFilm: largest difference")
for r, a, b in zip(film, x, y):
    ax[0].annotate(r["label"], (a, b), textcoords="offset points", xytext=(5, 5))
slip = group("slip")
x = [num(r, "wall") for r in slip]
y = [num(r, "e2") for r in slip]
ax[0].loglog(x, y, "s--", label="inclinedPlaneSlip: slip law, worst write")
for r, a, b in zip(slip, x, y):
    ax[0].annotate(r["label"], (a, b), textcoords="offset points", xytext=(5, -12))
ax[0].set_xlabel("solver wall time [s] (shared machine)")
ax[0].set_ylabel("error [%]")
ax[0].set_title("error against wall time")
ax[0].grid(True, which="both", lw=0.4, alpha=0.6)
ax[0].legend(fontsize=8)
for g, name, mk in (("nFilm", "film h/10", "o-"), ("nSlip", "slip H/10", "s--")):
    rr = [r for r in group(g) if r["status"] == "ok"]
    ax[1].semilogx([num(r, "label") for r in rr], [num(r, "iters") for r in rr], mk, label=name)
ax[1].axhline(10, color="0.4", ls=":", lw=0.8, label="aim at n = 1e3")
ax[1].set_xlabel("n [s]")
ax[1].set_ylabel("nonlinear iterations per step")
ax[1].set_title("iterations against n (andersonDepth 3)")
ax[1].set_ylim(bottom=0)
ax[1].grid(True, which="both", lw=0.4, alpha=0.6)
ax[1].legend(fontsize=8)
rr = [r for r in group("depth") if r["status"] == "ok"]
ax[2].plot([num(r, "label") for r in rr], [num(r, "iters") for r in rr], "o-", label="iterations per step")
ax[2].plot([num(r, "label") for r in rr], [per_step(r, "facts") for r in rr], "^:", label="factorizations per step")
ax[2].set_xlabel("andersonDepth (0: solver fixedPoint)")
ax[2].set_title("film h/10, n = 1e3")
ax[2].set_ylim(bottom=0)
ax[2].grid(True, lw=0.4, alpha=0.6)
ax[2].legend(fontsize=8)
fig.tight_layout()
fig.savefig(f"{out}/landslide.png", dpi=100)
