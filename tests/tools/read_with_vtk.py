#!/usr/bin/python3
"""Reads simchair's .vtu / .pvd files with VTK's own XML reader (the reader
ParaView uses; Debian package python3-vtk9) and prints what VTK saw, so that
tests can compare it with what simchair meant to write.

    read_with_vtk.py FILE.vtu|FILE.pvd ...

For every data set (a .pvd names its .vtu files, each read in turn) one block:

    dataset <path> points <n> cells <m>
    celltypes <vtk type> <count> ...
    point <array name> <components> <value> <value> ...
    cell <array name> <components> <value> ...
    coordinates <x y z of every point>

Numbers are printed with repr(), i.e. exactly. Any VTK error or warning
while reading (a malformed file, a short array) exits 1 with the message;
a missing python3-vtk9 exits 2.
"""
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

try:
    from vtkmodules.vtkCommonCore import vtkCommand, vtkFileOutputWindow, vtkOutputWindow
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
except ImportError as error:
    print(f"read_with_vtk.py: VTK for Python not found ({error}); Debian package python3-vtk9",
          file=sys.stderr)
    sys.exit(2)


def message_collector(messages):
    """An observer appending the reader's ErrorEvent / WarningEvent texts."""

    @calldata_type(VTK_STRING)
    def collect(caller, event, text):
        messages.append(f"{event}: {text.strip()}")

    return collect


def read_vtu(path):
    reader = vtkXMLUnstructuredGridReader()
    messages = []
    observer = message_collector(messages)
    reader.AddObserver(vtkCommand.ErrorEvent, observer)
    reader.AddObserver(vtkCommand.WarningEvent, observer)
    reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, observer)
    reader.SetFileName(str(path))
    if not reader.CanReadFile(str(path)):
        raise SystemExit(f"read_with_vtk.py: {path}: VTK cannot read it as an unstructured grid")
    reader.Update()
    if messages:
        raise SystemExit(f"read_with_vtk.py: {path}: " + "; ".join(messages))
    grid = reader.GetOutput()
    lines = [f"dataset {path} points {grid.GetNumberOfPoints()} cells {grid.GetNumberOfCells()}"]
    counts = {}
    for c in range(grid.GetNumberOfCells()):
        counts[grid.GetCellType(c)] = counts.get(grid.GetCellType(c), 0) + 1
    lines.append("celltypes " + " ".join(f"{t} {n}" for t, n in sorted(counts.items())))
    for kind, data in (("point", grid.GetPointData()), ("cell", grid.GetCellData())):
        for a in range(data.GetNumberOfArrays()):
            array = data.GetArray(a)
            values = [array.GetComponent(t, k) for t in range(array.GetNumberOfTuples())
                      for k in range(array.GetNumberOfComponents())]
            lines.append(f"{kind} {array.GetName()} {array.GetNumberOfComponents()} "
                         + " ".join(repr(v) for v in values))
    points = grid.GetPoints()
    coordinates = [] if points is None else [repr(x) for p in range(points.GetNumberOfPoints())
                                             for x in points.GetPoint(p)]
    lines.append("coordinates " + " ".join(coordinates))
    return lines


def datasets(path):
    if path.suffix != ".pvd":
        return [path]
    root = ElementTree.parse(path).getroot()
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        raise SystemExit(f"read_with_vtk.py: {path}: not a VTKFile of type Collection")
    files = [path.parent / d.get("file") for d in root.iter("DataSet")]
    if not files:
        raise SystemExit(f"read_with_vtk.py: {path}: the collection names no data set")
    return files


def main(arguments):
    if not arguments:
        raise SystemExit(__doc__)
    # VTK's messages go to the observers, not to a window or stderr.
    vtkOutputWindow.SetInstance(vtkFileOutputWindow())
    vtkOutputWindow.GetInstance().SetFileName("/dev/null")
    for argument in arguments:
        for dataset in datasets(Path(argument)):
            print("\n".join(read_vtu(dataset)))


if __name__ == "__main__":
    main(sys.argv[1:])
