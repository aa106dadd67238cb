#!/usr/bin/python3
# Run with Debian's python3 (numpy, matplotlib, vtk): /usr/bin/python3 plotSubmergedLandslide.py
# atRest: the pressure down the middle of the tank against the stratified hydrostatic
#         profile, and the bed's force against rho_w g h_w + rho_s g h_s  -> atRest.png
# sliding: the wave at the three gauges, the run-up on the far wall and the slide's front
#          along the bed over time                                         -> sliding.png
import os
import sys
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import vtk
from vtk.util.numpy_support import vtk_to_numpy

here = sys.argv[1] if len(sys.argv) > 1 else "."
g, rho_w, rho_s = 9.81, 1000.0, 2000.0  # constant/ of both cases


def last_folder(case):
    times = [d for d in os.listdir(case) if d.replace(".", "", 1).isdigit() and d != "0"]
    return os.path.join(case, max(times, key=float))


def status(case):
    with open(os.path.join(case, "log.pfemFoamLikeSolver")) as log:
        lines = log.readlines()
    return [l.strip() for l in lines if l.startswith("End of run") or "nonlinear iterations" in l]


# --- atRest
case = os.path.join(here, "atRest")
h_s, h_w = 0.1, 0.2
reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(os.path.join(last_folder(case), "pfem.vtu"))
reader.Update()
grid = reader.GetOutput()
x = vtk_to_numpy(grid.GetPoints().GetData())
p = vtk_to_numpy(grid.GetPointData().GetArray("p"))
column = np.abs(x[:, 0] - 0.5) < 1e-3
y = np.linspace(0, h_s + h_w, 200)
analytic = np.where(y > h_s, rho_w * g * (h_s + h_w - y), rho_w * g * h_w + rho_s * g * (h_s - y))
force = np.loadtxt(os.path.join(case, "postProcessing/bedForce/0/force.dat"))
bed = -force[-1, 2]  # the bed's force is along -y on the fluid's side of the wall
expected = rho_w * g * h_w + rho_s * g * h_s
print(f"atRest: bed force {bed:.6g} N/m, rho_w g h_w + rho_s g h_s = {expected:.6g} N/m "
      f"({100 * (bed / expected - 1):+.2f}%)")
for line in status(case):
    print("  " + line)
plt.figure(figsize=(4.5, 4))
plt.plot(analytic, y, "k-", label="stratified hydrostatic")
plt.plot(p[column], x[column, 1], "o", ms=3, color="tab:blue", label="pfemFoam, x = 0.5 m")
plt.axhline(h_s, color="sienna", lw=0.8, ls=":", label="deposit's top")
plt.xlabel("p [Pa]")
plt.ylabel("y [m]")
plt.title("Deposit under still water")
plt.legend(fontsize=8)
plt.tight_layout()
plt.savefig(os.path.join(here, "atRest.png"), dpi=120)

# --- sliding
case = os.path.join(here, "sliding")
gauges = np.loadtxt(os.path.join(case, "postProcessing/gauges/0/elevation.dat"))
runup = np.loadtxt(os.path.join(case, "postProcessing/runup/0/runup.dat"))
front = np.loadtxt(os.path.join(case, "postProcessing/slideFront/0/front.dat"))
depth = 0.4
print(f"sliding: largest wave at x = 1, 1.5, 2 m: "
      + ", ".join(f"{1000 * (gauges[:, k].max() - depth):.1f} mm" for k in (1, 2, 3))
      + f"; run-up on the far wall {1000 * (runup[:, 2].max() - depth):.1f} mm above still water")
for line in status(case):
    print("  " + line)
fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 5.5), sharex=True)
for k, gx in zip((1, 2, 3), (1.0, 1.5, 2.0)):
    top.plot(gauges[:, 0], 1000 * (gauges[:, k] - depth), label=f"gauge x = {gx:g} m")
top.plot(runup[:, 0], 1000 * (runup[:, 1] - depth), "k--", lw=1, label="run-up on the far wall")
top.set_ylabel("elevation above still water [mm]")
top.legend(fontsize=8)
top.set_title("Landslide into a reservoir")
bottom.plot(front[:, 0], front[:, 1], color="sienna")
bottom.axhline(0.4, color="tab:blue", lw=0.8, ls=":", label="waterline on the bank")
bottom.axhline(0.8, color="grey", lw=0.8, ls=":", label="toe of the bank")
bottom.set_xlabel("t [s]")
bottom.set_ylabel("slide front x [m]")
bottom.legend(fontsize=8)
plt.tight_layout()
plt.savefig(os.path.join(here, "sliding.png"), dpi=120)
