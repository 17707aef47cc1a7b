"""Open pkmfem results in ParaView with a ready view of the deformed leg.

    pvpython postproc/paraview/open_results.py RESULTS_DIR [--load-case Fz] [--set NAME]
                                               [--leg LEG] [--pose N]
                                               [--color displacement|von_mises] [--scale S]
                                               [--screenshot FILE.png] [--state FILE.pvsm]
or, inside the ParaView GUI: View > Python Shell > Run Script (set RESULTS_DIR in the
environment variable PKMFEM_RESULTS).

RESULTS_DIR is either a `pkmfem batch` folder, whose vtk/<set>.pvd (beam legs) and
vtk/<set>.<LEG>.pvd hold one leg per pose of the set (written when the case has
[study.outputs] vtk = true; the time slider scrubs through the poses, --pose picks the one
shown). LEG is the leg's model: beam (fe_beam, <set>.pvd), solid (fe_solid), solid_reduced
(fe_solid_reduced, drawn as the full solid at every solid_reduced_vtk_stride-th pose),
beam_joint_solids and solid_reduced_joint_solids (the same with the joints as solids); by
default the beam leg, or with --color von_mises the first solid one. Or a `pkmfem compare --out` folder, whose
leg_load_cases.pvd holds the leg once per unit load case (the time slider scrubs through the
load cases, --load-case picks the one shown).

The view: beams as tubes of their real outer radius (the largest section_outer_radius_m of
the leg: one tube section in the shipped cases), springs and
rigid platform segments as thin dark lines, solid elements as a surface; the deformed leg
(Warp By Vector with the displacement of one unit load case at the reference node: Fx, Fy,
Fz in 1 N, Mx, My, Mz in 1 N m) over the undeformed leg drawn translucent grey; coloured by
|displacement| (--color displacement, the default) or by the von Mises stress (--color
von_mises: solid legs only; beam legs carry no stress field and stay coloured by
displacement, which the script says); an isometric camera fitted to the leg; the case, set,
pose (index and q), load case, warp scale and convention written on the view; a colour
legend with units. The warp scale defaults to 10 % of the leg's size divided by the largest
displacement of the pose shown.

--screenshot saves the view as a PNG, --state as a ParaView state file (File > Load State in
the GUI, or LoadState in pvpython); with --screenshot alone the state goes beside the PNG
(same name, .pvsm).
"""
import argparse
import csv
import glob
import json
import os
import sys
import textwrap
import xml.etree.ElementTree as ET

# Debian's python3-paraview extracted beside the build (scripts/fetch-paraview-python.sh):
# its site-packages must come before python3-vtk9's, which pvpython puts first.
_site = os.environ.get("PKMFEM_PARAVIEW_SITE")
if _site:
    sys.path.insert(0, _site)

from paraview.simple import (  # noqa: E402  (pvpython provides paraview.simple)
    ColorBy, ExtractSurface, GetActiveViewOrCreate, GetAnimationScene,
    GetColorTransferFunction, GetDisplayProperties, GetScalarBar, GetSources, OpenDataFile, PythonAnnotation, Render, SaveScreenshot,
    SaveState, Show, Text, Threshold, Tube, WarpByVector)

LOAD_CASES = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
LOAD_TEXT = {"Fx": "force Fx = 1 N", "Fy": "force Fy = 1 N", "Fz": "force Fz = 1 N",
             "Mx": "moment Mx = 1 N m", "My": "moment My = 1 N m", "Mz": "moment Mz = 1 N m"}
# element_kind cell values written by postproc/leg_vtk.cpp.
BEAM, SPRING, RIGID, SOLID = 0, 1, 2, 3
IMAGE_SIZE = [1200, 900]
INK = [0.1, 0.1, 0.1]           # text and legend colour on the white background
GHOST = [0.55, 0.55, 0.6]       # undeformed leg
CONNECTOR = [0.2, 0.2, 0.2]     # springs and rigid segments of the deformed leg
ISO_DIRECTION = [-1.0, -1.0, 1.0]  # camera position relative to the focal point; z is up
FREE_FRAME = ((0.02, 0.86), (0.07, 0.87))  # (x, y) range of the image the leg is fitted into


class Leg:
    """One .pvd of the results folder and what the view shows of it."""

    def __init__(self, pvd, origin, title, steps, step, field, load_case, labels):
        self.pvd = pvd              # path of the .pvd
        self.origin = origin        # "batch" or "compare"
        self.title = title          # first line of the text: case, set, leg kind
        self.steps = steps          # [(timestep value, dataset name, file)] of the .pvd
        self.step = step            # index into steps of the one shown
        self.field = field          # displacement array warped
        self.load_case = load_case  # load case shown
        self.labels = labels        # per step: the line saying which pose / load case it is


def pvd_steps(pvd):
    """[(timestep, name, file)] of a .pvd collection, in file order."""
    root = ET.parse(pvd).getroot()
    return [(float(d.get("timestep", i)), d.get("name", ""), d.get("file", ""))
            for i, d in enumerate(root.iter("DataSet"))]


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def pose_rows(results_dir):
    """Rows of the batch's results.csv by pose key (the .vtu file name's stem)."""
    try:
        with open(os.path.join(results_dir, "results.csv"), newline="") as f:
            return {row["key"]: row for row in csv.DictReader(f)}
    except (OSError, KeyError):
        return {}


def pose_label(index, count, row):
    """'pose 3 (of 0 to 14) ...: q1 = ... deg, ...' from the batch's results.csv row of that pose."""
    label = f"pose {index} (of 0 to {count - 1})"
    if row:
        q = ", ".join(f"{name.split('_')[0]} = {float(row[name]):.4g} {name.split('_')[1]}"
                      for name in ("q1_deg", "q2_deg", "q3_mm") if row.get(name))
        label += f" (configuration {row.get('configuration', '?')}): {q}"
    return label


# The leg variants of a batch folder's .pvd files (batch::vtk_variant), and the solid ones
# (those with a stress field).
LEGS = ("beam", "solid", "solid_reduced", "beam_joint_solids", "solid_reduced_joint_solids")
SOLID_LEGS = ("solid", "solid_reduced", "solid_reduced_joint_solids")


def leg_of(pvd):
    """The leg of a batch .pvd: <set>.pvd is the beam leg, <set>.<leg>.pvd another (set names have no dot)."""
    parts = os.path.basename(pvd)[: -len(".pvd")].split(".", 1)
    return parts[1] if len(parts) == 2 else "beam"


def batch_legs(results, set_name):
    """{leg: .pvd} of the chosen pose set of a batch folder (the first set by default)."""
    pvds = sorted(p for p in glob.glob(os.path.join(results, "vtk", "*.pvd")) if leg_of(p) in LEGS)
    sets = sorted({os.path.basename(p).split(".")[0] for p in pvds})
    if not sets:
        return None, {}
    name = set_name or sets[0]
    if len(sets) > 1 and not set_name:
        print(f"open_results.py: showing set {name}; the folder also has {', '.join(sets[1:])} (--set)")
    return name, {leg_of(p): p for p in pvds if os.path.basename(p).split(".")[0] == name}


def choose_pvd(name, found, leg, color):
    """One leg per view: --leg, else the first solid one for von Mises colouring, else the beam one."""
    if leg is not None and leg not in found:
        sys.exit(f"open_results.py: --leg {leg}: set {name} has no {leg} legs (it has {', '.join(sorted(found))})")
    solids = [g for g in SOLID_LEGS if g in found]
    want = leg or (solids[0] if color == "von_mises" and solids else "beam")
    pick = want if want in found else next(g for g in LEGS if g in found)
    others = [g for g in LEGS if g in found and g != pick]
    if others:
        print(f"open_results.py: showing the {pick} legs; also {', '.join(others)} (--leg)")
    return found[pick], pick


def open_batch(a):
    """The Leg to show from a `pkmfem batch` folder."""
    name, found = batch_legs(a.results, a.set)
    if not found:
        return None
    pvd, kind = choose_pvd(name, found, a.leg, a.color)
    steps = pvd_steps(pvd)
    if not 0 <= a.pose < len(steps):
        sys.exit(f"open_results.py: --pose {a.pose}: {pvd} has poses 0 to {len(steps) - 1}")
    rows = pose_rows(a.results)
    labels = [pose_label(i, len(steps), rows.get(os.path.basename(f).split(".")[0]))
              for i, (_, _, f) in enumerate(steps)]
    case = read_json(os.path.join(a.results, "study.json")).get("case_name", os.path.basename(a.results))
    title = f"{case}: pose set {name}, {kind} leg (pkmfem batch)"
    return Leg(pvd, "batch", title, steps, a.pose, f"displacement_m_{a.load_case}", a.load_case, labels)


def open_compare(a):
    """The Leg to show from a `pkmfem compare --out` folder (one step per load case)."""
    pvd = os.path.join(a.results, "leg_load_cases.pvd")
    if not os.path.isfile(pvd):
        return None
    steps = pvd_steps(pvd)
    names = [n for _, n, _ in steps]
    if a.load_case not in names:
        sys.exit(f"open_results.py: {pvd} has no load case {a.load_case} (has {names})")
    info = read_json(os.path.join(a.results, "comparison.json"))
    case = info.get("case", {}).get("name", os.path.basename(a.results))
    kind = "solid" if "solid" in info.get("fe_model", "") else "beam"
    title = f"{case}: {info.get('pose', 'one pose')}, {kind} leg (pkmfem compare)"
    labels = [f"load case {n}: {LOAD_TEXT.get(n, n)} at the reference node" for n in names]
    return Leg(pvd, "compare", title, steps, names.index(a.load_case), "displacement_m", a.load_case, labels)


def kind_range(reader):
    """(lowest, highest) element_kind of the leg."""
    if "element_kind" not in reader.CellData.keys():
        return BEAM, BEAM
    lo, hi = reader.CellData["element_kind"].GetRange()
    return int(lo), int(hi)


def of_kind(source, lo, hi):
    """The cells whose element_kind is in [lo, hi], as polygonal data (what Tube needs)."""
    t = Threshold(Input=source, Scalars=["CELLS", "element_kind"], ThresholdMethod="Between")
    # After Scalars: setting it resets the range to the array's data range.
    t.LowerThreshold = lo
    t.UpperThreshold = hi
    return ExtractSurface(Input=t)


def warped(source, leg, scale):
    return WarpByVector(Input=source, Vectors=["POINTS", leg.field], ScaleFactor=scale)


def tube(source, radius, capped):
    """Tubes of the beams' outer radius around the beam centrelines. Each element is a tube of
    its own: capping them shows their ends as rings through a translucent tube."""
    return Tube(Input=source, Radius=radius, NumberofSides=24, Capping=int(capped))


def beam_radius(reader):
    """The largest section_outer_radius_m of the leg's beams (one section in the shipped cases).
    A radius per cell would need Cell Data to Point Data, which crashes in ParaView 5.11 on
    these line cells."""
    if "section_outer_radius_m" not in reader.CellData.keys():
        return 0.0
    return reader.CellData["section_outer_radius_m"].GetRange()[1]


def show_ghost(source, view, opacity):
    d = Show(source, view)
    d.ColorArrayName = ["POINTS", ""]
    d.AmbientColor = d.DiffuseColor = GHOST
    d.Opacity = opacity
    return d


def show_connectors(source, view, ghost):
    """Springs and rigid segments: lines a few pixels wide, springs to ground as dots."""
    d = show_ghost(source, view, 0.35) if ghost else Show(source, view)
    if not ghost:
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = CONNECTOR
    d.LineWidth = 2.0 if ghost else 3.0
    d.PointSize = 6.0 if ghost else 9.0
    d.RenderLinesAsTubes = 1
    d.RenderPointsAsSpheres = 1


def build_pipeline(reader, leg, scale, view):
    """Ghost and deformed leg, by element kind; returns the displays to colour and the
    points of all that is drawn."""
    lo, hi = kind_range(reader)
    coloured = []
    radius = beam_radius(reader)
    if lo <= BEAM <= hi and radius > 0:
        beams = of_kind(reader, BEAM, BEAM)
        show_ghost(tube(beams, radius, False), view, 0.3)
        coloured.append(Show(tube(warped(beams, leg, scale), radius, True), view))
    if lo <= RIGID and hi >= SPRING:
        connectors = of_kind(reader, SPRING, RIGID)
        show_connectors(connectors, view, ghost=True)
        show_connectors(warped(connectors, leg, scale), view, ghost=False)
    if hi >= SOLID:
        solids = of_kind(reader, SOLID, SOLID)
        show_ghost(solids, view, 0.2)
        coloured.append(Show(warped(solids, leg, scale), view))
    return coloured, drawn_points(view)


def drawn_points(view):
    """The points of all visible 3D displays of the view, as an (n, 3) array."""
    from paraview import servermanager
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy
    chunks = [numpy.zeros((0, 3))]
    for source in GetSources().values():
        d = GetDisplayProperties(source, view)
        if not d.Visibility or not hasattr(d, "Representation"):
            continue
        data = servermanager.Fetch(source)
        if data is not None and data.IsA("vtkPointSet") and data.GetNumberOfPoints():
            chunks.append(vtk_to_numpy(data.GetPoints().GetData()))
    return numpy.concatenate(chunks)


def colour_by(displays, reader, leg, a, view):
    """Colour the deformed leg and label its legend with the quantity and unit."""
    colour, title = leg.field, "|displacement| (m)"
    if a.color == "von_mises":
        wanted = leg.field.replace("displacement_m", "von_mises_Pa")
        if wanted in reader.PointData.keys():
            colour, title = wanted, "von Mises stress (Pa)"
        else:
            print(f"{leg.pvd}: no {wanted} (a beam leg): coloured by {leg.field}")
    for i, d in enumerate(displays):
        d.Specular = 0.3  # highlights show the tubes round
        ColorBy(d, ("POINTS", colour, "Magnitude") if colour == leg.field else ("POINTS", colour))
        d.RescaleTransferFunctionToDataRange(i > 0, True)
        d.SetScalarBarVisibility(view, True)
    GetColorTransferFunction(colour).ApplyPreset("Viridis (matplotlib)", True)
    # A compare folder's time steps are the load cases: its legend must not name one.
    style_legend(GetScalarBar(GetColorTransferFunction(colour), view),
                 f"{title}, load case {leg.load_case}" if leg.origin == "batch" else title)
    return colour


def style_legend(bar, title):
    bar.Title = title
    bar.ComponentTitle = ""
    bar.WindowLocation = "Lower Right Corner"
    bar.TitleColor = bar.LabelColor = INK
    bar.TitleFontSize = 18
    bar.LabelFontSize = 16
    bar.ScalarBarLength = 0.4
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = "%-#.2g"
    bar.RangeLabelFormat = "%-#.3g"


def show_text(view, text, location, size, bold=False):
    d = Show(text, view)
    d.WindowLocation = location
    d.FontSize = size
    d.Color = INK
    d.Bold = int(bold)
    d.Justification = "Left"
    return d


def write_labels(reader, leg, scale, convention, view):
    """The static description (case, set, warp scale, convention) and the per-step line
    (pose and q, or load case), which follows the time slider."""
    lines = [leg.title]
    if leg.origin == "batch":
        lines.append(f"load case {leg.load_case}: {LOAD_TEXT[leg.load_case]} at the reference node")
    lines.append(f"deformation x {scale:.3g} (warp {leg.field}); undeformed leg in grey")
    lines += textwrap.wrap(f"convention: {convention}", 120) if convention else []
    show_text(view, Text(Text="\n".join(lines)), "Upper Left Corner", 15)
    step = PythonAnnotation(Input=reader, ArrayAssociation="Field Data")
    step.Expression = f"{leg.labels!r}[t_index] if t_index < {len(leg.labels)} else ''"
    show_text(view, step, "Lower Center", 18, bold=True)


def field_string(reader, name):
    """A string field-data array of the leg (e.g. convention), or ''."""
    from paraview import servermanager
    data = servermanager.Fetch(reader)
    if data is not None and data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    arr = data.GetFieldData().GetAbstractArray(name) if data is not None else None
    return arr.GetValue(0) if arr is not None and arr.IsA("vtkStringArray") and arr.GetNumberOfValues() else ""


def warp_scale(reader, leg, a):
    """--scale, else 10 % of the leg's size over the largest displacement of the step shown."""
    b = reader.GetDataInformation().GetBounds()
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4]) or 1.0
    if a.scale is not None:
        return a.scale
    if leg.field not in reader.PointData.keys():
        sys.exit(f"open_results.py: {leg.pvd} has no point array {leg.field}")
    umax = reader.PointData[leg.field].GetRange(-1)[1]
    return 0.1 * size / umax if umax > 0 else 1.0


def style_view(view):
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 1
    view.OrientationAxesLabelColor = INK
    view.ViewSize = IMAGE_SIZE


def fit_isometric_camera(view, points):
    """Look at the leg along ISO_DIRECTION with z up, in parallel projection, and fit the
    drawn points into the part of the frame left free by the text (top, bottom) and the legend
    (right)."""
    import numpy
    back = numpy.array(ISO_DIRECTION) / numpy.linalg.norm(ISO_DIRECTION)
    up = numpy.array([0.0, 0.0, 1.0]) - back[2] * back
    up /= numpy.linalg.norm(up)
    right = numpy.cross(up, back)
    sx, sy = points @ right, points @ up
    (x0, x1), (y0, y1) = FREE_FRAME
    aspect = IMAGE_SIZE[0] / IMAGE_SIZE[1]
    half_height = max(numpy.ptp(sy) / 2 / (y1 - y0), numpy.ptp(sx) / 2 / (x1 - x0) / aspect)
    # The frame's centre in screen coordinates (world units) that puts the points' centre at
    # the free part's centre.
    cx = (sx.max() + sx.min()) / 2 - (x0 + x1 - 1) * half_height * aspect
    cy = (sy.max() + sy.min()) / 2 - (y0 + y1 - 1) * half_height
    focal = cx * right + cy * up + (points.mean(axis=0) @ back) * back
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = list(focal)
    view.CameraPosition = list(focal + 4.0 * half_height * back)
    view.CameraViewUp = list(up)
    view.CameraParallelScale = half_height


def go_to_step(reader, leg, view):
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    t = leg.steps[leg.step][0]
    scene.AnimationTime = t
    view.ViewTime = t
    reader.UpdatePipeline(t)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results", nargs="?", default=os.environ.get("PKMFEM_RESULTS", "."))
    p.add_argument("--load-case", default="Fz", choices=LOAD_CASES)
    p.add_argument("--set", default=None, help="pose set name (default: the first of the folder)")
    p.add_argument("--leg", default=None, choices=LEGS, help="which leg, when the set has several")
    p.add_argument("--pose", type=int, default=0, help="index of the pose shown (batch folders)")
    p.add_argument("--color", default="displacement", choices=["displacement", "von_mises"])
    p.add_argument("--scale", type=float, default=None, help="warp scale factor (default: automatic)")
    p.add_argument("--screenshot", default=None, help="save the view to this PNG")
    p.add_argument("--state", default=None, help="save the view as this ParaView state (.pvsm)")
    a = p.parse_args(argv)

    leg = open_batch(a) or open_compare(a)
    if leg is None:
        sys.exit(f"open_results.py: {a.results} has neither vtk/<set>.pvd (pkmfem batch with "
                 f"[study.outputs] vtk = true) nor leg_load_cases.pvd (pkmfem compare --out)")
    view = GetActiveViewOrCreate("RenderView")
    style_view(view)
    reader = OpenDataFile(leg.pvd)
    go_to_step(reader, leg, view)
    scale = warp_scale(reader, leg, a)
    displays, points = build_pipeline(reader, leg, scale, view)
    colour = colour_by(displays, reader, leg, a, view)
    write_labels(reader, leg, scale, field_string(reader, "convention"), view)
    print(f"{leg.pvd}: warp {leg.field} x {scale:.4g}, coloured by {colour}; {leg.labels[leg.step]}")
    Render(view)  # the first Render resets the camera: fit it afterwards
    fit_isometric_camera(view, points)
    Render(view)
    if a.screenshot:
        SaveScreenshot(a.screenshot, view, ImageResolution=IMAGE_SIZE)
    state = a.state or (os.path.splitext(a.screenshot)[0] + ".pvsm" if a.screenshot else None)
    if state:
        SaveState(state)
        print(f"{state}: ParaView state of the view")


if __name__ == "__main__" or "paraview" in sys.modules:
    main(sys.argv[1:] if __name__ == "__main__" else [])
