#!/usr/bin/python3
# First-mode sloshing: the horizontal position of the water's centroid against time, its
# period from the zero crossings, and the linear theory omega^2 = g k tanh(k h), k = pi/L.
# Also the free-surface elevation at the left wall for a look (it is disturbed by the
# particles at the no-slip wall and is not used for the period).
# Needs Debian's python3 (numpy, matplotlib): /usr/bin/python3 plotSloshing.py [CASE]
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

case = sys.argv[1] if len(sys.argv) > 1 else "."
g, L, depth = 9.81, 0.4, 0.2
k = math.pi / L
period_theory = 2 * math.pi / math.sqrt(g * k * math.tanh(k * depth))


def table(function, name):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", function, "*", name)))
    return np.vstack([np.loadtxt(f, ndmin=2) for f in files]) if files else None


centre = table("centre", "centreOfMass.dat")
t, x = centre[:, 0], centre[:, 1]
s = x - np.mean(x)
z = np.array([t[i - 1] - s[i - 1] * (t[i] - t[i - 1]) / (s[i] - s[i - 1])
              for i in range(1, len(s)) if s[i - 1] * s[i] < 0])
period = 2 * (z[-1] - z[0]) / (len(z) - 1) if len(z) > 2 else float("nan")
error = (period - period_theory) / period_theory
print(f"sloshing period {period:.4f} s (centroid, {len(z)} zero crossings), "
      f"linear theory {period_theory:.4f} s, error {100 * error:+.2f}%")

fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
a.plot(t, 1000 * s, "-", lw=1.2, label="pfemFoam: centroid x - mean")
amplitude = 1000 * s[0]
tt = np.linspace(0, t[-1], 500)
a.plot(tt, amplitude * np.cos(2 * math.pi * tt / period_theory), "k--", lw=1,
       label=f"linear theory, T = {period_theory:.4f} s")
a.set_ylabel("centroid x [mm]")
a.set_title(f"first-mode sloshing: T = {period:.4f} s ({100 * error:+.2f}% from theory)")
a.legend(loc="lower left")
elevation = table("leftElevation", "front.dat")
if elevation is not None:
    b.plot(elevation[:, 0], 1000 * (elevation[:, 1] - depth), lw=1, label="surface at the left wall")
    b.set_ylabel(r"$\eta$ at x = 0 [mm]")
    b.legend(loc="lower left")
b.set_xlabel("t [s]")
fig.tight_layout()
fig.savefig(os.path.join(case, "sloshing.png"), dpi=110)
print("wrote", os.path.join(case, "sloshing.png"))
