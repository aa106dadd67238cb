#!/usr/bin/python3
# Water at rest beside a sloping bank: for every time folder, the largest speed and the
# largest pressure error against p = rho g (H - y), and the particles flagged free surface
# below the surface (there should be none); plots the mesh of the last folder coloured by
# the pressure error, and the three histories with the raw volume drift.
# Needs Debian's python3 (numpy, matplotlib, vtk): /usr/bin/python3 plotSlopingTank.py [CASE]
# Writes slopingTank.png into the case and prints what it plots.
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

case = sys.argv[1] if len(sys.argv) > 1 else "."
rho, g, H = 1000.0, 9.81, 0.1  # constant/transportProperties, constant/g, blockPfemMeshDict


def read(folder):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(case, folder, "pfem.vtu"))
    reader.Update()
    grid = reader.GetOutput()
    fields = {name: vtk_to_numpy(grid.GetPointData().GetArray(name))
              for name in ("U", "p", "material", "freeSurface")}
    cells = grid.GetCells()
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    triangles = [connectivity[offsets[c]:offsets[c + 1]] for c in range(len(offsets) - 1)
                 if offsets[c + 1] - offsets[c] == 3]
    return vtk_to_numpy(grid.GetPoints().GetData())[:, :2], fields, np.array(triangles)


folders = sorted((d for d in os.listdir(case) if d.replace(".", "", 1).isdigit()), key=float)
times, speeds, errors, inner_surface = [], [], [], []
for folder in folders:
    x, f, _ = read(folder)
    water = f["material"] >= 0
    error = np.abs(f["p"] - rho * g * (H - x[:, 1]))[water] / (rho * g * H)
    times.append(float(folder))
    speeds.append(np.max(np.linalg.norm(f["U"][water, :2], axis=1)) / np.sqrt(g * H))
    # 0/ holds no pressure yet (blockPfemMesh writes p = 0): the solver's first folder on.
    errors.append(np.max(error) if float(folder) > 0 else np.nan)
    inner_surface.append(int(np.sum(water & (f["freeSurface"] > 0) & (x[:, 1] < H - 1e-6))))
for t, u, e, n in zip(times, speeds, errors, inner_surface):
    print(f"t = {t:5.2f} s: max |u| {u:.2e} sqrt(gH), max |p - rho g (H - y)| {e:9.2e} rho g H, "
          f"free-surface particles below the surface {n}")

x, f, triangles = read(folders[-1])
water = f["material"] >= 0
error = np.abs(f["p"] - rho * g * (H - x[:, 1])) / (rho * g * H)
fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
mesh = mtri.Triangulation(x[:, 0], x[:, 1], triangles)
a.triplot(mesh, lw=0.4, color="0.45")
shown = a.scatter(x[water, 0], x[water, 1], c=np.maximum(error[water], 1e-16), s=3, zorder=3,
                  norm=matplotlib.colors.LogNorm(), cmap="viridis")
surface = water & (f["freeSurface"] > 0)
a.plot(x[surface, 0], x[surface, 1], "r.", ms=4, label="free surface (p = 0)")
a.plot(x[~water, 0], x[~water, 1], "ks", ms=2, mfc="none", label="wall nodes")
fig.colorbar(shown, ax=a, label=r"$|p - \rho g (H - y)| / \rho g H$")
a.set_aspect("equal")
a.set_title(f"mesh and pressure error at t = {folders[-1]} s")
a.legend(fontsize=7, loc="upper left")
b.semilogy(times, np.maximum(speeds, 1e-16), "o-", label=r"max $|u| / \sqrt{gH}$")
b.semilogy(times, np.maximum(errors, 1e-16), "s-", label=r"max $|p - \rho g (H-y)| / \rho g H$")
for file in glob.glob(os.path.join(case, "postProcessing", "volume", "*", "volume.dat")):
    d = np.loadtxt(file, ndmin=2)
    b.semilogy(d[:, 0], np.maximum(np.abs(d[:, 2]), 1e-16), "-", lw=1,
               label=r"raw volume drift $|V - V_0| / V_0$")
b.axhline(1e-3, color="k", ls=":", lw=1, label="tolerance of the test (1e-3; 1e-2 for p)")
b.set_xlabel("t [s]")
b.set_ylim(1e-17, 1e-1)
b.set_title("still water stays still")
b.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(case, "slopingTank.png"), dpi=110)
print("wrote", os.path.join(case, "slopingTank.png"))
