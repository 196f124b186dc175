"""Every Set/Get of the mapper's own API, called from Python.

    python3 TestDovrPythonAPI.py MAPPER_HEADER STATISTICS_HEADER

Reads vtkDirectionalOcclusionVolumeMapper.h (its public section) for the
vtkSet/vtkGet/vtkBoolean macros and the plain Set*/Get* methods, and
vtkDORenderStatistics.h for the statistics' fields, so a setting or field
added in C++ is checked here too (and one this script has no check for fails
it). For each setting: the Python method exists, the default is the header's,
a value set comes back, a clamped one is clamped at both ends, On/Off work.
Then the statistics: GetLastRenderStatisticName lists exactly the struct's
fields in order, an unknown name gives NaN and an error, and a small render
(under Xvfb) fills them in. And vtkDirectionalOcclusionMultiVolume's methods.
Exit code 1 on any failure.
"""

import math
import re
import sys

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED: " + message)


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def public_section(text):
    body = text[text.index("class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDirectionalOcclusionVolumeMapper"):]
    start = body.index("public:")
    return body[start:body.index("protected:")], body[body.index("protected:"):body.index("private:")]


def number(token, cls):
    token = token.strip()
    if re.match(r"^-?[0-9.]+f$", token):
        token = token[:-1]  # a float literal such as 1.0f
    try:
        return float(token)
    except ValueError:
        return float(getattr(cls, token))  # an enum value such as DISK_BLUR


def main():
    mapper_header, statistics_header = sys.argv[1:3]
    from vtkmodules.vtkCommonCore import vtkCommand
    from dovr import vtkDirectionalOcclusionMultiVolume, vtkDirectionalOcclusionVolumeMapper as M

    public, protected = public_section(strip_comments(open(mapper_header).read()))
    defaults = {name: value for _, name, value in
                re.findall(r"^\s*(int|double|float|bool|vtkTypeBool)\s+(\w+)\s*=\s*([^;]+);",
                           protected, re.M)}

    settings = {}  # name -> (type, low, high)
    for name, kind, low, high in re.findall(
            r"vtkSetClampMacro\(\s*(\w+)\s*,\s*(\w+)\s*,\s*([^,]+),\s*([^)]+)\)", public):
        settings[name] = (kind, low, high)
    for name, kind in re.findall(r"vtkSetMacro\(\s*(\w+)\s*,\s*(\w+)\s*\)", public):
        settings[name] = (kind, None, None)
    getters = dict(re.findall(r"vtkGetMacro\(\s*(\w+)\s*,\s*(\w+)\s*\)", public))
    booleans = set(re.findall(r"vtkBooleanMacro\(\s*(\w+)\s*,", public))
    check(len(settings) >= 20, "only %d settings found in %s" % (len(settings), mapper_header))
    # Getters whose setter is a plain method (it validates), checked below.
    plain_setters = {"DepthImageScalarType"}
    check(set(settings) == set(getters) - plain_setters,
          "settings without a getter or the reverse: %s"
          % sorted(set(settings) ^ (set(getters) - plain_setters)))

    mapper = M()
    for name, (kind, low, high) in sorted(settings.items()):
        setter, getter = getattr(mapper, "Set" + name, None), getattr(mapper, "Get" + name, None)
        if setter is None or getter is None:
            check(False, "%s: Set%s/Get%s missing in Python" % (name, name, name))
            continue
        cast = {"int": int, "double": float, "float": float, "bool": bool,
                "vtkTypeBool": bool}.get(kind)
        if cast is None:
            check(False, "%s: no check for type %s" % (name, kind))
            continue
        if name in defaults:
            expected = defaults[name]
            expected = {"true": True, "false": False}.get(expected, expected)
            if isinstance(expected, str):
                expected = number(expected, M)
            check(cast(getter()) == cast(expected),
                  "%s: default %r, header says %r" % (name, getter(), expected))
        else:
            check(False, "%s: no default in the header's protected section" % name)
        if kind in ("bool", "vtkTypeBool"):
            for value in (True, False, True):
                setter(value)
                check(bool(getter()) == value, "%s: set %r, got %r" % (name, value, getter()))
            if name in booleans:
                getattr(mapper, name + "On")()
                check(bool(getter()), "%sOn did not turn it on" % name)
                getattr(mapper, name + "Off")()
                check(not getter(), "%sOff did not turn it off" % name)
            continue
        lo, hi = number(low, M), number(high, M)
        inside = cast(lo + (hi - lo) / 2) if hi - lo < 1e6 else cast(lo + 1)
        setter(inside)
        check(getter() == inside, "%s: set %r, got %r" % (name, inside, getter()))
        setter(cast(lo - 1))
        check(getter() == cast(lo), "%s: below %r not clamped (%r)" % (name, lo, getter()))
        setter(cast(hi * 2 + 1))
        check(getter() == cast(hi), "%s: above %r not clamped (%r)" % (name, hi, getter()))

    # The plain methods of the public section: each needs a check below.
    plain = set(re.findall(r"\b((?:Set|Get)\w+)\s*\(", public))
    plain -= {"Set" + n for n in settings} | {"Get" + n for n in getters}
    checked = {"SetOcclusionModeToDiskBlur", "SetOcclusionModeToStraightLines",
               "GetFloatImage", "GetLastRenderStatistic", "GetNumberOfLastRenderStatistics",
               "GetLastRenderStatisticName", "GetBoundsFromPort", "SetMaskInput",
               "GetMaskInput", "SetMaskTypeToBinary", "SetMaskTypeToLabelMap",
               "SetIndependentComponentMixingToExtinction",
               "SetIndependentComponentMixingToOpacityWeighted",
               "SetDepthImageScalarType", "SetDepthImageScalarTypeToUnsignedChar",
               "SetDepthImageScalarTypeToUnsignedShort", "SetDepthImageScalarTypeToFloat",
               "GetColorImage", "GetDepthImage", "SetController", "GetController",
               "SetPieceExtent", "GetPieceExtent", "SetWholeBounds", "GetWholeBounds",
               "GetBounds"}
    cxx_only = {"GetLastRenderStatistics"}  # the struct; Python has GetLastRenderStatistic
    check(plain <= checked | cxx_only, "no Python check for %s" % sorted(plain - checked - cxx_only))
    for name in sorted(plain & checked):
        check(hasattr(mapper, name), "%s missing in Python" % name)
    mapper.SetOcclusionModeToDiskBlur()
    check(mapper.GetOcclusionMode() == M.DISK_BLUR, "SetOcclusionModeToDiskBlur")
    mapper.SetOcclusionModeToStraightLines()
    check(mapper.GetOcclusionMode() == M.STRAIGHT_LINES, "SetOcclusionModeToStraightLines")
    mapper.SetMaskTypeToBinary()
    check(mapper.GetMaskType() == M.BINARY_MASK, "SetMaskTypeToBinary")
    mapper.SetMaskTypeToLabelMap()
    check(mapper.GetMaskType() == M.LABEL_MAP_MASK, "SetMaskTypeToLabelMap")
    mapper.SetIndependentComponentMixingToExtinction()
    check(mapper.GetIndependentComponentMixing() == M.EXTINCTION_MIXING,
          "SetIndependentComponentMixingToExtinction")
    mapper.SetIndependentComponentMixingToOpacityWeighted()
    check(mapper.GetIndependentComponentMixing() == M.OPACITY_WEIGHTED_MIXING,
          "SetIndependentComponentMixingToOpacityWeighted")
    from vtkmodules.vtkCommonDataModel import vtkImageData
    mask = vtkImageData()
    mapper.SetMaskInput(mask)
    check(mapper.GetMaskInput() is mask, "SetMaskInput/GetMaskInput")
    mapper.SetMaskInput(None)
    check(mapper.GetMaskInput() is None, "SetMaskInput(None)")
    from vtkmodules.vtkCommonCore import VTK_DOUBLE, VTK_FLOAT, VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT
    check(mapper.GetDepthImageScalarType() == VTK_FLOAT, "DepthImageScalarType: default float")
    mapper.SetDepthImageScalarTypeToUnsignedChar()
    check(mapper.GetDepthImageScalarType() == VTK_UNSIGNED_CHAR, "SetDepthImageScalarTypeToUnsignedChar")
    mapper.SetDepthImageScalarTypeToUnsignedShort()
    check(mapper.GetDepthImageScalarType() == VTK_UNSIGNED_SHORT,
          "SetDepthImageScalarTypeToUnsignedShort")
    mapper.SetDepthImageScalarTypeToFloat()
    check(mapper.GetDepthImageScalarType() == VTK_FLOAT, "SetDepthImageScalarTypeToFloat")
    type_errors = []
    tag = mapper.AddObserver(vtkCommand.ErrorEvent, lambda *_: type_errors.append(1))
    mapper.SetDepthImageScalarType(VTK_DOUBLE)
    check(mapper.GetDepthImageScalarType() == VTK_FLOAT and len(type_errors) == 1,
          "SetDepthImageScalarType(VTK_DOUBLE): refused with an error")
    mapper.SetDepthImageScalarType(VTK_UNSIGNED_SHORT)
    check(mapper.GetDepthImageScalarType() == VTK_UNSIGNED_SHORT, "SetDepthImageScalarType")
    mapper.SetDepthImageScalarTypeToFloat()
    before = vtkImageData()
    mapper.GetColorImage(before)
    mapper.GetDepthImage(before)
    check(len(type_errors) == 3 and before.GetNumberOfPoints() == 0,
          "GetColorImage/GetDepthImage before a RenderToImage render: errors, image untouched")
    mapper.RemoveObserver(tag)

    # Processes: a controller of one process shares nothing; the piece's
    # extent and the whole image's bounds are kept as given (unset: empty).
    from vtkmodules.vtkParallelCore import vtkDummyController
    check(mapper.GetController() is None, "Controller: default None")
    controller = vtkDummyController()
    mapper.SetController(controller)
    check(mapper.GetController() is controller and not mapper.SharesOcclusion(),
          "SetController: one process shares nothing")
    mapper.SetController(None)
    check(tuple(mapper.GetPieceExtent()) == (0, -1, 0, -1, 0, -1), "PieceExtent: default unset")
    mapper.SetPieceExtent((0, 4, 0, 4, 0, 4))
    check(tuple(mapper.GetPieceExtent()) == (0, 4, 0, 4, 0, 4), "SetPieceExtent")
    mapper.SetPieceExtent((0, -1, 0, -1, 0, -1))
    check(tuple(mapper.GetPieceExtent()) == (0, -1, 0, -1, 0, -1), "SetPieceExtent(empty)")
    mapper.SetWholeBounds((0.0, 1.0, 0.0, 2.0, 0.0, 3.0))
    check(tuple(mapper.GetWholeBounds()) == (0.0, 1.0, 0.0, 2.0, 0.0, 3.0), "SetWholeBounds")
    mapper.SetWholeBounds((1.0, -1.0, 1.0, -1.0, 1.0, -1.0))
    check(tuple(mapper.GetWholeBounds()) == (1.0, -1.0, 1.0, -1.0, 1.0, -1.0),
          "SetWholeBounds(empty)")
    no_input = mapper.GetBounds()
    check(no_input is not None and len(no_input) == 6, "GetBounds without an input")

    # Statistics: the names are the struct's fields, in order.
    fields = re.findall(r"^\s*(?:int|double|bool)\s+(\w+)\s*=",
                        strip_comments(open(statistics_header).read()), re.M)
    names = [M.GetLastRenderStatisticName(i) for i in range(M.GetNumberOfLastRenderStatistics())]
    check(names == fields, "statistic names %s, fields of the struct %s" % (names, fields))
    check(M.GetLastRenderStatisticName(-1) is None and
          M.GetLastRenderStatisticName(len(names)) is None, "names outside the range")
    errors = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda *_: errors.append(1))
    check(math.isnan(mapper.GetLastRenderStatistic("NoSuchStatistic")) and len(errors) == 1,
          "an unknown statistic gives NaN and one error")
    check(all(mapper.GetLastRenderStatistic(n) == 0.0 for n in
              ("NumberOfSlices", "EyePasses", "OcclusionPasses")), "counters before a render")

    # A small render fills them in.
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
    from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow,
                                             vtkRenderer, vtkVolume, vtkVolumeProperty)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

    source = vtkRTAnalyticSource()
    source.SetWholeExtent(-8, 8, -8, 8, -8, 8)
    source.Update()
    opacity, colour = vtkPiecewiseFunction(), vtkColorTransferFunction()
    opacity.AddPoint(100.0, 0.0)
    opacity.AddPoint(260.0, 0.8)
    colour.AddRGBPoint(100.0, 1.0, 1.0, 1.0)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    mapper = M()
    del errors[:]
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda *_: errors.append(1))
    mapper.SetInputConnection(source.GetOutputPort())
    mapper.CaptureFloatImageOn()
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(48, 40)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    window.Render()
    stats = {n: mapper.GetLastRenderStatistic(n) for n in names}
    print("statistics: " + " ".join("%s=%g" % kv for kv in stats.items()))
    check(not errors, "the render reported errors")
    check(stats["NumberOfSlices"] > 0 and stats["EyePasses"] >= 1 and
          stats["OcclusionPasses"] >= 1 and stats["SampleDistance"] > 0 and
          stats["Seconds"] > 0 and stats["TotalVolumeUploads"] >= 1 and
          stats["Blocks"] >= stats["EmptyBlocks"], "statistics after a render")
    image = mapper.GetFloatImage()
    check(image is not None and image.GetDimensions()[:2] == (48, 40) and
          image.GetPointData().GetScalars().GetNumberOfComponents() == 4,
          "GetFloatImage: a 48x40 RGBA image")
    bounds = [0.0] * 6
    check(mapper.GetBoundsFromPort(0, bounds) and
          bounds == list(source.GetOutput().GetBounds()), "GetBoundsFromPort(0): %s" % bounds)
    check(not mapper.GetBoundsFromPort(1, bounds), "GetBoundsFromPort(1) with nothing there")
    mapper.DirectionalOcclusionOff()
    window.Render()
    check(mapper.GetLastRenderStatistic("OcclusionPasses") == 0,
          "occlusion off: no occlusion passes")
    mapper.RenderToImageOn()
    window.Render()
    colour_image, depth_image = vtkImageData(), vtkImageData()
    mapper.GetColorImage(colour_image)
    mapper.GetDepthImage(depth_image)
    check(not errors and colour_image.GetDimensions() == (48, 40, 1) and
          colour_image.GetNumberOfScalarComponents() == 4 and
          depth_image.GetDimensions() == (48, 40, 1) and
          depth_image.GetNumberOfScalarComponents() == 1 and
          0.0 < depth_image.GetScalarRange()[0] < 1.0 == depth_image.GetScalarRange()[1],
          "GetColorImage/GetDepthImage after a RenderToImage render: 48x40, RGBA and depth %s"
          % (depth_image.GetScalarRange(),))
    mapper.RenderToImageOff()

    # The multi-volume.
    multi = vtkDirectionalOcclusionMultiVolume()
    multi.SetMapper(mapper)
    multi.SetVolume(volume, 0)
    check(multi.GetVolume(0) is volume and multi.GetVolume(1) is None and
          multi.GetNumberOfVolumes() == 1, "SetVolume/GetVolume/GetNumberOfVolumes")
    check(multi.GetProperty() is prop, "GetProperty is the first member's")
    check(list(multi.GetBounds()) == list(volume.GetBounds()), "GetBounds")
    multi.RemoveVolume(0)
    check(multi.GetNumberOfVolumes() == 0, "RemoveVolume")

    print("%d settings, %d statistics checked; %s" % (len(settings), len(names),
                                                      "FAILED" if failures else "ok"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
