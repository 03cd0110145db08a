#!/usr/bin/env pvpython
"""Render material-point frames side by side, coloured by one field.

    xvfb-run -a pvpython scripts/render_points.py --out FILE.png
        [--field equivalent_plastic_strain] [--range 0 0.5] [--time T]
        FRAME:TITLE [FRAME:TITLE ...]

FRAME is a particles-NNNNN.vtu (or .pvtu) file, or a particles.pvd /
particles.xdmf series, of which the frame nearest to --time (s) is shown
(default: the last). Each frame is drawn as points in a 440 x 400 panel
with a colour bar over --range; the panels are joined left to right into
FILE.png. Needs ParaView's Python (pvpython) and a display (xvfb-run).
"""
import argparse
import os
import tempfile

from paraview import simple as pv
from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter


def panel(frame, title, field, value_range, time, size):
    if frame.endswith(".xdmf"):
        reader = pv.Xdmf3ReaderS(FileName=[frame])
    else:
        reader = pv.OpenDataFile(frame)
    reader.UpdatePipelineInformation()
    reader.UpdatePipeline(time if time is not None else 0)
    if field not in reader.PointData.keys():
        raise SystemExit("render_points.py: %s has no point field '%s' (it has: %s)"
                         % (frame, field, ", ".join(reader.PointData.keys())))
    view = pv.CreateView("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    times = list(getattr(reader, "TimestepValues", []) or [])
    if times:
        view.ViewTime = (min(times, key=lambda t: abs(t - time))
                         if time is not None else times[-1])
    shown = pv.Show(reader, view)
    shown.SetRepresentationType("Points")
    shown.PointSize = 2
    pv.ColorBy(shown, ("POINTS", field))
    lut = pv.GetColorTransferFunction(field)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(*value_range)
    shown.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = field.replace("_", " ")
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    text = pv.Show(pv.Text(Text=title), view)
    text.Color = [0, 0, 0]
    text.FontSize = 12
    text.WindowLocation = "Upper Center"
    view.ResetCamera()
    view.CameraParallelProjection = 1
    return view


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("frames", nargs="+", metavar="FRAME:TITLE")
    parser.add_argument("--out", required=True)
    parser.add_argument("--field", default="equivalent_plastic_strain")
    parser.add_argument("--range", nargs=2, type=float, default=[0, 0.5])
    parser.add_argument("--time", type=float)
    args = parser.parse_args()
    size = [440, 400]
    joined = vtkImageAppend()
    joined.SetAppendAxis(0)
    with tempfile.TemporaryDirectory() as work:
        for k, item in enumerate(args.frames):
            frame, _, title = item.partition(":")
            if not os.path.isfile(frame):
                parser.error("no such frame file: " + frame)
            view = panel(frame, title, args.field, args.range, args.time, size)
            image = os.path.join(work, "panel%d.png" % k)
            pv.SaveScreenshot(image, view, ImageResolution=size)
            reader = vtkPNGReader()
            reader.SetFileName(image)
            reader.Update()
            joined.AddInputData(reader.GetOutput())
            pv.Delete(view)
        joined.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(args.out)
        writer.SetInputData(joined.GetOutput())
        writer.Write()


if __name__ == "__main__":
    main()
