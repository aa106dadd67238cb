#!/usr/bin/python3
# The snapshots of one run at four times (the paper's fig. 6), in one PNG:
#     /usr/bin/python3 snapshotsGranularImpact.py CASE OUTPUT.png T1 T2 T3 T4 [PANEL.png ...]
# With four PANEL.png files (rendered by ParaView, renderSnapshots.py), it lays them out
# with their times; without, it draws the panels itself from the time folders with VTK's
# reader and matplotlib: the sand's mesh coloured by its speed |U|, its particles, the walls.
# Each time is the write time nearest to the one asked for.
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

case, output = sys.argv[1], sys.argv[2]
asked = [float(t) for t in sys.argv[3:7]]
panels = sys.argv[7:11]


def nearest_folders(case, wanted):
    names = [d for d in os.listdir(case)
             if re.fullmatch(r"[0-9.eE+-]+", d) and os.path.isfile(f"{case}/{d}/pfem.vtu")]
    return [min(names, key=lambda d: abs(float(d) - t)) for t in wanted]


def read(case, folder):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(f"{case}/{folder}/pfem.vtu")
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    x = vtk_to_numpy(grid.GetPoints().GetData())[:, :2]
    speed = np.linalg.norm(vtk_to_numpy(data.GetArray("U"))[:, :2], axis=1)
    material = vtk_to_numpy(data.GetArray("material"))
    cells = grid.GetCells()
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    cell = [connectivity[offsets[c]:offsets[c + 1]] for c in range(len(offsets) - 1)]
    triangles = np.array([c for c in cell if len(c) == 3]).reshape(-1, 3)
    segments = np.array([c for c in cell if len(c) == 2]).reshape(-1, 2)
    return x, speed, material, triangles, segments


folders = nearest_folders(case, asked)
fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
if len(panels) == 4:
    for ax, folder, panel in zip(axes.flat, folders, panels):
        ax.imshow(plt.imread(panel))
        ax.set_title(f"t = {float(folder):g} s")
        ax.axis("off")
    fig.suptitle(f"{os.path.basename(os.path.abspath(case))}: the sand coloured by its speed "
                 "|U| [m/s] (ParaView)")
else:
    states = [read(case, folder) for folder in folders]
    top = max(s[1][s[2] >= 0].max() for s in states)
    everything = np.vstack([s[0] for s in states])
    lo, hi = everything.min(axis=0), everything.max(axis=0)
    for ax, folder, (x, speed, material, tri, seg) in zip(axes.flat, folders, states):
        sand = material >= 0
        for a, b in seg:
            ax.plot(x[[a, b], 0], x[[a, b], 1], color="k", lw=2)
        if len(tri):
            mesh = mtri.Triangulation(x[:, 0], x[:, 1], tri)
            shading = ax.tripcolor(mesh, speed, shading="gouraud", cmap="viridis", vmin=0,
                                   vmax=top)
        ax.plot(x[sand, 0], x[sand, 1], ".", color="k", ms=1)
        ax.set_xlim(lo[0] - 0.05, hi[0] + 0.05)
        ax.set_ylim(lo[1] - 0.05, hi[1] + 0.05)
        ax.set_aspect("equal")
        ax.set_title(f"t = {float(folder):g} s")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    fig.colorbar(shading, ax=axes, shrink=0.8, label="|U| [m/s]")
    fig.suptitle(f"{os.path.basename(os.path.abspath(case))}: the sand coloured by its speed "
                 "(matplotlib; no ParaView found)")
fig.subplots_adjust(hspace=0.3)
fig.savefig(output, dpi=100)
print("snapshots of " + case + " at t = " + ", ".join(folders) + " s -> " + output)
