"""The ParaView side in pvpython: `import dovr` after LoadPlugin, and the example.

    pvpython TestDovrParaView.py import PLUGIN [--prefix DIR]
    pvpython TestDovrParaView.py example PLUGIN EXAMPLE DATA OUTPUT.png

DATA: a path, or a file name in the data folder (scripts/common.sh's
dovr_data_dir: DOVR_DATA_DIR, else XDG_CACHE_HOME/dovr, else ~/.cache/dovr).

import: run without dovr on PYTHONPATH. dovr must not import before
LoadPlugin and must after it (the plugin's embedded stand-in loads the real
package); the package must be the one the plugin's dovr-python-path.txt
names, and with --prefix it and the mapper's library loaded into the process
must lie under DIR (an installed plugin must not reach into the build tree).
The classes must work and the plugin's representation be available.

example: run Examples/ParaView/dovr_paraview.py in-process and check its
picture: border of the background's colour, the volume in the middle.
Exit code 1 on any failure.
"""

import importlib.util
import os
import sys


def fail(message):
    print("FAILED: " + message)
    return 1


def mapped_libraries(name):
    with open("/proc/self/maps") as maps:
        return sorted({line.split()[-1] for line in maps if line.rstrip().endswith(name)})


def test_import(plugin, prefix):
    try:
        import dovr  # noqa: F401
        return fail("dovr imports before LoadPlugin (PYTHONPATH=%s): nothing to test"
                    % os.environ.get("PYTHONPATH"))
    except ImportError:
        pass
    from paraview import simple as pv

    pv.LoadPlugin(plugin, remote=False, ns=globals())
    import dovr
    from dovr import vtkDirectionalOcclusionMultiVolume, vtkDirectionalOcclusionVolumeMapper

    package = os.path.realpath(os.path.dirname(dovr.__file__))
    with open(os.path.join(os.path.dirname(plugin), "dovr-python-path.txt")) as f:
        named = os.path.realpath(os.path.join(os.path.dirname(plugin), f.read().strip(), "dovr"))
    print("dovr from %s; the plugin names %s" % (package, named))
    if package != named:
        return fail("dovr is not the package the plugin names")
    libraries = mapped_libraries("libdovrDirectionalOcclusion.so")
    print("mapper library: %s" % libraries)
    if len(libraries) != 1:
        return fail("expected the mapper's library loaded once, got %s" % libraries)
    if prefix:
        prefix = os.path.realpath(prefix)
        for path in (package, os.path.realpath(libraries[0])):
            if not path.startswith(prefix + os.sep):
                return fail("%s is not under the prefix %s" % (path, prefix))

    mapper = vtkDirectionalOcclusionVolumeMapper()
    mapper.SetConeAngle(12.5)
    multi = vtkDirectionalOcclusionMultiVolume()
    if mapper.GetConeAngle() != 12.5 or multi.GetNumberOfVolumes() != 0:
        return fail("the classes do not work")
    if mapper.GetLastRenderStatistic("NumberOfSlices") != 0.0:
        return fail("GetLastRenderStatistic")

    source = pv.Wavelet()
    view = pv.CreateView("RenderView")
    display = pv.Show(source, view)
    available = list(display.Representation.Available)
    pv.Delete(display)
    pv.Delete(view)
    pv.Delete(source)
    del display, view, source
    if "Directional Occlusion" not in available:
        return fail("no Directional Occlusion representation: %s" % available)
    print("import: ok")
    return 0


def data_dir():
    """scripts/common.sh's dovr_data_dir."""
    if os.environ.get("DOVR_DATA_DIR"):
        return os.path.abspath(os.environ["DOVR_DATA_DIR"])
    cache = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(os.path.abspath(cache), "dovr")


def test_example(plugin, example, data, output):
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    spec = importlib.util.spec_from_file_location("dovr_paraview", example)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    if not os.path.isabs(data):
        data = os.path.join(data_dir(), data)  # a name in the data folder
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    if os.path.exists(output):
        os.remove(output)
    if module.main([plugin, data, output]) != 0:
        return fail("the example returned an error")
    reader = vtkPNGReader()
    reader.SetFileName(output)
    reader.Update()
    width, height, _ = reader.GetOutput().GetDimensions()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    pixels = pixels.reshape(height, width, -1)[:, :, :3].astype("int32")
    background = pixels[0, 0]
    border = numpy.ones((height, width), bool)
    border[3:-3, 3:-3] = False
    differs = numpy.abs(pixels - background).max(axis=2) > 8
    middle = differs[height // 4:3 * height // 4, width // 4:3 * width // 4]
    print("example: %dx%d, background %s, %.0f%% of the middle shows the volume"
          % (width, height, list(background), 100.0 * middle.mean()))
    if (width, height) != (240, 240):
        return fail("the picture is not 240x240")
    if differs[border].any():
        return fail("the border is not background")
    if middle.mean() < 0.3:
        return fail("too little volume in the middle")
    print("example: ok")
    return 0


def main():
    mode = sys.argv[1]
    if mode == "import":
        prefix = sys.argv[4] if len(sys.argv) > 4 and sys.argv[3] == "--prefix" else None
        return test_import(os.path.abspath(sys.argv[2]), prefix)
    if mode == "example":
        return test_example(*sys.argv[2:6])
    return fail("unknown mode %s" % mode)


if __name__ == "__main__":
    sys.exit(main())
