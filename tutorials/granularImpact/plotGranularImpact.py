#!/usr/bin/python3
# Run with Debian's python3 (numpy, matplotlib, vtk):
#     /usr/bin/python3 plotGranularImpact.py [tutorial folder holding theta45/ ... theta60/]
# From each per-angle run: the normal force of the sand on the obstacle against time, all
# four in one figure (granularImpact_force.png), and the overtopped mass against time
# (granularImpact_overtopped.png). Prints, for each angle, the table of README.md: first
# contact, peak force and its time, residual force at rest, the deposit's height against
# the obstacle and the earth-pressure band for it, the overtopped mass, the particles'
# fastest speed at the end, n, the wall conditions and the solver's wall time.
import math
import os
import re
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

from forceHistory import running_median, window  # the peak (this folder)

here = sys.argv[1] if len(sys.argv) > 1 else "."
# The residual force: the mean over the last `rest` seconds of the run.
rest = 0.25  # [s]


def strip(path):
    with open(path) as f:
        return re.sub(r"/\*.*?\*/", "", re.sub(r"//.*", "", f.read()), flags=re.S)


def number(path, key):
    # The last number of the entry `key` (after any dimensions) of a dictionary.
    match = re.search(r"^\s*%s\s+([^;]*);" % key, strip(path), re.M)
    return float(match.group(1).split()[-1])


def word(path, patch):
    match = re.search(r"\b%s\s*\{[^}]*type\s+(\w+)" % patch, strip(path))
    return match.group(1) if match else "noSlip"


def table(path):
    with open(path) as f:
        header = [line for line in f if line.startswith("# time")][0].split()[1:]
    data = np.loadtxt(path, comments="#", ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def only(case, function, name):
    folders = sorted(os.listdir(f"{case}/postProcessing/{function}"), key=float)
    return table(f"{case}/postProcessing/{function}/{folders[0]}/{name}")


def times(case):
    return sorted((d for d in os.listdir(case)
                   if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isfile(f"{case}/{d}/pfem.vtu")),
                  key=float)


def particles(case, folder):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(f"{case}/{folder}/pfem.vtu")
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    x = vtk_to_numpy(grid.GetPoints().GetData())[:, :2]
    material = vtk_to_numpy(data.GetArray("material"))
    u = vtk_to_numpy(data.GetArray("U"))[:, :2]
    h = vtk_to_numpy(data.GetArray("h"))
    sand = material >= 0
    return x[sand], u[sand], h[sand]


def run(theta):
    case = f"{here}/theta{theta}"
    rho = number(f"{case}/constant/transportProperties", "rho")
    phi = number(f"{case}/constant/transportProperties", "phi")
    n = number(f"{case}/constant/transportProperties", "n")
    width = number(f"{case}/system/controlDict", "width")
    force = only(case, "wallForce", "force.dat")
    t, fn = force["time"], force["Fn"] * width  # [N]
    smooth = running_median(t, fn, window)
    peak = int(np.argmax(smooth))
    raw = int(np.argmax(fn))
    # First contact: the first step with a force above 1% of the peak (the obstacle is dry
    # before, so its force is exactly 0; the threshold skips a stray particle's touch).
    contact = t[np.argmax(fn > 0.01 * smooth[peak])]
    end = t[-1]
    residual = fn[t >= end - rest].mean()
    spread = fn[t >= end - rest].std()

    # Overtopped: the released mass less the meshed mass still behind the obstacle (the
    # deposit and the trail, bodies the mesh holds); and, for comparison, the particle
    # measure of what is beyond it plus what fell out of the domain (massInRegion.hpp says
    # why that one overcounts).
    kept = only(case, "retained", "massInRegion.dat")
    over = only(case, "overtopped", "massInRegion.dat")
    volume = only(case, "volume", "volume.dat")
    total0 = width * rho * volume["V_sand"][0]  # [kg]: the meshed block after the first step
    overtopped = total0 - width * kept["mass"]  # [kg]
    removed = np.interp(over["time"], volume["time"], volume["removed_sand"])
    particles_over = width * (over["particleMass"] + rho * removed)  # [kg]
    particles_total = width * (over["particleMassTotal"][-1] + rho * removed[-1])

    # The deposit at rest: its fastest particle, and its height against the obstacle, the
    # largest distance from the bed of the sand within 0.1 m upstream of the obstacle.
    g = 9.81
    theta_r = math.radians(theta)
    d = np.array([math.cos(theta_r), -math.sin(theta_r)])  # down the slope
    nb = np.array([math.sin(theta_r), math.cos(theta_r)])  # normal to the bed, into the sand
    last = times(case)[-1]
    x, u, h = particles(case, last)
    along = x @ d  # <= 0 upstream of the obstacle (its foot is the origin)
    near = (along < 0) & (along > -0.1)
    height = (x[near] @ nb).max() + 0.5 * h[near].mean() if near.any() else 0.0
    # The deposit: the sand behind the obstacle within 0.5 m of it.
    deposit = (along < 0) & (along > -0.5)
    speed = np.linalg.norm(u[deposit], axis=1).max() if deposit.any() else 0.0
    # Earth pressure on a wall of height H normal to the bed: (1/2) K rho g' H^2, g' = g cos
    # theta the gravity normal to the bed (the weight the deposit's depth carries).
    ka = (1 - math.sin(math.radians(phi))) / (1 + math.sin(math.radians(phi)))
    k0 = 1 - math.sin(math.radians(phi))
    base = 0.5 * rho * g * math.cos(theta_r) * height**2 * width  # [N] per unit K
    # What the obstacle must hold of the sand behind it at rest: all its weight along the
    # slope when the bed carries no shear (a slip bed without threshold), that less the
    # friction the bed could carry at the sand's own angle phi when it does.
    behind = width * kept["mass"][-1]  # [kg]
    weight_along = behind * g * math.sin(theta_r)
    weight_friction = behind * g * (math.sin(theta_r) - math.cos(theta_r) * math.tan(math.radians(phi)))
    log = open(f"{case}/log.pfemFoamLikeSolver").read()
    wall = re.search(r"wall time ([0-9.]+) s", log)
    steps = re.search(r"after (\d+) steps \((\d+) step retries\)", log)
    walls = f"{case}/constant/wallConditions"
    return dict(theta=theta, t=t, fn=fn, smooth=smooth, peak=smooth[peak], tpeak=t[peak],
                raw=fn[raw], traw=t[raw], contact=contact, residual=residual, spread=spread,
                tover=kept["time"], overtopped=overtopped, total0=total0, height=height,
                particles_over=particles_over[-1], particles_total=particles_total,
                speed=speed, Ka=ka * base, K0=k0 * base, K=residual / base if base > 0 else 0,
                ka=ka, k0=k0, n=n, end=end, last=last, behind=behind,
                weight_along=weight_along, weight_friction=weight_friction,
                wall=float(wall.group(1)) if wall else float("nan"),
                steps=steps.group(1) if steps else "?", retries=steps.group(2) if steps else "?",
                bed=word(walls, "bed"), obstacle=word(walls, "obstacle"))


angles = [int(m.group(1)) for m in (re.fullmatch(r"theta(\d+)", d) for d in os.listdir(here)) if m]
runs = [run(theta) for theta in sorted(angles)]
if not runs:
    sys.exit("plotGranularImpact.py: no theta*/ runs in " + here)

fig, ax = plt.subplots(figsize=(8, 4.8))
for r in runs:
    line, = ax.plot(r["t"], r["smooth"], label=f"θ = {r['theta']}°")
    ax.plot(r["t"], r["fn"], color=line.get_color(), lw=0.4, alpha=0.35)
    ax.plot(r["tpeak"], r["peak"], "o", color=line.get_color())
ax.set_xlabel("time after release t [s]")
ax.set_ylabel("normal force on the obstacle Fn [N] (width 0.3 m)")
ax.set_title(f"granularImpact: impact force (thick: {window} s running median; thin: each step)")
ax.set_ylim(bottom=min(0, min(r["smooth"].min() for r in runs)))
top = max(r["peak"] for r in runs)
ax.set_ylim(top=1.6 * top)
ax.grid(alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(f"{here}/granularImpact_force.png", dpi=120)

fig, ax = plt.subplots(figsize=(8, 4))
for r in runs:
    ax.plot(r["tover"], r["overtopped"], label=f"θ = {r['theta']}°")
ax.axhline(runs[0]["total0"], color="k", lw=0.8, ls="--")
ax.set_xlabel("time after release t [s]")
ax.set_ylabel("sand past the obstacle [kg]")
ax.set_title(f"overtopped: the released {runs[0]['total0']:.1f} kg (dashed) less the sand "
             "behind the obstacle")
ax.grid(alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(f"{here}/granularImpact_overtopped.png", dpi=120)

print("theta  contact  peak [N] (t [s])  raw peak [N] (t)  residual [N] (+-)  H [m]  "
      "Ka band [N]  K0 band [N]  K=F/(rho g cos H^2 w/2)  overtopped [kg] (%)  "
      "particle measure over/total [kg]  behind [kg]  W(sin-cos tan phi) [N]  W sin [N]  "
      "deposit's fastest at end [m/s]  n [s]  bed/obstacle  steps (retries)  wall [s]")
for r in runs:
    share = 100 * r["overtopped"][-1] / r["total0"]
    print(f"{r['theta']:5d}  {r['contact']:.3f}  {r['peak']:8.1f} ({r['tpeak']:.3f})  "
          f"{r['raw']:8.1f} ({r['traw']:.3f})  {r['residual']:7.1f} ({r['spread']:.1f})  "
          f"{r['height']:.3f}  {r['Ka']:7.1f}  {r['K0']:7.1f}  {r['K']:.3f}  "
          f"{r['overtopped'][-1]:6.2f} ({share:.0f}%)  "
          f"{r['particles_over']:.1f}/{r['particles_total']:.1f}  {r['behind']:.1f}  "
          f"{r['weight_friction']:.0f}  {r['weight_along']:.0f}  {r['speed']:.3f}  {r['n']:g}  "
          f"{r['bed']}/{r['obstacle']}  {r['steps']} ({r['retries']})  {r['wall']:.0f}")
print(f"(Ka = {runs[0]['ka']:.3f}, K0 = {runs[0]['k0']:.3f}; residual: mean over the last "
      f"{rest} s, to t = {runs[0]['end']:g} s; peak: the {window} s running median)")
