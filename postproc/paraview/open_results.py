"""Open a pkmfem batch results folder in ParaView with a ready view.

    pvpython postproc/paraview/open_results.py RESULTS_DIR [--load-case Fz] [--set NAME]
                                               [--color displacement|von_mises] [--scale S]
                                               [--screenshot FILE.png]
or, inside the ParaView GUI: View > Python Shell > Run Script (set RESULTS_DIR below or in
the environment variable PKMFEM_RESULTS).

It opens RESULTS_DIR/vtk/<set>.pvd (the beam legs) and <set>.solid.pvd (the solid legs,
when the study ran fe_solid), written by `pkmfem batch` when the case has
[study.outputs] vtk = true: one leg per pose of the set, so the time slider scrubs through
the poses. The leg is shown deformed (Warp By Vector with the displacement of one unit load
case at the reference node, displacement_m_<case>; Fx, Fy, Fz in 1 N, Mx, My, Mz in 1 N m),
coloured by the magnitude of that displacement (--color displacement, the default) or by the
von Mises stress of that load case (--color von_mises, von_mises_Pa_<case>: solid legs
only), over the undeformed leg in grey. The warp scale defaults to 10 % of the leg's size
divided by the largest displacement of the first pose. Beam legs carry no stress field: with
--color von_mises they are coloured by displacement (and the script says so); colour them by
the section forces (axial_force_N_<case>, bending_moment_N_m_<case>) from the Coloring menu.
"""
import argparse
import glob
import os
import sys

# Debian's python3-paraview extracted beside the build (scripts/fetch-paraview-python.sh):
# its site-packages must come before python3-vtk9's, which pvpython puts first.
_site = os.environ.get("PKMFEM_PARAVIEW_SITE")
if _site:
    sys.path.insert(0, _site)

from paraview.simple import (  # noqa: F401  (pvpython provides paraview.simple)
    ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction, OpenDataFile, Render, ResetCamera,
    SaveScreenshot, Show, WarpByVector)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results", nargs="?", default=os.environ.get("PKMFEM_RESULTS", "."))
    p.add_argument("--load-case", default="Fz", choices=["Fx", "Fy", "Fz", "Mx", "My", "Mz"])
    p.add_argument("--set", default=None, help="pose set name (default: every .pvd of the folder)")
    p.add_argument("--color", default="displacement", choices=["displacement", "von_mises"])
    p.add_argument("--scale", type=float, default=None, help="warp scale factor (default: automatic)")
    p.add_argument("--screenshot", default=None, help="save the view to this PNG and exit")
    a = p.parse_args(argv)

    pattern = os.path.join(a.results, "vtk", (a.set or "*") + ".pvd")
    files = sorted(glob.glob(pattern))
    if a.set:
        files += sorted(glob.glob(os.path.join(a.results, "vtk", a.set + ".solid.pvd")))
    if not files:
        sys.exit(f"open_results.py: no {pattern}: run pkmfem batch with [study.outputs] vtk = true")
    field = f"displacement_m_{a.load_case}"
    view = GetActiveViewOrCreate("RenderView")
    for f in files:
        reader = OpenDataFile(f)
        reader.UpdatePipeline()
        undeformed = Show(reader, view)
        undeformed.DiffuseColor = [0.7, 0.7, 0.7]
        undeformed.Opacity = 0.3
        info = reader.GetDataInformation()
        b = info.GetBounds()
        size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4]) or 1.0
        rng = reader.PointData[field].GetRange(-1) if field in reader.PointData.keys() else (0.0, 0.0)
        scale = a.scale if a.scale is not None else (0.1 * size / rng[1] if rng[1] > 0 else 1.0)
        warp = WarpByVector(Input=reader)
        warp.Vectors = ["POINTS", field]
        warp.ScaleFactor = scale
        shown = Show(warp, view)
        shown.LineWidth = 3.0
        colour = field
        if a.color == "von_mises":
            colour = f"von_mises_Pa_{a.load_case}"
            if colour not in reader.PointData.keys():
                print(f"{f}: no {colour} (a beam leg): coloured by {field}")
                colour = field
        if colour == field:
            ColorBy(shown, ("POINTS", field, "Magnitude"))
        else:
            ColorBy(shown, ("POINTS", colour))
        shown.RescaleTransferFunctionToDataRange(True, False)
        shown.SetScalarBarVisibility(view, True)
        GetColorTransferFunction(colour).ApplyPreset("Viridis (matplotlib)", True)
        print(f"{f}: warp {field} x {scale:.4g}, coloured by {colour}")
    GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    ResetCamera(view)
    Render(view)
    if a.screenshot:
        SaveScreenshot(a.screenshot, view, ImageResolution=[1200, 900])


if __name__ == "__main__" or "paraview" in sys.modules:
    main(sys.argv[1:] if __name__ == "__main__" else [])
