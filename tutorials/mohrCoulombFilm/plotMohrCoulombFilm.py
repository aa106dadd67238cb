#!/usr/bin/python3
# Run with Debian's python3 (numpy, matplotlib): /usr/bin/python3 plotMohrCoulombFilm.py [case]
# The velocity profile across the layer at its middle (postProcessing/profile) at the end of
# the run against the analytic profile of a frictional (Mohr-Coulomb, c = 0) layer of the
# local depth (postProcessing/depth); writes mohrCoulombFilm.png and prints the largest
# difference in % of the analytic surface speed.
import math
import sys
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

case = sys.argv[1] if len(sys.argv) > 1 else "."
rho, g, theta, phi, mu = 1000.0, 9.81, 30.0, 20.0, 50.0  # constant/ of this tutorial

profile = np.loadtxt(f"{case}/postProcessing/profile/0/profile.dat")
depth = np.loadtxt(f"{case}/postProcessing/depth/0/elevation.dat")
with open(f"{case}/postProcessing/profile/0/profile.dat") as f:
    header = [l for l in f if l.startswith("#")][-1].split()[2:]
y = np.array([float(c.split(",")[1].rstrip(")")) for c in header])

t, u = profile[-1, 0], profile[-1, 1:]
h = depth[-1, 1]
drive = rho * g * (math.sin(math.radians(theta)) - math.cos(math.radians(theta)) * math.tan(math.radians(phi))) / mu
analytic = lambda s: drive * (h * s - s * s / 2)
surface = analytic(h)
inside = ~np.isnan(u) & (y <= h)
error = np.max(np.abs(u[inside] - analytic(y[inside]))) / surface
print(f"mohrCoulombFilm: t = {t:g} s, depth {h:.5g} m, surface speed {surface:.4g} m/s; "
      f"largest difference {100 * error:.2f}% of it")

fine = np.linspace(0, h, 200)
plt.figure(figsize=(5, 4))
plt.plot(analytic(fine), fine, "k-", label="analytic (depth %.4g m)" % h)
plt.plot(u[inside], y[inside], "o", color="tab:blue", label="pfemFoam, t = %g s" % t)
plt.xlabel("u along the slope [m/s]")
plt.ylabel("y across the layer [m]")
plt.title("Mohr-Coulomb film, phi = 20° on a 30° plane")
plt.legend(loc="upper left", fontsize=8)
plt.tight_layout()
plt.savefig(f"{case}/mohrCoulombFilm.png", dpi=120)
