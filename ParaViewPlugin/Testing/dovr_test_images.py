"""PNG reading and the black view shared by the ParaView tests (pvpython, pvbatch)."""


def read_png(path):
    """The RGB pixels of a PNG as float64 8-bit levels, rows bottom to top."""
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or dims[0] * dims[1] == 0:
        raise RuntimeError("cannot read image %s" % path)
    pixels = vtk_to_numpy(scalars).reshape(dims[1], dims[0], -1)
    return pixels[:, :, :3].astype("float64")


def black_view(pv, size):
    """A size x size render view on black, without the orientation axes."""
    view = pv.CreateView("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    view.Background = [0.0, 0.0, 0.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    return view
