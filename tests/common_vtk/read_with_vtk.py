# Reads a .vtu with VTK's own reader (vtkXMLUnstructuredGridReader), a .pvtu with its parallel reader
# (vtkXMLPUnstructuredGridReader: the pieces as one grid), or a .pvd the way ParaView's
# vtkPVDReader does (XML DataSet entries, each file read relative to the .pvd), and prints what VTK
# found, one item a line, floats as repr() (exact); test_vtk_reader.cpp compares them with what it
# wrote. vtkCellSizeFilter gives each cell's length/area/volume (VTK's own integration).
# Exit status 1 if VTK reported any error or warning.
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader, vtkXMLUnstructuredGridReader

errors = []


def watch(obj):
    obj.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    obj.AddObserver(vtkCommand.WarningEvent, lambda o, e: errors.append(e))


def dump_grid(grid, out):
    out.append("points %d" % grid.GetNumberOfPoints())
    out.append("cells %d" % grid.GetNumberOfCells())
    out.append("types " + " ".join(str(grid.GetCellType(c)) for c in range(grid.GetNumberOfCells())))
    pts = grid.GetPoints()
    out.append("coordinates_m 3 " + " ".join(repr(v) for p in range(grid.GetNumberOfPoints()) for v in pts.GetPoint(p)))
    for where, data in (("point", grid.GetPointData()), ("cell", grid.GetCellData())):
        for i in range(data.GetNumberOfArrays()):
            a = data.GetArray(i)
            n, m = a.GetNumberOfTuples(), a.GetNumberOfComponents()
            vals = [a.GetComponent(t, c) for t in range(n) for c in range(m)]
            out.append("%s_%s %d " % (where, a.GetName(), a.GetNumberOfComponents()) + " ".join(repr(v) for v in vals))
    size = vtkCellSizeFilter()
    watch(size)
    size.SetInputData(grid)
    size.Update()
    s = size.GetOutput().GetCellData()
    for name in ("Length", "Area", "Volume"):
        a = s.GetArray(name)
        out.append("size_" + name + " 1 " + " ".join(repr(a.GetValue(c)) for c in range(a.GetNumberOfTuples())))


out = []
def read_vtu(path):
    r = vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") else vtkXMLUnstructuredGridReader()
    watch(r)
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


if sys.argv[1].endswith(".pvd"):
    root = ET.parse(sys.argv[1]).getroot()
    sets = root.find("Collection").findall("DataSet")
    out.append("timesteps %d" % len(sets))
    for d in sets:
        grid = read_vtu(os.path.join(os.path.dirname(sys.argv[1]), d.get("file")))
        out.append("timestep_s %s %d" % (repr(float(d.get("timestep"))), grid.GetNumberOfPoints()))
else:
    dump_grid(read_vtu(sys.argv[1]), out)
print("\n".join(out))
if errors:
    print("VTK errors: %s" % errors, file=sys.stderr)
    sys.exit(1)
