"""check_states.py RUNDIR OUTDIR STATE... [--data-directory]: pvbatch check of ParaView states.

For each STATE: load it (with --data-directory, searching its data files under RUNDIR, as the
GUI's "Search files under specified directory" does), check that it reads RUNDIR/series.pvd and
not the file it was made with, go to the last time step, frame the specimen, write
OUTDIR/<state name>.png and check that the picture shows the specimen: mostly non-background
pixels and many distinct colours. Exits non-zero naming every state that fails.
"""
import argparse
import builtins
import os
import sys

from paraview import servermanager, simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import views  # noqa: E402  (the framing the views were made with)

MIN_COLOURS = 8          # a colour map over a damaged specimen gives dozens
MIN_BODY_FRACTION = 0.2  # the specimen fills ~40 % of the image; bar and text alone ~3 %


def image_problems(png, background):
    """Why the PNG does not show a rendered specimen ([] when it does)."""
    if not os.path.isfile(png) or os.path.getsize(png) == 0:
        return [f"{png} was not written"]
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    rgb = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(int)
    problems = []
    if [w, h] != views.IMAGE_SIZE:
        problems.append(f"size {w}x{h}, expected {views.IMAGE_SIZE}")
    # builtins: a state's Programmable Filter runs in __main__ and shadows max there (views.py)
    colours = len({tuple(c) for c in rgb[:: builtins.max(1, len(rgb) // 20000)]})
    if colours < MIN_COLOURS:
        problems.append(f"only {colours} distinct colours")
    bg = [round(255 * c) for c in background]
    body = float((abs(rgb - bg).sum(axis=1) > 12).mean())
    if body < MIN_BODY_FRACTION:
        problems.append(f"only {100 * body:.1f} % of the pixels differ from the background")
    return problems


def check(state, run_dir, out_dir, data_directory):
    pv.ResetSession()
    if data_directory:
        pv.LoadState(state, data_directory=run_dir)
    else:
        pv.LoadState(state)
    readers = [s for s in pv.GetSources().values() if s.GetXMLName() == "PVDReader"]
    if len(readers) != 1:
        return [f"{len(readers)} PVD readers in the state, expected 1"]
    want = os.path.join(run_dir, "series.pvd")
    got = readers[0].FileName
    if os.path.abspath(got) != want:
        return [f"reads {got}, not {want}"]
    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.GoToLast()   # the GUI's "Last Frame": a template's time is its fixture's
    view = pv.GetRenderViews()[0]
    pv.SetActiveView(view)
    shown = []
    for s in pv.GetSources().values():
        rep = servermanager.GetRepresentation(s, view)
        if rep and rep.Visibility and s.GetXMLName() != "TextSource":
            shown.append(s)
    views.frame_camera(view, *shown)   # the GUI's "Reset Camera": a template's camera is too
    png = os.path.join(out_dir, os.path.splitext(os.path.basename(state))[0] + ".png")
    pv.SaveScreenshot(png, view, ImageResolution=views.IMAGE_SIZE)
    return image_problems(png, view.Background)


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("run_dir")
    ap.add_argument("out_dir")
    ap.add_argument("states", nargs="+")
    ap.add_argument("--data-directory", action="store_true",
                    help="look for the states' data files under RUN_DIR")
    args = ap.parse_args(argv)
    run_dir = os.path.abspath(args.run_dir)
    os.makedirs(args.out_dir, exist_ok=True)
    failed = []
    for state in args.states:
        problems = check(os.path.abspath(state), run_dir, os.path.abspath(args.out_dir),
                         args.data_directory)
        print(f"check_states: {'FAIL' if problems else 'ok'}   {state}"
              + "".join(f"\n    {p}" for p in problems), flush=True)
        if problems:
            failed.append(state)
    if failed:
        sys.exit(f"check_states: {len(failed)} of {len(args.states)} states failed")


if __name__ == "__main__":
    main(sys.argv[1:])
