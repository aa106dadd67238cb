#!/usr/bin/python3
# Plots the pressure of the latest time folder against p = rho g (H - y), and the volume
# drift over time. Needs Debian's python3 (numpy, matplotlib, vtk): run it as
#   /usr/bin/python3 plotHydrostatic.py [CASE]
# Writes hydrostatic.png into the case and prints the errors it plots.
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

case = sys.argv[1] if len(sys.argv) > 1 else "."
rho, g, H = 1000.0, 9.81, 0.1


def time_folders(case):
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return [d for _, d in sorted(out)]


latest = time_folders(case)[-1]
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(os.path.join(case, latest, "pfem.vtu"))
reader.Update()
grid = reader.GetOutput()
x = vtk_to_numpy(grid.GetPoints().GetData())
p = vtk_to_numpy(grid.GetPointData().GetArray("p"))
U = vtk_to_numpy(grid.GetPointData().GetArray("U"))
material = vtk_to_numpy(grid.GetPointData().GetArray("material"))
water = material >= 0
y = x[:, 1]
exact = rho * g * (H - y)
bed = np.abs(y) < 1e-9
bed_error = np.max(np.abs(p[bed] - rho * g * H)) / (rho * g * H)
max_speed = np.max(np.linalg.norm(U[water], axis=1)) / np.sqrt(g * H)
print(f"t = {latest}: bed pressure error {bed_error:.3e} of rho g H, "
      f"max |u| {max_speed:.3e} sqrt(g H)")

volume = glob.glob(os.path.join(case, "postProcessing", "volume", "*", "volume.dat"))
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
a.plot(exact[water | bed], y[water | bed], "k-", lw=1, label=r"$\rho g (H - y)$")
a.plot(p[water], y[water], "o", ms=3, label=f"particles, t = {latest} s")
a.plot(p[~water], y[~water], "s", ms=3, mfc="none", label="wall nodes")
a.set_xlabel("p [Pa]")
a.set_ylabel("y [m]")
a.set_ylim(-0.005, 0.12)
a.set_title(f"pressure: bed error {bed_error:.1e} of $\\rho g H$")
a.legend()
for f in sorted(volume):
    d = np.loadtxt(f, ndmin=2)
    b.plot(d[:, 0], 100 * d[:, 2], label=os.path.relpath(f, case))
b.set_xlabel("t [s]")
b.set_ylabel(r"$(V - V_0)/V_0$ [%]")
b.set_title(f"volume drift; max |u| = {max_speed:.1e} $\\sqrt{{gH}}$")
b.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(case, "hydrostatic.png"), dpi=110)
print("wrote", os.path.join(case, "hydrostatic.png"))
