"""Render the CT head with the directional-occlusion mapper to a PNG, off screen.

    python3 dovr_render_ct.py [-o head.png] [--size N] [--no-clip] [--synthetic]

Runs in /usr/bin/python3, pvpython and pvbatch once `import dovr` works
(PYTHONPATH=<prefix>/lib/python3/dist-packages). The volume is
cranium_ct.mhd in $DOVR_DATA_DIR, else in ~/.cache/dovr (where
scripts/fetch-data.sh puts it); --synthetic, or DOVR_SYNTHETIC=1, renders
VTK's wavelet source instead. The camera looks at the face (+x to the left);
a clipping plane through the centre, its normal along -x, keeps the half on
the picture's right.
"""

import argparse
import os

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction, vtkPlane
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
from dovr import vtkDirectionalOcclusionVolumeMapper


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="head.png")
    parser.add_argument("--size", type=int, default=160)
    parser.add_argument("--no-clip", action="store_true")
    parser.add_argument("--synthetic", action="store_true",
                        default=os.environ.get("DOVR_SYNTHETIC") == "1")
    args = parser.parse_args(argv)

    if args.synthetic:
        source = vtkRTAnalyticSource()  # scalars about 40 to 280
        source.SetWholeExtent(-32, 32, -32, 32, -32, 32)
        colours = [(100.0, 0.3, 0.5, 1.0), (280.0, 1.0, 0.8, 0.5)]
        alphas = [(100.0, 0.0), (200.0, 0.2), (280.0, 0.8)]
    else:
        data_dir = os.environ.get("DOVR_DATA_DIR") or os.path.join(
            os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "dovr")
        source = vtkMetaImageReader()
        source.SetFileName(os.path.join(data_dir, "cranium_ct.mhd"))
        # Hounsfield units: a thin skin shell over opaque bone.
        colours = [(-600.0, 0.80, 0.55, 0.42), (250.0, 0.95, 0.88, 0.75),
                   (1000.0, 1.0, 0.98, 0.92)]
        alphas = [(-700.0, 0.0), (-500.0, 0.3), (-200.0, 0.3), (-80.0, 0.0),
                  (180.0, 0.0), (400.0, 0.6), (1200.0, 0.9)]
    source.Update()
    image = source.GetOutput()
    if image.GetNumberOfPoints() == 0:
        raise SystemExit("no volume read (DOVR_DATA_DIR, or --synthetic)")

    colour = vtkColorTransferFunction()
    opacity = vtkPiecewiseFunction()
    for point in colours:
        colour.AddRGBPoint(*point)
    for point in alphas:
        opacity.AddPoint(*point)
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()

    mapper = vtkDirectionalOcclusionVolumeMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    mapper.SetConeAngle(30.0)
    if not args.no_clip:
        plane = vtkPlane()
        plane.SetOrigin(image.GetCenter())
        plane.SetNormal(-1.0, 0.0, 0.0)  # keeps x <= centre
        mapper.AddClippingPlane(plane)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0.0, 0.0, 0.0)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(0.0, 1.0, 0.0)  # looking along -y, at the face
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCamera()
    camera.Zoom(1.3)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(args.size, args.size)
    window.AddRenderer(renderer)
    window.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(args.output)
    writer.Write()
    print("wrote %s: %d slices" % (args.output,
                                  mapper.GetLastRenderStatistic("NumberOfSlices")))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
