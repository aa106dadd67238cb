# Run by Allrun when the private pvpython exists (etc/installDependencies -test writes
# bin/pvpython), headless:
#   xvfb-run -a -s "-screen 0 1280x1024x24" bin/pvpython snapshotsParaView.py <case>
# Renders the four instants plotLituyaBay.py chose (lituyaBaySnapshotTimes.txt: a label and
# a time folder per line) with ParaView, the particles' mesh coloured by material (water
# blue, landslide brown, walls black), one view each stacked into lituyaBaySnapshots.png
# (it replaces the matplotlib drawing of the same instants).
import os
import sys

from paraview.simple import (ColorBy, CreateView, Delete, GetColorTransferFunction, Hide,
                             SaveScreenshot, Show, Text, XMLUnstructuredGridReader)
from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

case = sys.argv[1] if len(sys.argv) > 1 else "."
with open(os.path.join(case, "lituyaBaySnapshotTimes.txt")) as f:
    instants = [line.rsplit(None, 1) for line in f if line.strip()]

width, height = 1200, 400
lut = GetColorTransferFunction("material")
lut.InterpretValuesAsCategories = 1
lut.Annotations = ["-1", "wall", "0", "water", "1", "landslide"]
lut.IndexedColors = [0, 0, 0, 0.23, 0.49, 0.79, 0.63, 0.32, 0.18]

# One view for all four (a render window each failed to open its X connection under Xvfb).
view = CreateView("RenderView")
view.ViewSize = [width, height]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:  # ParaView >= 5.10 needs this for the background colour to be used
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
parts = []
for k, (label, name) in enumerate(instants):
    reader = XMLUnstructuredGridReader(FileName=[os.path.join(case, name, "pfem.vtu")])
    display = Show(reader, view)
    display.SetRepresentationType("Surface")
    ColorBy(display, ("POINTS", "material"))
    display.LookupTable = lut
    title = Text(Text=f"{label}: t = {float(name):g} s")
    shown = Show(title, view)
    shown.Color = [0, 0, 0]
    shown.FontSize = 14
    # The same frame for every instant: the section from the ramp's top to the crest's end.
    view.InteractionMode = "2D"
    view.CameraPosition = [725, 275, 4000]
    view.CameraFocalPoint = [725, 275, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 460
    part = os.path.join(case, f".lituyaBaySnapshot{k}.png")
    SaveScreenshot(part, view, ImageResolution=[width, height])
    parts.append(part)
    Hide(reader, view)
    Hide(title, view)
    Delete(title)
    Delete(reader)

append = vtkImageAppend()
append.SetAppendAxis(1)  # stacked: the first instant on top
for part in reversed(parts):
    png = vtkPNGReader()
    png.SetFileName(part)
    png.Update()
    append.AddInputData(png.GetOutput())
append.Update()
writer = vtkPNGWriter()
writer.SetFileName(os.path.join(case, "lituyaBaySnapshots.png"))
writer.SetInputData(append.GetOutput())
writer.Write()
for part in parts:
    os.remove(part)
print("snapshots (ParaView, pvpython): " +
      ", ".join(f"{label} t = {float(name):g} s" for label, name in instants))
