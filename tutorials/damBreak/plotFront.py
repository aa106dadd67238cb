#!/usr/bin/python3
# Plots the surge front of the dam break against Martin & Moyce (1952) in their
# dimensionless form Z = x / a, T = t sqrt(2 g / a): the measured points, the simulated
# front as computed, and the simulated front delayed by the dT that compareFront found
# (the experiment's gate took time to open, so the simulation runs ahead by a nearly
# constant dT). The errors are compareFront's relative RMS errors of Z.
#
# Needs Debian's python3 (numpy, matplotlib); run compareFront first:
#   compareFront -case CASE -length 0.05715
#   /usr/bin/python3 plotFront.py [CASE [FUNCTION]]
# FUNCTION is the frontPosition function of system/controlDict (default: front). Reads
# CASE/postProcessing/FUNCTION/comparison.dat and CASE/postProcessing/FUNCTION/*/front.dat;
# writes CASE/front.png.
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def fail(message):
    print(f"plotFront.py: {message}", file=sys.stderr)
    sys.exit(1)


def gravity_magnitude(case):
    """|g| from constant/g (`value (gx gy);`), as compareFront reads it."""
    path = os.path.join(case, "constant", "g")
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        fail(f"cannot read {path}: {e}")
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"\bvalue\s*\(\s*([^)]*)\)\s*;", text)
    if not m:
        fail(f"no 'value (gx gy);' in {path}")
    return math.sqrt(sum(float(c) ** 2 for c in m.group(1).split()))


def read_comparison(path):
    """compareFront's table and the numbers its header states."""
    if not os.path.isfile(path):
        fail(f"no {path}: run 'compareFront -case CASE -length a' first")
    with open(path) as f:
        header = "".join(line for line in f if line.startswith("#"))
    numbers = {}
    patterns = {
        "a": r"a = ([0-9.eE+-]+) m",
        "Tmin": r"T in \[([0-9.eE+-]+),",
        "Tmax": r"T in \[[0-9.eE+-]+, ([0-9.eE+-]+)\]",
        "raw": r"raw ([0-9.eE+-]+|inf)",
        "delay": r"after delay dT = ([0-9.eE+-]+)",
        "delayed": r"after delay dT = [0-9.eE+-]+: ([0-9.eE+-]+|inf)",
    }
    for key, pattern in patterns.items():
        m = re.search(pattern, header)
        if not m:
            fail(f"{path}: the header does not state '{key}' (is it compareFront's output?)")
        numbers[key] = float(m.group(1))
    table = np.loadtxt(path, ndmin=2)
    if table.shape[1] != 4:
        fail(f"{path}: expected 4 columns (T Z_reference Z_simulated Z_simulated_delayed)")
    return table, numbers


def read_front(case, function, name="front.dat"):
    """Every postProcessing/FUNCTION/<startTime>/NAME merged in time order (a restarted
    run writes a folder of its own); -inf (no meshed particle) is dropped."""
    files = glob.glob(os.path.join(case, "postProcessing", function, "*", name))
    if not files:
        fail(f"no {os.path.join(case, 'postProcessing', function, '*', name)}")
    curve = {}
    for path in files:
        for t, x in np.loadtxt(path, ndmin=2):
            if np.isfinite(x):
                curve[t] = x
    times = np.array(sorted(curve))
    return times, np.array([curve[t] for t in times])


case = sys.argv[1] if len(sys.argv) > 1 else "."
function = sys.argv[2] if len(sys.argv) > 2 else "front"
if len(sys.argv) > 3:
    fail("usage: /usr/bin/python3 plotFront.py [CASE [FUNCTION]]")

table, c = read_comparison(os.path.join(case, "postProcessing", function, "comparison.dat"))
a = c["a"]
time_scale = math.sqrt(2 * gravity_magnitude(case) / a)
t, x = read_front(case, function)
T, Z = t * time_scale, x / a

fig, ax = plt.subplots(figsize=(8, 5.5))
ax.axvspan(c["Tmin"], c["Tmax"], color="0.93", zorder=0, label="T range scored")
ax.plot(table[:, 0], table[:, 1], "ko", ms=6, mfc="none", label="Martin & Moyce (1952)")
ax.plot(T, Z, "-", color="tab:blue", lw=1.3,
        label=f"pfemFoam, raw: error {100 * c['raw']:.2f}%")
ax.plot(T + c["delay"], Z, "-", color="tab:red", lw=1.8,
        label=f"pfemFoam, delayed by dT = {c['delay']:.3f}: error {100 * c['delayed']:.2f}%")
ax.plot(table[:, 0], table[:, 3], "x", color="tab:red", ms=6,
        label="delayed curve at the measured T")
ax.set_xlabel(r"$T = t\,\sqrt{2g/a}$")
ax.set_ylabel(r"$Z = x/a$")
ax.set_xlim(0, max(T.max() + c["delay"], table[:, 0].max()) * 1.03)
ax.set_ylim(bottom=1.0 - 0.05 * (max(Z.max(), table[:, 1].max()) - 1.0))
ax.set_title(f"dam break front, a = {a:g} m: raw {100 * c['raw']:.2f}%, "
             f"after dT = {c['delay']:.3f}: {100 * c['delayed']:.2f}% (relative RMS of Z)")
ax.title.set_fontsize(10)
ax.grid(True, lw=0.4, alpha=0.6)
ax.legend(loc="upper left", fontsize=9)
fig.tight_layout()
output = os.path.join(case, "front.png")
fig.savefig(output, dpi=110)
print(f"front error: raw {100 * c['raw']:.2f}%, after delay dT = {c['delay']:.3f}: "
      f"{100 * c['delayed']:.2f}%")
print("wrote", output)

# The residual column: the gauge at the back wall (h/2 from it, the `residual`
# surfaceElevation function of system/controlDict), as H / (2a) against T, in
# residualHeight.png.
if glob.glob(os.path.join(case, "postProcessing", "residual", "*", "elevation.dat")):
    t, height = read_front(case, "residual", "elevation.dat")
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t * time_scale, height / (2 * a), "-", color="tab:blue", lw=1.5,
            label="pfemFoam: water height at the back wall, H / 2a")
    ax.set_xlabel(r"$T = t\,\sqrt{2g/a}$")
    ax.set_ylabel(r"$H / 2a$")
    ax.set_ylim(0, 1.05)
    ax.grid(True, lw=0.4, alpha=0.6)
    ax.legend(loc="upper right", fontsize=9)
    ax.set_title(f"residual column at the back wall: H / 2a = {height[-1] / (2 * a):.3f} "
                 f"at T = {t[-1] * time_scale:.2f}")
    fig.tight_layout()
    output = os.path.join(case, "residualHeight.png")
    fig.savefig(output, dpi=110)
    print(f"residual column at the back wall: H / 2a = {height[-1] / (2 * a):.3f} "
          f"at T = {t[-1] * time_scale:.2f}")
    print("wrote", output)
