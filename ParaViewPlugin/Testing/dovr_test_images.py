"""What the ParaView tests share (pvpython, pvbatch): PNG reading, a black view, the CT opacity."""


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


# dovr-render's ct-skin opacity (a thin skin shell over opaque bone) as
# ParaView's piecewise-function points (value, opacity, midpoint, sharpness).
CT_SKIN_BONE_OPACITY = [-1024.0, 0.0, 0.5, 0.0, -700.0, 0.0, 0.5, 0.0,
                        -500.0, 0.3, 0.5, 0.0, -200.0, 0.3, 0.5, 0.0,
                        -80.0, 0.0, 0.5, 0.0, 180.0, 0.0, 0.5, 0.0,
                        400.0, 0.6, 0.5, 0.0, 1200.0, 0.9, 0.5, 0.0,
                        3000.0, 0.95, 0.5, 0.0]
