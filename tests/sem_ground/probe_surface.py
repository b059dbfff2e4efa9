# Reads a surface.pvd the way ParaView does (each XML DataSet entry's .vtu read relative to the .pvd with
# vtkXMLUnstructuredGridReader) and samples every snapshot at given points with vtkProbeFilter (what
# ParaView's "Probe Location" shows: the value interpolated in the cell that contains the point).
#   python3 probe_surface.py surface.pvd NAME X Y Z [NAME X Y Z ...]
# Prints, one item a line, floats as repr() (exact):
#   snapshot TIME_S POINTS CELLS
#   probe NAME VALID DISTANCE_TO_NEAREST_POINT_M UX UY UZ VX VY VZ
# and "zrange ZMIN ZMAX" of the first snapshot's points. Exit status 1 if VTK reported an error or warning.
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonDataModel import vtkPointLocator
from vtkmodules.vtkFiltersCore import vtkProbeFilter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

errors = []


def watch(obj):
    obj.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    obj.AddObserver(vtkCommand.WarningEvent, lambda o, e: errors.append(e))


pvd = sys.argv[1]
names = sys.argv[2::4]
xyz = [tuple(float(v) for v in sys.argv[3 + 4 * i:6 + 4 * i]) for i in range(len(names))]
probe_points = vtkPoints()
for p in xyz:
    probe_points.InsertNextPoint(p)
probe_input = vtkPolyData()
probe_input.SetPoints(probe_points)

out = []
root = ET.parse(pvd).getroot()
for k, d in enumerate(root.find("Collection").findall("DataSet")):
    r = vtkXMLUnstructuredGridReader()
    watch(r)
    r.SetFileName(os.path.join(os.path.dirname(pvd), d.get("file")))
    r.Update()
    grid = r.GetOutput()
    out.append("snapshot %s %d %d" % (repr(float(d.get("timestep"))), grid.GetNumberOfPoints(), grid.GetNumberOfCells()))
    if k == 0:
        b = grid.GetBounds()
        out.append("zrange %s %s" % (repr(b[4]), repr(b[5])))
    locator = vtkPointLocator()
    locator.SetDataSet(grid)
    locator.BuildLocator()
    probe = vtkProbeFilter()
    watch(probe)
    probe.SetInputData(probe_input)
    probe.SetSourceData(grid)
    probe.Update()
    pd = probe.GetOutput().GetPointData()
    valid, u, v = pd.GetArray("vtkValidPointMask"), pd.GetArray("displacement_m"), pd.GetArray("velocity_m_s")
    for i, name in enumerate(names):
        near = grid.GetPoint(locator.FindClosestPoint(xyz[i]))
        dist = sum((a - b) ** 2 for a, b in zip(near, xyz[i])) ** 0.5
        vals = [u.GetComponent(i, c) for c in range(3)] + [v.GetComponent(i, c) for c in range(3)]
        out.append("probe %s %d %s " % (name, int(valid.GetTuple1(i)), repr(dist)) + " ".join(repr(x) for x in vals))
print("\n".join(out))
if errors:
    print("VTK errors: %s" % errors, file=sys.stderr)
    sys.exit(1)
