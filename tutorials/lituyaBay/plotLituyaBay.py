#!/usr/bin/python3
# Run with Debian's python3 (numpy, matplotlib, vtk): /usr/bin/python3 plotLituyaBay.py [case]
# Reads the case's postProcessing/ tables and time folders, prints the numbers the README
# compares with Fritz, Hager & Minor (2001) and writes
#   lituyaBayHistories.png  the gauges at 600 m and 885 m, the water's and the slide's run-up
#                           on the headland, the slide's speed, over time
#   lituyaBaySnapshots.png  the particles coloured by material at impact, with the cavity,
#                           with the wave at the headland and at the run-up maximum
# y = 0 is the still water level and x = 0 the impact shoreline (system/blockPfemMeshDict).
import math
import os
import re
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.colors import ListedColormap
import vtk
from vtk.util.numpy_support import vtk_to_numpy

case = sys.argv[1] if len(sys.argv) > 1 else "."
headland_shore = 1342.0  # x of the headland's shoreline [m]
ramp_normal = np.array([1.0, 1.0]) / math.sqrt(2.0)  # out of the 45 degree ramp y = -x
ramp_down = np.array([1.0, -1.0]) / math.sqrt(2.0)  # down the ramp


def table(function, name):
    folder = os.path.join(case, "postProcessing", function)
    start = sorted(os.listdir(folder), key=float)[0]
    return np.loadtxt(os.path.join(folder, start, name), ndmin=2)


def time_folders():
    names = [d for d in os.listdir(case) if re.fullmatch(r"\d+(\.\d*)?", d)
             and os.path.isfile(os.path.join(case, d, "pfem.vtu"))]
    return sorted(names, key=float)


def read_state(name):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(case, name, "pfem.vtu"))
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    state = {k: vtk_to_numpy(data.GetArray(k)) for k in ("material", "isolated", "U")}
    state["x"] = vtk_to_numpy(grid.GetPoints().GetData())[:, :2]
    # GetCell returns one cell object it reuses: take the ids out at once.
    cells = []
    for c in range(grid.GetNumberOfCells()):
        cell = grid.GetCell(c)
        cells.append([cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())])
    state["triangles"] = np.array([c for c in cells if len(c) == 3], dtype=int).reshape(-1, 3)
    state["walls"] = np.array([c for c in cells if len(c) == 2], dtype=int).reshape(-1, 2)
    return state


def at(history, t):
    """The row of a table nearest to time t."""
    return history[np.argmin(np.abs(history[:, 0] - t))]


gauges = table("gauges", "elevation.dat")  # time, eta(600), eta(885), eta(1342)
runup = table("runup", "runup.dat")  # time, elevation, maximum, time of maximum
slide_runup = table("slideRunup", "runup.dat")
centre = table("slideCentre", "centreOfMass.dat")  # time, x, y
volume = table("volume", "volume.dat")
finite = lambda v: np.where(np.isfinite(v), v, np.nan)

# --- The impact: the slide's speed (its centre of mass) and its thickness normal to the ramp.
folders = time_folders()
# The speed history over 0.25 s windows: the centroid of the meshed area jumps a little at
# each remesh (elements appear and go at the slide's edges), which a one-step difference
# turns into spikes of tens of m/s.
window = 0.25
speed_t = np.arange(centre[0, 0] + window / 2, centre[-1, 0] - window / 2, window / 2)
ends = [np.array([np.interp(t, centre[:, 0], centre[:, k]) for k in (1, 2)])
        for t in (speed_t - window / 2, speed_t + window / 2)]
speed = np.linalg.norm(ends[1] - ends[0], axis=0) / window
entry = [n for n in folders if 0 < float(n) <= 1.0]
impact_name = entry[0] if entry else folders[0]
s = read_state(impact_name)
slide = (s["material"] == 1) & (s["isolated"] == 0)
depth_normal = s["x"][slide] @ ramp_normal  # distance from the ramp's line
along = s["x"][slide] @ ramp_down
still_up = s["x"][slide][:, 1] > 0  # the part of the slide still above the water
# The mean speed since t = 0: the centroid of the meshed area jumps a little at each remesh
# (elements appear and go at the slide's edges), so a difference over one step is noisy.
t_impact = float(impact_name)
mean_speed = (np.linalg.norm(np.array([np.interp(t_impact, centre[:, 0], centre[:, k])
                                       for k in (1, 2)]) - centre[0, 1:])
              / (t_impact - centre[0, 0]))
print(f"impact (t = {t_impact:g} s): the slide's centre of mass moved at "
      f"{mean_speed:.1f} m/s on average since t = {centre[0, 0]:g} s (t = 0: the imposed 110 m/s), "
      f"the slide is {depth_normal.max():.0f} m thick normal to the ramp and "
      f"{along.max() - along.min():.0f} m long along it; "
      f"{still_up.mean() * 100:.0f}% of its particles are still above the water")

# --- The wave at the gauges (amplitude = elevation: y = 0 is the still water level).
for k, gx, fritz in ((1, 600, "Fritz: more than 200 m after 11 s"),
                     (2, 885, "Fritz: 152 m after 16 s")):
    eta = finite(gauges[:, k])
    i = np.nanargmax(eta)
    print(f"gauge x = {gx} m: highest {eta[i]:.0f} m at t = {gauges[i, 0]:.1f} s ({fritz})")

# Where and when the wave is highest: the top of the water's meshed particles over the
# reservoir (0 < x < headland shoreline), over the time folders.
highest = (-np.inf, 0.0, 0.0)
for name in folders:
    st = read_state(name)
    water = (st["material"] == 0) & (st["isolated"] == 0)
    over = water & (st["x"][:, 0] > 0) & (st["x"][:, 0] < headland_shore)
    if over.any():
        k = np.argmax(np.where(over, st["x"][:, 1], -np.inf))
        if st["x"][k, 1] > highest[0]:
            highest = (st["x"][k, 1], st["x"][k, 0], float(name))
print(f"highest water over the reservoir (meshed particles, time folders): {highest[0]:.0f} m "
      f"at x = {highest[1]:.0f} m, t = {highest[2]:g} s")

# --- Run-up on the headland.
for label, r, ref in (("water run-up", runup, "Fritz's model 526 m after about 35 s; trimline 524 m"),
                      ("landslide's highest point", slide_runup,
                       "the paper's PFEM: 160 m for what it calls the landslide run-up")):
    if np.isfinite(r[-1, 2]):
        print(f"{label} on the headland: {r[-1, 2]:.0f} m at t = {r[-1, 3]:.1f} s ({ref})")
    else:
        print(f"{label} on the headland: none reached it ({ref})")

# --- Volume per material.
with open(os.path.join(case, "postProcessing", "volume",
                       sorted(os.listdir(os.path.join(case, "postProcessing", "volume")),
                              key=float)[0], "volume.dat")) as f:
    header = [l for l in f if l.startswith("#")][-1].split()[1:]
for m in ("water", "landslide"):
    drift = [i for i, h in enumerate(header) if h.startswith("drift") and m in h]
    if drift:
        d = volume[:, drift[0]]
        print(f"volume drift of {m}: {100 * d[-1]:+.2f}% at the end, "
              f"largest {100 * d[np.argmax(np.abs(d))]:+.2f}%")

# --- Histories.
fig, (top, middle, bottom) = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
top.plot(gauges[:, 0], finite(gauges[:, 1]), label="gauge x = 600 m")
top.plot(gauges[:, 0], finite(gauges[:, 2]), label="gauge x = 885 m")
top.plot([11], [200], "v", color="tab:blue", label="Fritz: > 200 m at 600 m, 11 s")
top.plot([16], [152], "s", color="tab:orange", label="Fritz: 152 m at 885 m, 16 s")
top.set_ylabel("water surface [m]")
top.legend(fontsize=7)
top.set_title("Lituya Bay, Gilbert Inlet section (2D, full scale)")
middle.plot(runup[:, 0], finite(runup[:, 1]), color="tab:blue", label="water on the headland")
middle.plot(slide_runup[:, 0], finite(slide_runup[:, 1]), color="sienna",
            label="landslide on the headland")
middle.plot([35], [526], "o", color="tab:blue", label="Fritz's model: 526 m at 35 s")
middle.axhline(524, color="grey", lw=0.8, ls=":", label="trimline 524 m")
middle.set_ylabel("run-up [m]")
middle.legend(fontsize=7)
bottom.plot(speed_t, speed, color="sienna")
bottom.axhline(110, color="grey", lw=0.8, ls=":", label="110 m/s (imposed at t = 0)")
bottom.set_ylabel("slide centre speed [m/s]")
bottom.set_xlabel("t [s]")
bottom.legend(fontsize=7)
plt.tight_layout()
plt.savefig(os.path.join(case, "lituyaBayHistories.png"), dpi=110)

# --- Snapshots: impact, the cavity, the wave at the headland, the run-up maximum.
def nearest_folder(t):
    return min(folders, key=lambda n: abs(float(n) - t))

# The wave at the headland: the first time the water at its shoreline (x = 1342 m) stands
# 50 m above the still water (the run-up is no clock: spray lands on the headland earlier).
shore = finite(gauges[:, 3])
wave_at_headland = gauges[np.argmax(shore > 50), 0] if np.any(shore > 50) else runup[-1, 3]
instants = [("impact", nearest_folder(1.0)), ("cavity", nearest_folder(4.0)),
            ("wave at the headland", nearest_folder(wave_at_headland)),
            ("run-up maximum", nearest_folder(runup[-1, 3]))]
colours = ListedColormap(["#3a7dc9", "#a0522d"])  # water, landslide
fig, axes = plt.subplots(4, 1, figsize=(9, 12))
for ax, (label, name) in zip(axes, instants):
    st = read_state(name)
    x, tri = st["x"], st["triangles"]
    m = st["material"]
    face = np.array([np.bincount(np.maximum(m[t], 0), weights=(m[t] >= 0), minlength=2).argmax()
                     for t in tri]) if len(tri) else np.array([])
    if len(tri):
        ax.tripcolor(x[:, 0], x[:, 1], tri, facecolors=face.astype(float), cmap=colours,
                     vmin=0, vmax=1, edgecolors="none")
    alone = (st["isolated"] == 1) & (m >= 0)
    ax.scatter(x[alone, 0], x[alone, 1], s=2, c=m[alone], cmap=colours, vmin=0, vmax=1)
    for a, b in st["walls"]:
        ax.plot(x[[a, b], 0], x[[a, b], 1], "k-", lw=1.2)
    ax.axhline(0, color="grey", lw=0.5, ls=":")
    ax.set_xlim(-650, 2100)
    ax.set_ylim(-150, 700)
    ax.set_aspect("equal")
    ax.set_title(f"{label}: t = {float(name):g} s", fontsize=9)
axes[-1].set_xlabel("x [m] (impact shoreline at 0; blue water, brown landslide)")
plt.tight_layout()
plt.savefig(os.path.join(case, "lituyaBaySnapshots.png"), dpi=100)
# The instants, for snapshotsParaView.py (Allrun runs it when the private pvpython exists).
with open(os.path.join(case, "lituyaBaySnapshotTimes.txt"), "w") as f:
    for label, name in instants:
        f.write(f"{label} {name}\n")
print("snapshots (matplotlib, from the .vtu): " +
      ", ".join(f"{label} t = {float(name):g} s" for label, name in instants))
