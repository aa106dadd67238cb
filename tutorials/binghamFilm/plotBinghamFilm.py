#!/usr/bin/python3
# Run with Debian's python3 (numpy, matplotlib): /usr/bin/python3 plotBinghamFilm.py [case]
# The velocity profile across the layer at its middle (postProcessing/profile) at the end of
# the run against the analytic plug flow for the local depth (postProcessing/depth);
# writes binghamFilm.png and prints the largest difference in % of the plug speed.
import sys
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

case = sys.argv[1] if len(sys.argv) > 1 else "."
rho, g_along, mu, yield_stress = 1000.0, 4.905, 50.0, 200.0  # constant/ of this tutorial

profile = np.loadtxt(f"{case}/postProcessing/profile/0/profile.dat")
depth = np.loadtxt(f"{case}/postProcessing/depth/0/elevation.dat")
with open(f"{case}/postProcessing/profile/0/profile.dat") as f:
    header = [l for l in f if l.startswith("#")][-1].split()[2:]
y = np.array([float(c.split(",")[1].rstrip(")")) for c in header])

t, u = profile[-1, 0], profile[-1, 1:]
h = depth[-1, 1]
hp = h - yield_stress / (rho * g_along)
plug = rho * g_along * hp * hp / (2 * mu)
fine = np.linspace(0, h, 200)
analytic = lambda s: np.where(s < hp, rho * g_along / mu * (hp * s - s * s / 2), plug)
inside = ~np.isnan(u) & (y <= h)
error = np.max(np.abs(u[inside] - analytic(y[inside]))) / plug
print(f"binghamFilm: t = {t:g} s, depth {h:.5g} m, plug depth {h - hp:.4g} m, "
      f"plug speed {plug:.4g} m/s; largest difference {100 * error:.2f}% of it")

plt.figure(figsize=(5, 4))
plt.plot(analytic(fine), fine, "k-", label="analytic (depth %.4g m)" % h)
plt.axhline(hp, color="grey", lw=0.8, ls=":", label="yield surface")
plt.plot(u[inside], y[inside], "o", color="tab:blue", label="pfemFoam, t = %g s" % t)
plt.xlabel("u along the slope [m/s]")
plt.ylabel("y across the layer [m]")
plt.title("Bingham film on a 30° plane, x = 0.5 m")
plt.legend(loc="upper left", fontsize=8)
plt.tight_layout()
plt.savefig(f"{case}/binghamFilm.png", dpi=120)
