"""Render the CT head with the "Directional Occlusion" representation.

Runs in pvpython (built-in or connected to a pvserver with --connect) and in
pvbatch (also under mpirun). It loads the plugin, opens the CT head, switches
the representation, applies a colour-map preset, changes ConeAngle and a clip
plane, renders a 300x300 image and writes it to --output; with --baseline it
compares the image with a PNG and exits 1 when they differ by more than
--max-rmse / --max-diff (8-bit RGB levels). --frames N then times N more
renders (the camera turns 1 degree each) and prints
"ms/frame median=<x> min=<y> frames=<N> ranks=<R>".

Comparing two existing images only (no rendering):
    pvpython TestDirectionalOcclusionRepresentation.py --compare A.png B.png
"""

import argparse
import statistics
import sys
import time

from dovr_test_images import CT_SKIN_BONE_OPACITY, black_view, read_png


def compare(test_path, baseline_path, max_rmse, max_diff, label):
    """Prints the RMSE and largest difference; True when within the bounds."""
    import numpy

    test = read_png(test_path)
    baseline = read_png(baseline_path)
    if test.shape != baseline.shape:
        print("%s: size %s differs from the baseline's %s"
              % (label, test.shape, baseline.shape))
        return False
    difference = numpy.abs(test - baseline)
    rmse = float(numpy.sqrt(numpy.mean(difference ** 2)))
    largest = float(difference.max())
    differing = int(numpy.count_nonzero(difference.max(axis=2) > 2))
    ok = rmse <= max_rmse and largest <= max_diff
    print("%s: rmse=%.4f max=%.0f pixels>2=%d (bounds rmse<=%g max<=%g) %s"
          % (label, rmse, largest, differing, max_rmse, max_diff,
             "ok" if ok else "FAILED"))
    return ok


def render(args):
    from paraview import simple as pv
    from paraview import servermanager

    if args.connect:
        host, port = args.connect.rsplit(":", 1)
        pv.Connect(host, int(port))
        # REQUIRED_ON_CLIENT and REQUIRED_ON_SERVER: load it on both sides.
        pv.LoadPlugin(args.plugin, remote=False, ns=globals())
        pv.LoadPlugin(args.plugin, remote=True, ns=globals())
    else:
        pv.LoadPlugin(args.plugin, remote=False, ns=globals())

    reader = pv.OpenDataFile(args.data)
    reader.UpdatePipeline()
    array = reader.PointData.keys()[0]

    view = black_view(pv, args.size)

    display = pv.Show(reader, view)
    if "Directional Occlusion" not in display.Representation.Available:
        print("the Directional Occlusion representation is missing: %s"
              % display.Representation.Available)
        return 1
    display.Representation = "Directional Occlusion"
    pv.ColorBy(display, ("POINTS", array))
    lut = pv.GetColorTransferFunction(array)
    pwf = pv.GetOpacityTransferFunction(array)
    # ParaView 5.11 has no CT volume presets (and ApplyPreset returns True for
    # an unknown name): a colour preset over the data range, and the opacity
    # of dovr-render's ct-skin preset (a thin skin shell over opaque bone).
    if "Inferno (matplotlib)" not in pv.GetLookupTableNames():
        print("colour preset 'Inferno (matplotlib)' is missing")
        return 1
    lut.ApplyPreset("Inferno (matplotlib)", True)
    lut.RescaleTransferFunction(-900.0, 700.0)
    pwf.Points = CT_SKIN_BONE_OPACITY
    display.ScalarOpacityUnitDistance = 2.0

    display.ConeAngle = args.cone_angle
    bounds = reader.GetDataInformation().GetBounds()
    centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
    display.UseClipPlane1 = 1
    display.ClipPlane1 = "Plane"
    display.ClipPlane1.Origin = [centre[0] + 20.0, centre[1], centre[2]]
    display.ClipPlane1.Normal = [-1.0, 0.0, 0.0]

    camera = view.GetActiveCamera()
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 300.0, centre[1] - 450.0, centre[2] + 120.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    pv.ResetCamera(view)
    camera.Dolly(1.2)

    pv.Render(view)
    pv.SaveScreenshot(args.output, view, ImageResolution=[args.size, args.size],
                      TransparentBackground=0)
    controller = servermanager.vtkProcessModule.GetProcessModule()
    ranks = controller.GetNumberOfLocalPartitions()
    if args.connect:
        ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    print("wrote %s (%dx%d, ranks=%d)" % (args.output, args.size, args.size, ranks))

    ok = True
    if args.require_split:
        # Which ranks hold part of the image: the ProcessId array's range.
        ids = pv.ProcessIdScalars(Input=reader)
        ids.UpdatePipeline()
        holders = int(ids.PointData["ProcessId"].GetRange()[1]) + 1
        print("ranks holding image data: %d of %d" % (holders, ranks))
        pv.Delete(ids)
        del ids
        if holders < 2:
            print("FAILED: the image was not split across the ranks")
            ok = False
    if args.baseline:
        ok = compare(args.output, args.baseline, args.max_rmse, args.max_diff,
                     "against baseline") and ok

    if args.frames > 0:
        times = []
        for _ in range(args.frames):
            camera.Azimuth(1.0)
            start = time.perf_counter()
            pv.Render(view)
            times.append(1000.0 * (time.perf_counter() - start))
        print("ms/frame median=%.1f min=%.1f frames=%d ranks=%d"
              % (statistics.median(times), min(times), args.frames, ranks))

    # Release the proxies and every Python reference to the view before the
    # interpreter exits: otherwise pvpython 5.11 tears the view down after its
    # GLX context and exits 1 with "GLXBadContext" (ParaView's own Volume
    # representation does the same in this script).
    del camera
    pv.Delete(display)
    pv.Delete(view)
    pv.Delete(reader)
    del display, view, reader
    if args.connect:
        pv.Disconnect()
    return 0 if ok else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", help="path of DirectionalOcclusionPlugin.so")
    parser.add_argument("--data", help="the CT head (cranium_ct.mhd)")
    parser.add_argument("--output", help="PNG to write")
    parser.add_argument("--baseline", help="PNG to compare with")
    parser.add_argument("--connect", help="host:port of a pvserver")
    parser.add_argument("--size", type=int, default=300)
    parser.add_argument("--cone-angle", type=float, default=45.0)
    parser.add_argument("--frames", type=int, default=0)
    parser.add_argument("--max-rmse", type=float, default=2.0)
    parser.add_argument("--max-diff", type=float, default=64.0)
    parser.add_argument("--require-split", action="store_true",
                        help="fail unless the data is split across 2+ ranks")
    parser.add_argument("--convert", nargs=2, metavar=("INPUT", "OUTPUT_VTI"),
                        help="write INPUT as an uncompressed .vti and exit")
    parser.add_argument("--compare", nargs=2, metavar=("TEST", "BASELINE"))
    # pvpython/pvbatch pass their own options on in sys.argv; ignore unknown ones.
    args, _ = parser.parse_known_args()
    if args.convert:
        from paraview import simple as pv
        source = pv.OpenDataFile(args.convert[0])
        pv.SaveData(args.convert[1], proxy=source, CompressorType="None")
        print("wrote %s" % args.convert[1])
        return 0
    if args.compare:
        return 0 if compare(args.compare[0], args.compare[1], args.max_rmse,
                            args.max_diff, "compare") else 1
    if not (args.plugin and args.data and args.output):
        parser.error("--plugin, --data and --output are required")
    return render(args)


if __name__ == "__main__":
    status = main()
    # sys.exit() in pvbatch skips MPI_Finalize, and mpirun then reports an
    # improper exit and fails even a passing run: exit only on failure.
    if status:
        sys.exit(status)
