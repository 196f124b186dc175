"""Run Examples/Python/dovr_render_ct.py in this interpreter and check its pictures.

    <python> TestDovrPythonRender.py --example dovr_render_ct.py --out DIR [--synthetic]

The interpreter is the one under test (/usr/bin/python3, pvpython, pvbatch):
the example runs in-process, twice (with its clipping plane and with
--no-clip), and the PNGs are read back with vtkPNGReader. Fails (exit 1) when
the border is not background, the unclipped picture shows too little volume
on either side, the clipped-away half (the picture's left) is not emptied,
or the kept half (the right) changed.
"""

import argparse
import importlib.util
import os
import sys


def read_png(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or width * height == 0:
        raise RuntimeError("cannot read %s" % path)
    # Rows bottom to top, as VTK stores them; columns left to right.
    return vtk_to_numpy(scalars).reshape(height, width, -1)[:, :, :3].astype("int32")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--example", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--size", type=int, default=160)
    parser.add_argument("--synthetic", action="store_true")
    parser.add_argument("--label", default=os.path.basename(sys.executable))
    args, _ = parser.parse_known_args()

    import numpy
    import dovr

    with open("/proc/self/maps") as maps:
        libraries = sorted({line.split()[-1] for line in maps
                            if line.rstrip().endswith("/libdovrDirectionalOcclusion.so")})
    print("%s: dovr from %s, the mapper's library %s"
          % (args.label, os.path.dirname(dovr.__file__), " ".join(libraries)))
    spec = importlib.util.spec_from_file_location("dovr_render_ct", args.example)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)

    os.makedirs(args.out, exist_ok=True)
    stem = os.path.join(args.out, "%s%s" % (args.label, "-synthetic" if args.synthetic else ""))
    clipped, whole = stem + "-clipped.png", stem + "-whole.png"
    common = ["--size", str(args.size)] + (["--synthetic"] if args.synthetic else [])
    for output, extra in ((clipped, []), (whole, ["--no-clip"])):
        if os.path.exists(output):
            os.remove(output)
        if example.main(["-o", output] + common + extra) != 0:
            print("FAILED: the example returned an error for %s" % output)
            return 1

    a, b = read_png(clipped), read_png(whole)
    n = args.size
    failures = []
    if a.shape != (n, n, 3) or b.shape != (n, n, 3):
        print("FAILED: pictures are %s and %s, not %dx%d" % (a.shape, b.shape, n, n))
        return 1
    volume_a = a.max(axis=2) > 8
    volume_b = b.max(axis=2) > 8
    border = numpy.ones((n, n), bool)
    border[3:-3, 3:-3] = False
    for name, image in (("clipped", a), ("whole", b)):
        if image[border].any():
            failures.append("%s: the border is not background" % name)
    side = int(0.4 * n)  # columns on each side; the 20% between can hold both
    left, right = slice(0, side), slice(n - side, n)
    whole_left = int(volume_b[:, left].sum())
    whole_right = int(volume_b[:, right].sum())
    kept_left = int(volume_a[:, left].sum())
    kept_right = int(volume_a[:, right].sum())
    right_change = float(numpy.abs(a[:, right] - b[:, right]).mean())
    print("%s: volume pixels, whole: %d left / %d right (of %d each); clipped: %d / %d; "
          "right side mean change %.2f"
          % (args.label, whole_left, whole_right, side * n, kept_left,
             kept_right, right_change))
    if volume_b.sum() < 0.10 * n * n:
        failures.append("whole: only %d volume pixels" % volume_b.sum())
    if whole_left < 0.05 * n * n or whole_right < 0.05 * n * n:
        failures.append("whole: too little volume on one side")
    if kept_left > 0.05 * whole_left:
        failures.append("clipped: the clipped-away left side still shows %d volume pixels"
                        % kept_left)
    if abs(kept_right - whole_right) > 0.05 * whole_right or right_change > 4.0:
        failures.append("clipped: the kept right side changed")
    for failure in failures:
        print("FAILED: " + failure)
    if not failures:
        print("%s: ok (%s, %s)" % (args.label, clipped, whole))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
