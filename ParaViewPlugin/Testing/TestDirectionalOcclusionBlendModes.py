"""The "Directional Occlusion" representation's blend modes in pvpython.

Loads the plugin, shows the CT head with the representation and, for each
DOBlendMode (Maximum Intensity ... Slice), renders a 160x160 image and checks:
- the picture differs from the composite one and shows the volume;
- it is close to ParaView's own "Volume" representation (vtkSmartVolumeMapper,
  VTK's GPU ray caster) in the same mode, with directional occlusion off
  (the Volume representation has none): RMSE below a bound (8-bit RGB
  levels, per mode), since both follow vtkVolumeMapper's definitions.
Usage: pvpython TestDirectionalOcclusionBlendModes.py --plugin P --data CT.mhd
"""

import argparse
import sys


def pixels(view, path):
    from paraview import simple as pv
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    pv.SaveScreenshot(path, view, ImageResolution=view.ViewSize)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    data = vtk_to_numpy(image.GetPointData().GetScalars())
    return data.reshape(dims[1], dims[0], -1)[:, :, :3].astype("float64")


def arguments():
    """--plugin, --data and --output, as run-paraview-test.sh passes them."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--output", default=".")
    return parser.parse_args()


def show_ct(args):
    """Loads the plugin and shows the data coloured by its first point array
    in a black 160x160 view, seen from -y with +z up through its centre.
    Returns paraview.simple, the reader, the array, the view, the display and
    the centre."""
    from paraview import simple as pv

    pv.LoadPlugin(args.plugin, remote=False, ns=globals())
    reader = pv.OpenDataFile(args.data)
    reader.UpdatePipeline()
    array = reader.PointData.keys()[0]
    view = pv.CreateView("RenderView")
    view.ViewSize = [160, 160]
    view.OrientationAxesVisibility = 0
    view.Background = [0.0, 0.0, 0.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    display = pv.Show(reader, view)
    pv.ColorBy(display, ("POINTS", array))
    pv.GetColorTransferFunction(array).RescaleTransferFunction(-900.0, 700.0)
    bounds = reader.GetDataInformation().GetBounds()
    centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0], centre[1] - 600.0, centre[2]]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    pv.ResetCamera(view)
    return pv, reader, array, view, display, centre


def close(pv, display, view, reader):
    """Views go before the interpreter does (else the GL context is torn down
    after its X display, an X error at exit)."""
    pv.Delete(display)
    pv.Delete(view)
    pv.Delete(reader)


def main():
    args = arguments()
    import numpy

    pv, reader, array, view, display, centre = show_ct(args)
    display.Representation = "Directional Occlusion"
    pwf = pv.GetOpacityTransferFunction(array)
    # Air is faintly opaque, so the minimum intensity shows it.
    pwf.Points = [-1024.0, 0.1, 0.5, 0.0, -500.0, 0.05, 0.5, 0.0,
                  400.0, 0.6, 0.5, 0.0, 3000.0, 0.9, 0.5, 0.0]
    display.IsosurfaceValues = [400.0]
    # The slice plane: the Volume representation's and this one's.
    for function in (display.SliceFunction, display.DOSliceFunction):
        function.Origin = centre
        function.Normal = [0.0, 1.0, 0.0]

    composite = pixels(view, "%s/blend-composite.png" % args.output)
    failures = 0
    # RMSE bounds, 8-bit levels; measured on llvmpipe: 1.75, 0.07, 0.09,
    # 0.64, 8.28 (isosurface silhouettes: vtkSmartVolumeMapper picks its own
    # sample distance) and 2.26.
    modes = [("Maximum Intensity", 1, 4.0), ("Minimum Intensity", 2, 2.0),
             ("Average Intensity", 3, 2.0), ("Additive", 4, 3.0),
             ("Isosurface", 5, 14.0), ("Slice", 6, 5.0)]
    for name, value, bound in modes:
        display.Representation = "Directional Occlusion"
        display.DOBlendMode = name
        # The Volume representation has no directional occlusion to compare.
        display.DirectionalOcclusion = 0
        display.UpdateVTKObjects()
        ours = pixels(view, "%s/blend-%d-do.png" % (args.output, value))
        # ParaView's Volume representation in the same mode (its Blend Mode
        # lists only Composite, Isosurface and Slice in ParaView 5.11, but its
        # vtkSmartVolumeMapper takes them all).
        display.Representation = "Volume"
        display.GetProperty("BlendMode").SetData(value)
        display.UpdateVTKObjects()
        theirs = pixels(view, "%s/blend-%d-volume.png" % (args.output, value))
        rmse = float(numpy.sqrt(numpy.mean((ours - theirs) ** 2)))
        change = float(numpy.sqrt(numpy.mean((ours - composite) ** 2)))
        ok = rmse <= bound and change > 5.0 and ours.mean() > 2.0
        print("%s: RMSE against the Volume representation %.2f (bound %.1f), "
              "against composite %.2f, mean %.1f: %s"
              % (name, rmse, bound, change,
                 ours.mean(), "ok" if ok else "FAILED"))
        failures += 0 if ok else 1
    close(pv, display, view, reader)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
