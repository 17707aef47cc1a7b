"""Check that a ParaView state saved by open_results.py loads back and shows the same view.

    pvpython postproc/paraview/check_state.py NAME.pvsm [NAME.pvsm ...]

For each state, in a fresh ParaView session (the first one, then ResetSession): LoadState, then
  * the state holds the view open_results.py builds: a render view with a Tube filter (beam
    legs) or a Warp By Vector of the solid surface, a Text source with the description and a
    visible colour legend whose title names a unit;
  * the view renders: its screenshot NAME_reloaded.png has more than a handful of distinct
    colours;
  * when NAME.png is there (the screenshot open_results.py saved with the state), the two
    images agree: at most 1 % of the pixels differ by more than 32 in a colour channel.
One pvpython for all the states: each start of pvpython costs seconds.
Exits 1 with a message naming the state and what is wrong; prints one line per state.
"""
import argparse
import os
import sys

_site = os.environ.get("PKMFEM_PARAVIEW_SITE")
if _site:
    sys.path.insert(0, _site)

from paraview import servermanager  # noqa: E402
from paraview.simple import GetRenderViews, GetSources, LoadState, ResetSession, SaveScreenshot  # noqa: E402

IMAGE_SIZE = [1200, 900]  # as open_results.py saves its screenshot


def fail(msg):
    print(f"check_state.py: {msg}", file=sys.stderr)
    sys.exit(1)


def png_pixels(path):
    """(width, height, pixels as an (n, 3) array) of a PNG."""
    from vtkmodules.numpy_interface import dataset_adapter as dsa
    from vtkmodules.vtkIOImage import vtkPNGReader
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    dims = r.GetOutput().GetDimensions()
    return dims[0], dims[1], dsa.WrapDataObject(r.GetOutput()).PointData[0][:, :3].astype(int)


def check_pipeline(state):
    """The proxies open_results.py creates are in the loaded state."""
    kinds = {s.GetXMLName() for s in GetSources().values()}
    if not kinds & {"TubeFilter", "WarpVector"}:
        fail(f"{state}: no Tube or Warp By Vector filter in the state (has {sorted(kinds)})")
    texts = [s for s in GetSources().values() if s.GetXMLName() == "TextSource"]
    if not texts or not texts[0].Text:
        fail(f"{state}: no Text source with the view's description")
    views = GetRenderViews()
    if not views:
        fail(f"{state}: no render view")
    bars = [r for r in views[0].Representations if r.GetXMLName() == "ScalarBarWidgetRepresentation" and r.Visibility]
    if not bars or "(" not in bars[0].Title:
        fail(f"{state}: no visible colour legend with a unit in its title")
    return views[0], texts[0].Text.splitlines()[0], bars[0].Title


def compare_images(state, shot, reference):
    w, h, a = png_pixels(shot)
    rw, rh, b = png_pixels(reference)
    if (w, h) != (rw, rh):
        fail(f"{state}: screenshot {w}x{h} but the reference {reference} is {rw}x{rh}")
    differing = float((abs(a - b).max(axis=1) > 32).mean())
    if differing > 0.01:
        fail(f"{state}: the reloaded view differs from {reference} in {100 * differing:.2f} % of the pixels")
    return differing


def check_state(state):
    """Load one state, render it and compare with the screenshot saved beside it."""
    if not os.path.isfile(state):
        fail(f"{state}: no such file")
    stem = os.path.splitext(state)[0]
    shot, reference = stem + "_reloaded.png", stem + ".png"
    LoadState(state)
    view, title, legend = check_pipeline(state)
    SaveScreenshot(shot, view, ImageResolution=IMAGE_SIZE)
    _, _, pixels = png_pixels(shot)
    colours = len({tuple(p) for p in pixels[::7].tolist()})
    if colours < 8:
        fail(f"{shot}: the reloaded view has {colours} distinct colours: nothing drawn")
    same = ""
    if os.path.isfile(reference):
        same = f", differs from {reference} in {100 * compare_images(state, shot, reference):.2f} % of pixels"
    print(f"{state}: loads ({title}; legend {legend}); {shot}: {colours} colours{same}")


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("states", nargs="+", metavar="NAME.pvsm")
    a = p.parse_args(argv)
    for i, state in enumerate(a.states):
        if i:
            ResetSession()
        check_state(state)


if __name__ == "__main__":
    main(sys.argv[1:])
