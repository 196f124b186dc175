"""Volume render image data in ParaView with the Directional Occlusion representation.

    pvpython --force-offscreen-rendering dovr_paraview.py PLUGIN DATA OUTPUT.png

PLUGIN is DirectionalOcclusionPlugin.so (<prefix>/lib/paraview-5.11/plugins/
DirectionalOcclusionPlugin/ when installed); DATA is image data ParaView reads
(the CT head: $DOVR_DATA_DIR/cranium_ct.mhd). After LoadPlugin, the mapper's
Python classes import too: from dovr import vtkDirectionalOcclusionVolumeMapper.
"""

import sys

from paraview import simple as pv


def main(argv=None):
    plugin, data, output = (argv or sys.argv[1:])[:3]
    pv.LoadPlugin(plugin, remote=False, ns=globals())
    reader = pv.OpenDataFile(data)
    array = reader.PointData.keys()[0]
    view = pv.CreateView("RenderView")
    view.ViewSize = [240, 240]
    view.OrientationAxesVisibility = 0
    display = pv.Show(reader, view)
    display.Representation = "Directional Occlusion"
    pv.ColorBy(display, ("POINTS", array))
    # Opacity: a thin skin shell over opaque bone (CT Hounsfield units).
    pv.GetOpacityTransferFunction(array).Points = [
        -700.0, 0.0, 0.5, 0.0, -500.0, 0.3, 0.5, 0.0, -200.0, 0.3, 0.5, 0.0,
        -80.0, 0.0, 0.5, 0.0, 180.0, 0.0, 0.5, 0.0, 1200.0, 0.9, 0.5, 0.0]
    display.ConeAngle = 45.0
    view.CameraPosition = [0.0, 1.0, 0.0]  # at the face
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    pv.ResetCamera(view)
    pv.SaveScreenshot(output, view, ImageResolution=[240, 240])
    print("wrote " + output)
    # Release the view before the interpreter exits (pvpython 5.11 otherwise
    # tears it down after its OpenGL context and exits 1).
    pv.Delete(display)
    pv.Delete(view)
    pv.Delete(reader)
    return 0


if __name__ == "__main__":
    sys.exit(main())
