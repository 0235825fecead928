"""Render a run's particles to PNG with ParaView, without a window (pvpython).

usage: xvfb-run -a pvpython postprocess/render.py OUT_DIR [--field NAME] [--kind KIND ...]
           [--time T | --every] [--png FILE] [--size W H] [--point-size PX]
Opens OUT_DIR/particles.xmf (docs/output-format.md), draws the particles as points coloured by
--field (default pressure; velocity is coloured by its magnitude) and writes FILE (default
OUT_DIR/render.png) at the last output, at the output nearest --time T, or with --every one
file per output (FILE's stem with _NNNN appended). --kind keeps only fluid, wall or body
particles (the `kind` field). 2D runs are seen from +z with a parallel projection. ParaView's
pvpython needs a display: xvfb-run gives it one on a headless machine (scripts/setup.sh
--with-paraview installs both; `-s "-screen 0 1280x1024x24"` gives Xvfb a 24-bit screen). Under
Xvfb on a loaded machine pvpython now and then aborts with "bad X server connection" (its
XOpenDisplay got no answer): run it again. A missing index or field is an error naming it (exit
status 1).
"""
import argparse
import os
import sys

KINDS = {"fluid": 0, "wall": 1, "body": 2}  # sisph::Kind


def fail(message):
    print(f"render.py: error: {message}", file=sys.stderr)
    sys.exit(1)


def parse():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir", help="output folder of `sisph run` (holds particles.xmf)")
    ap.add_argument("--field", default="pressure", help="field to colour by (default pressure)")
    ap.add_argument("--kind", nargs="+", choices=sorted(KINDS), help="particle kinds to draw")
    when = ap.add_mutually_exclusive_group()
    when.add_argument("--time", type=float, help="render the output nearest this time [s]")
    when.add_argument("--every", action="store_true", help="render every output")
    ap.add_argument("--png", help="output file (default OUT_DIR/render.png)")
    ap.add_argument("--size", type=int, nargs=2, default=[1200, 800], metavar=("W", "H"))
    ap.add_argument("--point-size", type=float, default=4.0)
    return ap.parse_args()


def main():
    args = parse()
    index = os.path.join(args.out_dir, "particles.xmf")
    if not os.path.isfile(index):
        fail(f"{index} does not exist (a run with output.particles: true writes it)")
    try:
        from paraview import simple as pv
    except ImportError:
        fail("no ParaView Python modules: run this script with pvpython (xvfb-run -a pvpython ...)")

    reader = pv.XDMFReader(FileNames=[os.path.abspath(index)])
    reader.UpdatePipelineInformation()
    fields = list(reader.PointData.keys())
    if args.field not in fields:
        fail(f"{index} has no field '{args.field}' (its fields: {', '.join(fields)})")
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    source = reader
    if args.kind:
        if "kind" not in fields:
            fail(f"{index} has no field 'kind'")
        parts = []
        for k in sorted(set(args.kind), key=KINDS.get):
            part = pv.Threshold(Input=reader, Scalars=["POINTS", "kind"])
            part.LowerThreshold, part.UpperThreshold = KINDS[k] - 0.5, KINDS[k] + 0.5
            parts.append(part)
        source = parts[0] if len(parts) == 1 else pv.AppendDatasets(Input=parts)

    view = pv.CreateView("RenderView")
    view.ViewSize = args.size
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):  # ParaView 5.10 and later
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    shown = pv.Show(source, view)
    shown.SetRepresentationType("Points")
    shown.PointSize = args.point_size
    pv.ColorBy(shown, ("POINTS", args.field, "Magnitude"))
    shown.RescaleTransferFunctionToDataRange(True, False)
    shown.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(pv.GetColorTransferFunction(args.field), view)
    bar.Title, bar.ComponentTitle = args.field, ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    reader.UpdatePipeline(times[-1])
    bounds = reader.GetDataInformation().GetBounds()
    if bounds[4] == bounds[5]:  # a 2D run: z = 0 everywhere
        view.InteractionMode = "2D"
        view.CameraParallelProjection = 1
    view.ResetCamera()
    pv.GetActiveCamera().Zoom(1.4)  # ResetCamera leaves a wide margin

    png = args.png or os.path.join(args.out_dir, "render.png")
    if args.every:
        stem, ext = os.path.splitext(png)
        todo = [(t, f"{stem}_{i:04d}{ext or '.png'}") for i, t in enumerate(times)]
    else:
        t = times[-1] if args.time is None else min(times, key=lambda x: abs(x - args.time))
        todo = [(t, png)]
    for t, file in todo:
        view.ViewTime = t
        shown.RescaleTransferFunctionToDataRange(False, False)
        pv.Render(view)
        pv.SaveScreenshot(file, view, ImageResolution=args.size)
        print(f"wrote {file} (t = {t:g} s)")


if __name__ == "__main__":
    main()
