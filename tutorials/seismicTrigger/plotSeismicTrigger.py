#!/usr/bin/python3
# Run with Debian's python3 (numpy, matplotlib): /usr/bin/python3 plotSeismicTrigger.py [case]
# The displacement along the slope of the surface of the layer at its middle (the top point
# of postProcessing/profile, integrated over the steps) without shaking (rest/) and with it
# (the case itself), against Newmark's sliding block for the same record and yield
# acceleration; writes seismicTrigger.png and prints the numbers of README.md.
import math
import sys
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

case = sys.argv[1] if len(sys.argv) > 1 else "."
# constant/ of this tutorial
theta, phi = math.radians(20), math.radians(30)
rho, c, G, depth, g = 2000.0, 300.0, 1e5, 0.1, 9.81
A, f, t0, duration = 0.5 * g, 2.0, 0.5, 1.0  # the record's uphill amplitude

k = math.cos(theta) + math.sin(theta) * math.tan(phi)
a_y = (c / (rho * depth) + g * (math.cos(theta) * math.tan(phi) - math.sin(theta))) / k
settlement = rho * g * math.sin(theta) * depth**2 / (2 * G)


def uphill(t):
    """The ground's acceleration uphill (horizontal) [m/s^2]."""
    on = (t >= t0) & (t <= t0 + duration)
    return np.where(on, A * np.sin(2 * math.pi * f * (t - t0)), 0.0)


def displacement(folder):
    data = np.loadtxt(f"{folder}/postProcessing/profile/0/profile.dat", ndmin=2)
    t, u = data[:, 0], np.nan_to_num(data[:, -1])
    dt = np.diff(np.concatenate([[0.0], t]))
    return t, np.cumsum(u * dt)


def newmark(t_end, dt=1e-4):
    """Newmark's rigid block on the slope: s'' = k (a - a_y) while it slides downhill."""
    ts = np.arange(0.0, t_end + dt, dt)
    s, v, out = 0.0, 0.0, []
    for t in ts:
        acc = k * (uphill(np.array(t)) - a_y)
        if v > 0 or acc > 0:
            v = max(v + acc * dt, 0.0)
            s += v * dt
        out.append(s)
    return ts, np.array(out)


t_rest, x_rest = displacement(f"{case}/rest")
t_shake, x_shake = displacement(case)
t_block, s_block = newmark(t_shake[-1])
onset_block = t0 + math.asin(a_y / A) / (2 * math.pi * f)
# The simulated onset: the first time the shaken surface has moved 1 mm beyond the slope at
# rest (three times its elastic settlement).
beyond = np.interp(t_shake, t_rest, x_rest)
moving = np.nonzero(x_shake - beyond > 1e-3)[0]
onset = t_shake[moving[0]] if moving.size else float("nan")
sliding = np.nonzero(s_block > 1e-3)[0]
onset_block_1mm = t_block[sliding[0]] if sliding.size else float("nan")
before = t_rest <= t0
print(f"seismicTrigger: yield acceleration a_y = {a_y:.3g} m/s^2 = {a_y / g:.3g} g, "
      f"record {A / g:.2g} g at {f:g} Hz from t = {t0:g} s")
print(f"  at rest: {1e3 * x_rest[before][-1]:.3f} mm at t = {t0:g} s, "
      f"{1e3 * x_rest[-1]:.3f} mm at t = {t_rest[-1]:g} s "
      f"(elastic settlement rho g sin(theta) h^2 / 2G = {1e3 * settlement:.3f} mm)")
print(f"  shaken:  {1e3 * x_shake[-1]:.1f} mm at t = {t_shake[-1]:g} s; "
      f"Newmark's block {1e3 * s_block[-1]:.1f} mm")
print(f"  onset:   {onset:.3f} s (1 mm beyond rest); Newmark's block starts at "
      f"{onset_block:.3f} s (the record reaches a_y) and has slid 1 mm at {onset_block_1mm:.3f} s")

fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 5.5), sharex=True,
                                  gridspec_kw={"height_ratios": [1, 2]})
fine = np.linspace(0, t_shake[-1], 2000)
top.plot(fine, uphill(fine) / g, "k-", lw=1, label="ground acceleration uphill")
top.axhline(a_y / g, color="tab:red", ls="--", lw=1, label="yield acceleration a_y")
top.set_ylabel("a / g")
top.legend(loc="lower left", fontsize=8)
bottom.plot(t_rest, 1e3 * x_rest, "-", color="tab:blue", label="pfemFoam, no shaking")
bottom.plot(t_shake, 1e3 * x_shake, "-", color="tab:orange", label="pfemFoam, shaken")
bottom.plot(t_block, 1e3 * s_block, "k:", label="Newmark's sliding block")
bottom.axvline(onset_block, color="grey", lw=0.8, ls=":")
bottom.set_xlabel("t [s]")
bottom.set_ylabel("displacement along the slope [mm]")
bottom.legend(loc="upper left", fontsize=8)
top.set_title("Slope at 20°, phi = 30°: surface at the middle of the layer")
fig.tight_layout()
fig.savefig(f"{case}/seismicTrigger.png", dpi=120)
