#!/usr/bin/python3
# First-mode sloshing: the horizontal position of the water's centroid against time, its
# period from a least-squares fit of a damped oscillation (as the test takes it, see
# tests/support/DampedOscillation.hpp; the zero crossings are printed beside it), and the
# linear theory omega^2 = g k tanh(k h), k = pi/L.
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


def fit_damped_oscillation(t, x, omega_guess):
    """(omega, decay, mean, a, b) of x = mean + exp(-decay t) (a cos omega t + b sin omega t):
    linear least squares for (mean, a, b) on a grid of (omega, decay), refined three times."""
    def residual(omega, decay):
        envelope = np.exp(-decay * t)
        basis = np.column_stack([np.ones_like(t), envelope * np.cos(omega * t),
                                 envelope * np.sin(omega * t)])
        coefficients = np.linalg.lstsq(basis, x, rcond=None)[0]
        return np.sum((x - basis @ coefficients) ** 2), coefficients

    omega_step, decay_step = omega_guess / 400, omega_guess / 80
    grid = [(0.5 * omega_guess + i * omega_step, j * decay_step)
            for i in range(401) for j in range(41)]
    best = min(grid, key=lambda p: residual(*p)[0])
    for _ in range(3):
        omega_step, decay_step = omega_step / 10, decay_step / 10
        grid = [(best[0] + i * omega_step, max(0.0, best[1] + j * decay_step))
                for i in range(-10, 11) for j in range(-10, 11)]
        best = min(grid, key=lambda p: residual(*p)[0])
    return best[0], best[1], residual(*best)[1]


centre = table("centre", "centreOfMass.dat")
t, x = centre[:, 0], centre[:, 1]
omega, decay, (mean, a_cos, b_sin) = fit_damped_oscillation(t, x, 2 * math.pi / period_theory)
period = 2 * math.pi / omega
s = x - mean
z = np.array([t[i - 1] - s[i - 1] * (t[i] - t[i - 1]) / (s[i] - s[i - 1])
              for i in range(1, len(s)) if s[i - 1] * s[i] < 0])
period_crossings = 2 * (z[-1] - z[0]) / (len(z) - 1) if len(z) > 2 else float("nan")
error = (period - period_theory) / period_theory
print(f"sloshing period {period:.4f} s (fit of a damped oscillation to the centroid, decay "
      f"{decay:.3f}/s; {len(z)} zero crossings give {period_crossings:.4f} s), "
      f"linear theory {period_theory:.4f} s, error {100 * error:+.2f}%")

fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
a.plot(t, 1000 * s, "-", lw=1.2, label="pfemFoam: centroid x - mean")
a.plot(t, 1000 * np.exp(-decay * t) * (a_cos * np.cos(omega * t) + b_sin * np.sin(omega * t)),
       ":", lw=1.2, label=f"fitted damped oscillation, T = {period:.4f} s")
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
