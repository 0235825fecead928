"""ParaView's three XDMF readers (XDMF 2 "XDMFReader", Xdmf3 "Xdmf3ReaderS" and "Xdmf3ReaderT")
on one particle index: each must load the same points, vertex cells and point fields with the same
component counts (velocity 3 in 2D too), at the last output. Run by check_render.sh under
pvpython. usage: pvpython xdmf_readers.py PARTICLES.xmf; exit status 1 on a difference."""
import sys

from paraview import servermanager as sm
from paraview import simple as pv

index = sys.argv[1]
seen = {}
for name in ("XDMFReader", "Xdmf3ReaderS", "Xdmf3ReaderT"):
    make = getattr(pv, name)
    reader = make(FileNames=[index]) if name == "XDMFReader" else make(FileName=[index])
    reader.UpdatePipelineInformation()
    reader.UpdatePipeline(reader.TimestepValues[-1])
    data = sm.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    pd = data.GetPointData()
    arrays = {pd.GetArrayName(i): pd.GetArray(i).GetNumberOfComponents()
              for i in range(pd.GetNumberOfArrays())}
    seen[name] = (data.GetNumberOfPoints(), data.GetNumberOfCells(), arrays)
    print(name, seen[name])
first = seen["XDMFReader"]
bad = [n for n, s in seen.items() if s != first]
if bad or first[2].get("velocity") != 3 or first[1] != first[0]:
    print("xdmf_readers.py: the readers differ, or velocity is not 3 components, or not one cell "
          "per point", file=sys.stderr)
    sys.exit(1)
