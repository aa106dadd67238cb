#!/usr/bin/python3
# Free-surface elevation at the left wall against time, its period from the zero
# crossings, and the linear theory omega^2 = g k tanh(k h), k = pi / L. Needs Debian's
# python3 (numpy, matplotlib): /usr/bin/python3 plotSloshing.py [CASE]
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

files = sorted(glob.glob(os.path.join(case, "postProcessing", "leftElevation", "*", "front.dat")))
data = np.vstack([np.loadtxt(f, ndmin=2) for f in files])
t, eta = data[:, 0], data[:, 1] - depth


def crossings(t, s):
    """Times where s changes sign, linearly interpolated."""
    out = []
    for i in range(1, len(s)):
        if s[i - 1] == 0 or s[i - 1] * s[i] < 0:
            out.append(t[i - 1] - s[i - 1] * (t[i] - t[i - 1]) / (s[i] - s[i - 1]))
    return np.array(out)


mean = 0.5 * (eta.max() + eta.min()) if len(eta) else 0.0
z = crossings(t, eta - np.mean(eta))
period = 2 * np.mean(np.diff(z)) if len(z) > 2 else float("nan")
error = (period - period_theory) / period_theory
print(f"sloshing period {period:.4f} s, linear theory {period_theory:.4f} s, "
      f"error {100 * error:+.2f}% ({len(z)} zero crossings)")

fig, ax = plt.subplots(figsize=(9, 4))
ax.plot(t, 1000 * eta, "-", lw=1.2, label="pfemFoam, left wall")
amplitude = 1000 * (eta[0] if len(eta) else 0)
tt = np.linspace(0, t[-1], 500)
ax.plot(tt, amplitude * np.cos(2 * math.pi * tt / period_theory), "k--", lw=1,
        label=f"linear theory, T = {period_theory:.4f} s")
ax.set_xlabel("t [s]")
ax.set_ylabel(r"$\eta$ at x = 0 [mm]")
ax.set_title(f"first-mode sloshing: T = {period:.4f} s ({100 * error:+.2f}% from theory)")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(case, "sloshing.png"), dpi=110)
print("wrote", os.path.join(case, "sloshing.png"))
