# ParaView's part of the snapshots (Allrun runs it headless when the private pvpython is
# there):
#     xvfb-run -a -s "-screen 0 1280x1024x24" pvpython renderSnapshots.py CASE PREFIX T1 T2 T3 T4
# Renders the case's .pvd at the write times nearest to T1..T4, the mesh coloured by the
# speed |U| (the walls are its segment cells, drawn thick), one PNG each, PREFIX_<k>.png;
# snapshotsGranularImpact.py lays them out with their times.
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetScalarBar, PVDReader, SaveScreenshot, Show)

case, prefix = sys.argv[1], sys.argv[2]
asked = [float(t) for t in sys.argv[3:7]]
name = os.path.basename(os.path.abspath(case))
reader = PVDReader(FileName=os.path.join(case, name + ".pvd"))
available = list(reader.TimestepValues)
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 800]
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):  # ParaView >= 5.10 needs it for Background
    view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
display = Show(reader, view)
# Surface, not Surface With Edges: at this scale the edges of a 0.02 m mesh hide the colours.
display.SetRepresentationType("Surface")
display.LineWidth = 3
ColorBy(display, ("POINTS", "U", "Magnitude"))
lut = GetColorTransferFunction("U")
lut.ApplyPreset("Viridis (matplotlib)", True)
display.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "|U| [m/s]"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]  # on the white background
# One colour scale and one camera for all four: the largest speed of the times shown, and
# the bounds of the first (the flume and the block) grown to hold the flow.
largest = 0.0
for t in asked:
    time = min(available, key=lambda v: abs(v - t))
    reader.UpdatePipeline(time)
    largest = max(largest, reader.PointData["U"].GetRange(-1)[1])
lut.RescaleTransferFunction(0.0, largest)
view.CameraParallelProjection = 1
for k, t in enumerate(asked):
    time = min(available, key=lambda v: abs(v - t))
    view.ViewTime = time
    reader.UpdatePipeline(time)
    if k == 0:
        view.ResetCamera()
        view.CameraParallelScale *= 1.1
    SaveScreenshot(f"{prefix}_{k}.png", view, ImageResolution=[1000, 800])
    print(f"rendered t = {time:g} s -> {prefix}_{k}.png")
