"""Renders one frame of a run off-screen with ParaView, from its XDMF file.

    pvpython --force-offscreen-rendering scripts/paraview_frame.py RUN.xmf OUT.png [TIME]

The grains are drawn as disks of their radius (grey, the intruder red), the bearing
contacts as lines coloured by their normal force; TIME (s) defaults to the middle frame.
What it shows is what the ParaView window shows after the same steps by hand: open
RUN.xmf with "Xdmf3 Reader T", Point Gaussian for the bodies scaled by `radius`, Threshold
`network` 1..1 on the contacts, colour by `normal_force` (docs/run_file.md, "ParaView").
"""
import sys

from paraview.simple import (ColorBy, ExtractBlock, GetActiveViewOrCreate, GetAnimationScene,
                             GetColorTransferFunction, GetScalarBar, Render, SaveScreenshot, Show, Threshold, Xdmf3ReaderT)


def main(xmf, png, time=None):
    # The "top level partition" reader keeps the bodies and the contacts as two blocks.
    reader = Xdmf3ReaderT(FileName=xmf)
    times = list(reader.TimestepValues)
    if not times:
        sys.exit(f"paraview_frame: {xmf} has no frames")
    t = times[len(times) // 2] if time is None else min(times, key=lambda x: abs(x - float(time)))
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = t
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [1200, 1200]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    bodies = ExtractBlock(Input=reader, Selectors=["/Root/Block0"])
    disks = Show(bodies, view)
    disks.SetRepresentationType("Point Gaussian")
    disks.ShaderPreset = "Plain circle"
    disks.ScaleByArray = 1
    disks.SetScaleArray = ["POINTS", "radius"]
    disks.GaussianRadius = 1.0
    disks.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
    ColorBy(disks, ("POINTS", "kind"))
    kind = GetColorTransferFunction("kind")
    kind.RGBPoints = [0.0, 0.78, 0.78, 0.78, 1.0, 0.85, 0.15, 0.1]
    kind.RescaleOnVisibilityChange = 0
    kind.AutomaticRescaleRangeMode = "Never"
    disks.SetScalarBarVisibility(view, False)

    contacts = ExtractBlock(Input=reader, Selectors=["/Root/Block1"])
    bearing = Threshold(Input=contacts, Scalars=["CELLS", "network"], LowerThreshold=1, UpperThreshold=1)
    lines = Show(bearing, view)
    lines.LineWidth = 3.0
    ColorBy(lines, ("CELLS", "normal_force"))
    force = GetColorTransferFunction("normal_force")
    force.ApplyPreset("Inferno (matplotlib)", True)
    lines.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(force, view)
    bar.Title = "normal force of bearing contacts (N)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    bar.TitleFontSize = bar.LabelFontSize = 20
    bar.ScalarBarLength = 0.5

    view.InteractionMode = "2D"
    view.ResetCamera()
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[1200, 1200])
    print(f"paraview_frame: t = {t:.4g} s -> {png}")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit("usage: paraview_frame.py RUN.xmf OUT.png [TIME]")
    main(*sys.argv[1:])
