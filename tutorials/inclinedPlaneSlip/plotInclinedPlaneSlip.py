#!/usr/bin/python3
# Run with Debian's python3 (numpy, matplotlib, vtk):
#     /usr/bin/python3 plotInclinedPlaneSlip.py [tutorial folder holding noSlip/ and slip/]
# From the last time folder of each run: the velocity profile across the mass at its centre
# (inclinedPlaneSlip_profiles.png, the paper's fig. 2) and the particles on the plane
# (inclinedPlaneSlip_particles.png, fig. 3, with the count of those left where the mass
# started); from every time folder of the slip run, the check of the slip law: the slip
# speed against beta (tau_nt - tau0), tau_nt the wall shear stress that holds the mass back
# (its momentum balance; README, "The slip law"). Prints the check's table.
import os
import re
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

here = sys.argv[1] if len(sys.argv) > 1 else "."
runs = ("noSlip", "slip")
trail_end = 0.05  # [m]: the bed 0 <= x <= trail_end, the upstream eighth of where the mass was


def number(path, key):
    # The value of `key` (the last number of its entry, after any dimensions) in a dictionary.
    with open(path) as f:
        text = re.sub(r"//.*", "", f.read())
    match = re.search(r"\b%s\b([^;]*);" % key, text)
    return float(match.group(1).split()[-1].strip("()"))


def vector(path, key):
    with open(path) as f:
        text = re.sub(r"//.*", "", f.read())
    return np.array([float(v) for v in re.search(r"\b%s\s*\(([^)]*)\)" % key, text).group(1).split()])


def times(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d)), key=float)


def read(case, folder):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(case, folder, "pfem.vtu"))
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    fields = {name: vtk_to_numpy(data.GetArray(name)) for name in ("U", "material")}
    cells = grid.GetCells()
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    cell = [connectivity[offsets[c]:offsets[c + 1]] for c in range(len(offsets) - 1)]
    triangles = np.array([c for c in cell if len(c) == 3])
    segments = np.array([c for c in cell if len(c) == 2])
    return vtk_to_numpy(grid.GetPoints().GetData())[:, :2], fields, triangles, segments


def state(case, folder):
    x, f, tri, seg = read(case, folder)
    u = f["U"][:, :2]
    area = 0.5 * np.abs(np.cross(x[tri[:, 1]] - x[tri[:, 0]], x[tri[:, 2]] - x[tri[:, 0]]))
    mean_u = (area[:, None] * u[tri].mean(axis=1)).sum(axis=0) / area.sum()
    # Wetted wall segments (edges of a triangle); each gives half its length to each end.
    edges = {tuple(sorted((t[k], t[(k + 1) % 3]))) for t in tri for k in range(3)}
    share = np.zeros(len(x))
    for a, b in seg:
        if (min(a, b), max(a, b)) in edges:
            length = np.linalg.norm(x[b] - x[a])
            share[a] += length / 2
            share[b] += length / 2
    particles = f["material"] >= 0
    return dict(time=float(folder), x=x, u=u, tri=tri, area=area.sum(), U=mean_u[0],
                share=share, particles=particles)


gravity = vector(f"{here}/slip/constant/g", "value")
rho = number(f"{here}/slip/constant/transportProperties", "rho")
beta = number(f"{here}/slip/constant/wallConditions", "beta")
tau0 = number(f"{here}/slip/constant/wallConditions", "tau0")

length = number(f"{here}/slip/system/blockPfemMeshDict", "massLength")
depth = number(f"{here}/slip/system/blockPfemMeshDict", "massDepth")

history = {run: [state(f"{here}/{run}", folder) for folder in times(f"{here}/{run}")]
           for run in runs}
last = {run: history[run][-1] for run in runs}

# The slip law at each write from t = 0.15 s on (README, "The slip law"): the wall shear
# stress under the mass is what holds it back, its weight along the slope less its rate of
# change of momentum (dU/dt by central differences of the writes), over the wetted length.
# The friction the solver applied, for comparison: the bedForce function's Ft at the write
# (impactForce: on a slip wall, the slip law's traction) over the wetted length.
applied = {}
for name in sorted(os.listdir(f"{here}/slip/postProcessing/bedForce")):
    for row in np.loadtxt(f"{here}/slip/postProcessing/bedForce/{name}/force.dat", ndmin=2):
        applied[round(row[0], 9)] = row[4]
print("inclinedPlaneSlip, the slip run: slip speed u_b against beta (tau_nt - tau0)")
print("   t [s]   U [m/s]  dU/dt    L_wet [m]  tau_nt [Pa]  u_b [m/s]  law [m/s]  difference"
      "  impactForce Ft/L_wet [Pa]")
slips, laws = [], []
h = history["slip"]
for k in range(1, len(h) - 1):
    s = h[k]
    if s["time"] < 0.15 - 1e-9:
        continue
    dUdt = (h[k + 1]["U"] - h[k - 1]["U"]) / (h[k + 1]["time"] - h[k - 1]["time"])
    wetted = s["share"].sum()
    tau_nt = rho * s["area"] * (gravity[0] - dUdt) / wetted
    u_b = (s["share"] * s["u"][:, 0]).sum() / wetted
    law = beta * (tau_nt - tau0)
    slips.append(u_b)
    laws.append(law)
    ft = applied.get(round(s["time"], 9), np.nan) / wetted
    print(f"  {s['time']:6.3f}  {s['U']:7.4f}  {dUdt:+7.3f}  {wetted:8.4f}  {tau_nt:10.1f}  "
          f"{u_b:9.4f}  {law:9.4f}  {100 * (u_b - law) / law:+6.2f}%     {ft:10.1f}")
slips, laws = np.array(slips), np.array(laws)
print(f"  mean over {len(slips)} writes: u_b {slips.mean():.4f} m/s, beta (tau_nt - tau0) "
      f"{laws.mean():.4f} m/s, difference {100 * (slips.mean() / laws.mean() - 1):+.2f}%; "
      f"worst single write {100 * np.max(np.abs(slips / laws - 1)):.2f}%")
law = laws[-1]
for run in runs:
    r = last[run]
    left = int((r["particles"] & (r["x"][:, 0] <= trail_end)).sum())
    tail = r["x"][r["particles"], 0].min()
    travel = r["x"][r["particles"], 0].mean() - history[run][0]["x"][history[run][0]["particles"], 0].mean()
    print(f"  {run:7s} t = {r['time']:g} s: mean speed {r['U']:.4g} m/s, centroid travel "
          f"{travel:.4g} m, particles on the bed 0 <= x <= {trail_end:g} m: {left}, tail at "
          f"x = {tail:.4g} m")

# Fig. 2: u across the mass at its centre, from the plane (the wall node) to the top.
fig, axes = plt.subplots(1, 2, figsize=(8, 4), sharey=True)
for ax, run in zip(axes, runs):
    r = last[run]
    centre = r["x"][r["particles"], 0].mean()
    interpolate = mtri.LinearTriInterpolator(mtri.Triangulation(r["x"][:, 0], r["x"][:, 1], r["tri"]),
                                             r["u"][:, 0])
    y = np.linspace(0, r["x"][r["particles"], 1].max(), 200)
    u = interpolate(np.full_like(y, centre), y)
    ax.plot(u, y, "-", color="tab:blue", label="the mass")
    ax.plot([0], [0], "ks", label="the plane (u = 0)")
    ax.annotate("", xy=(u[0], 0), xytext=(0, 0), arrowprops=dict(arrowstyle="<->", color="tab:red"))
    if run == "slip":
        ax.plot([law], [0], "r^", label="beta (tau_nt - tau0), bed mean, t = %g s" % h[-2]["time"])
    ax.set_title(f"{run}: x = {centre:.3f} m, t = {r['time']:g} s", fontsize=10)
    ax.set_xlabel("u along the slope [m/s]")
    ax.set_xlim(left=-0.05)
    ax.legend(loc="upper left", fontsize=8)
axes[0].set_ylabel("y across the mass [m]")
fig.suptitle("Granular mass on a 30° plane: velocity across it", fontsize=11)
fig.tight_layout()
fig.savefig(f"{here}/inclinedPlaneSlip_profiles.png", dpi=120)

# Fig. 3: the particles at the end; the box is where the mass started.
fig, axes = plt.subplots(2, 1, figsize=(9, 3.4), sharex=True, layout="constrained")
for ax, run in zip(axes, runs):
    r = last[run]
    p = r["particles"]
    speed = ax.scatter(r["x"][p, 0], r["x"][p, 1], c=r["u"][p, 0], s=3, cmap="viridis",
                       vmin=0, vmax=max(last[k]["u"][:, 0].max() for k in runs))
    ax.plot([-0.2, 1.2], [0, 0], "k-", lw=1.5)
    ax.plot([0, 0, length, length], [0, depth, depth, 0], "k:", lw=0.8)
    ax.axvspan(0, trail_end, color="tab:red", alpha=0.15, lw=0)
    left = int((p & (r["x"][:, 0] <= trail_end)).sum())
    ax.set_title(f"{run}, t = {r['time']:g} s: {left} particles on the first {trail_end:g} m "
                 "of where the mass was (shaded)", fontsize=9)
    ax.set_aspect("equal")
    ax.set_ylim(-0.02, 1.2 * depth)
    ax.set_ylabel("y [m]")
axes[1].set_xlabel("x along the slope [m]")
fig.colorbar(speed, ax=axes, label="u [m/s]", shrink=0.9, aspect=12)
fig.savefig(f"{here}/inclinedPlaneSlip_particles.png", dpi=120)
