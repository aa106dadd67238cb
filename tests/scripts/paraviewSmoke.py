# ParaView smoke test, run by paraviewSmoke.sh as
#   xvfb-run ... pvpython paraviewSmoke.py <caseDir> <png>
# Checks that ParaView reads a case's .pvd as the case holds it: the time steps are the
# time folders, each step has the points and cells of its pfem.vtu, the point arrays a
# user colours by are there; then renders a PNG coloured by material and checks that
# it shows something. Exits non-zero with a message on the first failed check.
import math
import os
import re
import sys

import numpy
from paraview.simple import (ColorBy, GetActiveViewOrCreate, PVDReader, ResetCamera,
                             SaveScreenshot, Show)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

REQUIRED_POINT_ARRAYS = ["U", "p", "nodeId", "material"]


def fail(message):
    sys.exit("paraviewSmoke: FAILED: " + message)


def is_time_name(name):
    return re.fullmatch(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", name) is not None


def time_folders(case_dir):
    """(value, name) of the time folders holding a pfem.vtu, in numerical order."""
    folders = [(float(name), name) for name in os.listdir(case_dir)
               if is_time_name(name) and os.path.isfile(os.path.join(case_dir, name, "pfem.vtu"))]
    return sorted(folders)


def header_counts(vtu_file):
    """NumberOfPoints and NumberOfCells from the file's XML header, read without VTK."""
    with open(vtu_file, "rb") as f:
        head = f.read(65536).split(b"<AppendedData")[0].decode("ascii", "replace")
    found = re.search(r'<Piece NumberOfPoints="\s*(\d+)\s*"\s+NumberOfCells="\s*(\d+)\s*"', head)
    if not found:
        fail(vtu_file + ": no <Piece NumberOfPoints=... NumberOfCells=...> in the header")
    return int(found.group(1)), int(found.group(2))


def vtk_counts(vtu_file):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(vtu_file)
    reader.Update()
    grid = reader.GetOutput()
    return grid.GetNumberOfPoints(), grid.GetNumberOfCells()


def check_reading(case_dir, pvd_file):
    folders = time_folders(case_dir)
    if not folders:
        fail(case_dir + " has no time folder with a pfem.vtu")
    reader = PVDReader(FileName=pvd_file)
    times = [float(t) for t in reader.TimestepValues]
    # Exact comparison: the .pvd's timestep text reads back as the very same double.
    if times != [value for value, _ in folders]:
        fail("PVDReader times %s differ from the time folders %s" %
             (times, [name for _, name in folders]))
    for value, name in folders:
        vtu_file = os.path.join(case_dir, name, "pfem.vtu")
        expected = header_counts(vtu_file)
        if vtk_counts(vtu_file) != expected:
            fail("%s: VTK reads %s points/cells, the header says %s" %
                 (vtu_file, vtk_counts(vtu_file), expected))
        reader.UpdatePipeline(time=value)
        information = reader.GetDataInformation()
        seen = (information.GetNumberOfPoints(), information.GetNumberOfCells())
        if seen != expected:
            fail("time %s: ParaView shows %s points/cells, %s holds %s" %
                 (name, seen, vtu_file, expected))
        arrays = reader.PointData.keys()
        missing = [a for a in REQUIRED_POINT_ARRAYS if a not in arrays]
        if missing:
            fail("time %s: point arrays %s missing (found %s)" % (name, missing, arrays))
        low, high = reader.PointData["material"].GetRange()
        if not (low >= -1 and math.isfinite(high)):
            fail("time %s: material range [%s, %s]; walls are -1, materials >= 0" %
                 (name, low, high))
        print("paraviewSmoke: time %s: %d points, %d cells, arrays %s" %
              (name, seen[0], seen[1], sorted(arrays)))
    return reader, folders


def render(reader, last_time, png_file):
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [800, 600]
    view.ViewTime = last_time
    view.OrientationAxesVisibility = 0
    display = Show(reader, view)
    display.SetRepresentationType("Surface With Edges")
    ColorBy(display, ("POINTS", "material"))
    display.RescaleTransferFunctionToDataRange(True, False)
    view.InteractionMode = "2D"
    ResetCamera(view)
    SaveScreenshot(png_file, view, ImageResolution=[800, 600])


def check_png(png_file):
    if not os.path.isfile(png_file) or os.path.getsize(png_file) == 0:
        fail(png_file + " was not written")
    reader = vtkPNGReader()
    reader.SetFileName(png_file)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    if (width, height) != (800, 600):
        fail("%s is %dx%d, expected 800x600" % (png_file, width, height))
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3]
    background = pixels[0, 0]
    drawn = numpy.any(pixels != background, axis=2)
    colours = len(numpy.unique(pixels.reshape(-1, 3), axis=0))
    rows = numpy.flatnonzero(drawn.any(axis=1))
    columns = numpy.flatnonzero(drawn.any(axis=0))
    extent = max((columns[-1] - columns[0] + 1) / width if columns.size else 0.0,
                 (rows[-1] - rows[0] + 1) / height if rows.size else 0.0)
    print("paraviewSmoke: %s: %.1f%% of the pixels drawn over %.0f%% of the view, %d colours" %
          (png_file, 100 * drawn.mean(), 100 * extent, colours))
    # ResetCamera fits the case's bounding box into the view, so what is drawn must span
    # at least half of its width or height (the walls span the whole case); a blank or
    # background-only image has one colour.
    if extent < 0.5 or colours < 3:
        fail("%s looks blank: drawn over %.0f%% of the view, %d colours" %
             (png_file, 100 * extent, colours))


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: pvpython paraviewSmoke.py <caseDir> <png>")
    case_dir, png_file = sys.argv[1], sys.argv[2]
    case_name = os.path.basename(os.path.normpath(os.path.abspath(case_dir)))
    pvd_file = os.path.join(case_dir, case_name + ".pvd")
    if not os.path.isfile(pvd_file):
        fail(pvd_file + " does not exist")
    reader, folders = check_reading(case_dir, pvd_file)
    render(reader, folders[-1][0], png_file)
    check_png(png_file)
    print("paraviewSmoke: OK")


main()
