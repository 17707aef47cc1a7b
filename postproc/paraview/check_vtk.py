"""Check that ParaView itself opens pkmfem's VTK output and warps it correctly.

    pvpython postproc/paraview/check_vtk.py FILE.pvd --field NAME [--field NAME ...]
                                            [--cell-field NAME ...] [--screenshot OUT.png]

For every time step of the .pvd collection (the six unit load cases of `pkmfem compare`, or
the poses of a `pkmfem batch` sweep) it checks, through ParaView's own PVD reader and
filters (not VTK's XML reader, which the C++ tests already use):
  * every named point array (--field) and cell array (--cell-field) is present, with
    3 components for the vector fields warped below;
  * Warp By Vector with the first --field and scale s moves every point by exactly s * u
    (max |x_warped - x - s u| <= 1e-9 of the leg's size), and the displacement is not zero;
  * the warped leg renders: the screenshot of the last step has more than a handful of
    distinct colours (not an empty or uniform view).
Exits 1 with a message naming the file, the step and what is wrong. Prints one line per step.
pvpython from Debian's python3-paraview (scripts/fetch-paraview-python.sh puts it beside the
build; PKMFEM_PARAVIEW_SITE names its site-packages, which must come before python3-vtk9's).
"""
import argparse
import os
import sys

_site = os.environ.get("PKMFEM_PARAVIEW_SITE")
if _site:
    sys.path.insert(0, _site)

from paraview import servermanager  # noqa: E402
from paraview.simple import (  # noqa: E402
    ColorBy, GetActiveCamera, GetActiveViewOrCreate, OpenDataFile, Render, ResetCamera, SaveScreenshot, Show,
    WarpByVector)
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402


def fail(msg):
    print(f"check_vtk.py: {msg}", file=sys.stderr)
    sys.exit(1)


def fetch(proxy, t):
    proxy.UpdatePipeline(t)
    data = servermanager.Fetch(proxy)
    if data is None:
        fail(f"ParaView returned no data at time {t}")
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return dsa.WrapDataObject(data)


def distinct_colours(png):
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = dsa.WrapDataObject(r.GetOutput())
    pixels = img.PointData[0]
    return len({tuple(p[:3]) for p in pixels[::7]})


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("pvd")
    p.add_argument("--field", action="append", required=True, help="point array; the first is warped")
    p.add_argument("--cell-field", action="append", default=[])
    p.add_argument("--scale", type=float, default=None, help="warp scale (default: 10 %% of size / max |u|)")
    p.add_argument("--screenshot", default=None)
    a = p.parse_args(argv)

    if not os.path.isfile(a.pvd):
        fail(f"{a.pvd}: no such file")
    reader = OpenDataFile(a.pvd)
    if reader is None:
        fail(f"{a.pvd}: ParaView has no reader for it")
    steps = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    warp_field = a.field[0]
    warp = WarpByVector(Input=reader)
    warp.Vectors = ["POINTS", warp_field]
    view = GetActiveViewOrCreate("RenderView")
    for t in steps:
        d = fetch(reader, t)
        where = f"{a.pvd} at time {t}"
        for name in a.field:
            if name not in d.PointData.keys():
                fail(f"{where}: point array {name} missing (has {list(d.PointData.keys())})")
        for name in a.cell_field:
            if name not in d.CellData.keys():
                fail(f"{where}: cell array {name} missing (has {list(d.CellData.keys())})")
        u = d.PointData[warp_field]
        if u.shape[1] != 3:
            fail(f"{where}: {warp_field} has {u.shape[1]} components, expected 3")
        x = d.Points
        size = float(max(x.max(axis=0) - x.min(axis=0)))
        umax = float(abs(u).max())
        if not umax > 0.0:
            fail(f"{where}: {warp_field} is zero everywhere")
        s = a.scale if a.scale is not None else 0.1 * size / umax
        warp.ScaleFactor = s
        w = fetch(warp, t)
        err = float(abs(w.Points - (x + s * u)).max())
        if err > 1e-9 * size:
            fail(f"{where}: Warp By Vector moved points by s*u with error {err:.3g} m (size {size:.3g} m)")
        print(f"{where}: {d.GetNumberOfPoints()} points, {d.GetNumberOfCells()} cells, max |{warp_field}| "
              f"{umax:.4g}, warp x {s:.4g} exact to {err:.2g} m")
    if a.screenshot:
        shown = Show(warp, view)
        ColorBy(shown, ("POINTS", warp_field, "Magnitude"))
        ResetCamera(view)
        camera = GetActiveCamera()
        camera.Elevation(-60)  # oblique: the links rise along z
        camera.Azimuth(30)
        ResetCamera(view)
        Render(view)
        SaveScreenshot(a.screenshot, view, ImageResolution=[800, 600])
        n = distinct_colours(a.screenshot)
        if n < 8:
            fail(f"{a.screenshot}: the rendered view has {n} distinct colours: nothing drawn")
        print(f"{a.screenshot}: {n} distinct colours")


if __name__ == "__main__":
    main(sys.argv[1:])
