"""Render one scene of the distributed directional-occlusion tests.

Runs in pvbatch, on one rank or under mpirun (each rank then draws its own
piece, docs/distributed.md). The CT head (.vti, which ParaView splits over
the ranks) with a skin/bone opacity, Shade off, straight lines; --view picks
the camera against the split axes, --clip adds a clipping plane, --sphere an
opaque sphere inside the head, --gather turns DistributeVolume off (every
piece gathered onto rank 0). Writes --output (PNG) and prints the rank 0
mapper's statistics as "stat <name> <value>". --frames N times N more
renders (the camera turns 1 degree each): "ms/frame median=<x> ...", printed
and written to <output>.timing.
--memory-limit sets TextureMemoryLimit (MiB).

Comparing two images (no rendering), RMSE in [0, 1] units:
    pvpython TestDirectionalOcclusionDistributed.py --compare A.png B.png --max-rmse 0.003
"""
import argparse
import statistics
import sys
import time

from dovr_test_images import CT_SKIN_BONE_OPACITY, black_view, read_png

VIEWS = {
    # camera position offset from the centre, view up
    # ParaView splits the head (256x256x108) first along y, then x: "along"
    # looks down the y axis, through the pieces; "across" looks along z, at
    # the pieces side by side; "oblique" between.
    "along": ([0.0, -600.0, 0.0], [0.0, 0.0, 1.0]),
    "across": ([0.0, 0.0, 600.0], [0.0, 1.0, 0.0]),
    "oblique": ([300.0, -450.0, 120.0], [0.0, 0.0, 1.0]),
}


def compare(a_path, b_path, max_rmse, label):
    import numpy

    a = read_png(a_path) / 255.0
    b = read_png(b_path) / 255.0
    if a.shape != b.shape:
        print("%s: sizes differ (%s, %s) FAILED" % (label, a.shape, b.shape))
        return False
    difference = numpy.abs(a - b)
    rmse = float(numpy.sqrt(numpy.mean(difference ** 2)))
    largest = float(difference.max())
    lit = numpy.count_nonzero(numpy.maximum(a, b).max(axis=2) > 2.0 / 255.0)
    ok = rmse <= max_rmse
    print("%s: rmse=%.5f max=%.3f lit-pixels=%d (bound rmse<=%g) %s"
          % (label, rmse, largest, lit, max_rmse, "ok" if ok else "FAILED"))
    return ok


def render(args):
    from paraview import simple as pv
    from paraview import servermanager

    pv.LoadPlugin(args.plugin, remote=False, ns=globals())
    if args.wavelet:
        # A synthetic N^3 volume that ParaView generates piece by piece.
        half = args.wavelet // 2
        reader = pv.Wavelet(WholeExtent=[-half, args.wavelet - half - 1] * 3)
    else:
        reader = pv.OpenDataFile(args.data)
    reader.UpdatePipeline()
    array = reader.PointData.keys()[0]
    view = black_view(pv, args.size)
    display = pv.Show(reader, view)
    display.Representation = "Directional Occlusion"
    pv.ColorBy(display, ("POINTS", array))
    lut = pv.GetColorTransferFunction(array)
    pwf = pv.GetOpacityTransferFunction(array)
    lut.ApplyPreset("Inferno (matplotlib)", True)
    if args.wavelet:
        low, high = reader.PointData[array].GetRange()
        lut.RescaleTransferFunction(low, high)
        # The upper third of the values, a translucent shell around a core.
        mid = low + 0.66 * (high - low)
        pwf.Points = [low, 0.0, 0.5, 0.0, mid, 0.0, 0.5, 0.0, high, 0.4, 0.5, 0.0]
        display.ScalarOpacityUnitDistance = 8.0
    else:
        lut.RescaleTransferFunction(-900.0, 700.0)
        pwf.Points = CT_SKIN_BONE_OPACITY
        display.ScalarOpacityUnitDistance = 2.0
    display.Shade = 1 if args.shade else 0
    display.ConeAngle = args.cone_angle
    display.DirectionalOcclusion = 0 if args.no_occlusion else 1
    display.OcclusionMode = args.occlusion_mode
    display.DistributeVolume = 0 if args.gather else 1
    display.TextureMemoryLimit = args.memory_limit
    bounds = reader.GetDataInformation().GetBounds()
    centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
    if args.clip:
        display.UseClipPlane1 = 1
        display.ClipPlane1 = "Plane"
        display.ClipPlane1.Origin = [centre[0] + 20.0, centre[1], centre[2]]
        display.ClipPlane1.Normal = [-1.0, 0.2, 0.1]
    sphere_display = None
    if args.sphere:
        # Partly inside the head, across the pieces' seams, in front of
        # the rest: it hides volume behind it on other ranks' pieces.
        sphere = pv.Sphere(Center=[centre[0] + 10.0, centre[1] - 70.0, centre[2] + 20.0],
                           Radius=45.0, ThetaResolution=48, PhiResolution=48)
        sphere_display = pv.Show(sphere, view)
        sphere_display.DiffuseColor = [0.2, 0.6, 1.0]
        sphere_display.AmbientColor = [0.2, 0.6, 1.0]
    offset, up = VIEWS[args.view]
    if args.wavelet:
        offset = [2.0 * o for o in offset]  # a larger volume: farther away
    camera = view.GetActiveCamera()
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[a] + offset[a] for a in range(3)]
    view.CameraViewUp = up
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 1 if args.parallel else 0
    pv.ResetCamera(view)
    camera.Dolly(1.3)
    if args.hide:
        pv.Hide(reader, view)
    pv.Render(view)
    pv.SaveScreenshot(args.output, view, ImageResolution=[args.size, args.size],
                      TransparentBackground=0)
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    print("wrote %s (%dx%d, ranks=%d)" % (args.output, args.size, args.size, ranks))
    ok = True
    if args.frames > 0:
        times = []
        for _ in range(args.frames):
            camera.Azimuth(1.0)
            start = time.perf_counter()
            pv.Render(view)
            times.append(1000.0 * (time.perf_counter() - start))
        line = ("ms/frame median=%.1f min=%.1f frames=%d ranks=%d"
                % (statistics.median(times), min(times), args.frames, ranks))
        print(line)
        # Also beside the image: pvbatch -v 1 sends Python's output elsewhere.
        with open(args.output + ".timing", "w") as timing:
            timing.write(line + "\n")
    del camera
    if sphere_display is not None:
        pv.Delete(sphere_display)
        del sphere_display
    pv.Delete(display)
    pv.Delete(view)
    pv.Delete(reader)
    del display, view, reader
    return 0 if ok else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin")
    parser.add_argument("--data")
    parser.add_argument("--output")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--view", choices=sorted(VIEWS), default="oblique")
    parser.add_argument("--parallel", action="store_true", help="parallel projection")
    parser.add_argument("--clip", action="store_true")
    parser.add_argument("--sphere", action="store_true")
    parser.add_argument("--gather", action="store_true")
    parser.add_argument("--wavelet", type=int, default=0,
                        help="a synthetic N^3 volume (ParaView's Wavelet) instead of --data")
    parser.add_argument("--hide", action="store_true", help="the background alone")
    parser.add_argument("--shade", action="store_true")
    parser.add_argument("--no-occlusion", action="store_true", help="DirectionalOcclusion off")
    parser.add_argument("--cone-angle", type=float, default=30.0)
    parser.add_argument("--occlusion-mode", type=int, default=1, help="1 lines, 0 disk")
    parser.add_argument("--memory-limit", type=int, default=0)
    parser.add_argument("--frames", type=int, default=0)
    parser.add_argument("--compare", nargs=2, metavar=("A", "B"))
    parser.add_argument("--max-rmse", type=float, default=0.003)
    args = parser.parse_args()
    if args.compare:
        ok = compare(args.compare[0], args.compare[1], args.max_rmse, "compare")
        if not ok:
            sys.exit(1)
        return
    status = render(args)
    if status != 0:
        sys.exit(status)  # only on failure: sys.exit(0) skips MPI_Finalize


main()
