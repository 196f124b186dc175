"""The "Directional Occlusion" representation follows the view's lights.

Loads the plugin, shows the CT head shaded, with directional occlusion off,
and changes the lights three times:
1. the Light Kit's key light is turned from azimuth 10 to 80 degrees;
2. a Light Inspector light is added: a red positional scene light at +x,
   which is the right of the picture;
3. that light is switched off;
4. the Light Kit off, a white directional Light Inspector light from +x,
   directional occlusion on: Shadowing Lights 1 against 0.

After each change it renders the representation and checks:
- the key light's turn changes the picture by a clear margin;
- the red light adds red, more than green and blue, and more on the right
  half, where it stands, than on the left;
- switching the light off gives back the picture from before it was added;
- the casting light leaves less of its light on the half of the picture
  away from it than on the half facing it.

ParaView's own "Volume" representation (VTK's GPU ray caster) is rendered
beside it with the same lights. The correlation of the two changes is
printed, not checked. VTK's two-sided lighting takes |n.l|, which also lights
the faces turned away from a light, and its ambient term with these lights
is the lights' ambient colour (docs/shading.md). So its pictures are not ours.
Usage: pvpython TestDirectionalOcclusionLights.py --plugin P --data CT.mhd
"""

import sys

from TestDirectionalOcclusionBlendModes import arguments, close, pixels, show_ct


def main():
    args = arguments()
    import numpy

    pv, reader, array, view, display, centre = show_ct(args)
    lut = pv.GetColorTransferFunction(array)
    lut.RGBPoints = [-900.0, 0.9, 0.9, 0.9, 700.0, 1.0, 1.0, 1.0]
    pwf = pv.GetOpacityTransferFunction(array)
    pwf.Points = [-1024.0, 0.0, 0.5, 0.0, 300.0, 0.0, 0.5, 0.0,
                  500.0, 0.8, 0.5, 0.0, 3000.0, 0.9, 0.5, 0.0]
    display.Shade = 1
    display.Specular = 0.3

    def both(name):
        display.Representation = "Directional Occlusion"
        display.DirectionalOcclusion = 0
        display.UpdateVTKObjects()
        ours = pixels(view, "%s/lights-%s-do.png" % (args.output, name))
        display.Representation = "Volume"
        display.UpdateVTKObjects()
        theirs = pixels(view, "%s/lights-%s-volume.png" % (args.output, name))
        return ours, theirs

    failures = 0

    def check(what, ok, detail):
        nonlocal failures
        print("%s: %s: %s" % ("ok    " if ok else "FAILED", what, detail))
        failures += 0 if ok else 1

    def follows(what, before, after):
        ours = (after[0] - before[0]).ravel()
        theirs = (after[1] - before[1]).ravel()
        change = float(numpy.sqrt(numpy.mean(ours ** 2)))
        correlation = float(numpy.corrcoef(ours, theirs)[0, 1])
        check(what + " changes the picture", change > 2.0,
              "our change %.2f (8-bit RMSE); VTK's %.2f, correlation with ours %.3f (not checked)"
              % (change, float(numpy.sqrt(numpy.mean(theirs ** 2))), correlation))
        return after[0] - before[0]

    start = both("kit")
    view.KeyLightAzimuth = 80.0
    turned = both("key80")
    follows("the Light Kit's key light turned to azimuth 80", start, turned)

    light = pv.AddLight(view=view)
    light.Coords = "Scene"
    light.Type = "Positional"
    light.Position = [centre[0] + 800.0, centre[1] - 400.0, centre[2]]
    light.FocalPoint = centre
    light.ConeAngle = 90.0
    light.DiffuseColor = [1.0, 0.0, 0.0]
    light.Intensity = 1.0
    red = both("red")
    added = follows("a red positional Light Inspector light", turned, red)
    gain = added.reshape(-1, 3).mean(axis=0)
    half = added.shape[1] // 2
    left = float(added[:, :half, 0].mean())
    right = float(added[:, half:, 0].mean())
    check("the red light adds red, most on its side",
          gain[0] > 1.0 and gain[0] > 3.0 * max(gain[1], gain[2], 0.0) and right > 1.5 * left,
          "mean gain R %.2f G %.2f B %.2f; red on the left half %.2f, right half %.2f"
          % (gain[0], gain[1], gain[2], left, right))

    light.Enable = 0
    off = both("off")
    back = float(numpy.abs(off[0] - turned[0]).max())
    check("switching the light off gives the picture before it", back <= 1.0,
          "largest difference %.1f (8-bit levels)" % back)
    pv.RemoveLight(light)

    # Shadows toward a Light Inspector light: the Light Kit off, a white
    # directional scene light from +x (the picture's right), directional
    # occlusion on. Casting (Shadowing Lights 1) against shading only (0):
    # the half away from the light keeps less of its light than the half
    # facing it, and the head's own shadow makes the picture darker.
    view.UseLight = 0
    sun = pv.AddLight(view=view)
    sun.Coords = "Scene"
    sun.Type = "Directional"
    sun.Position = [centre[0] + 800.0, centre[1], centre[2]]
    sun.FocalPoint = centre
    sun.DiffuseColor = [1.0, 1.0, 1.0]
    sun.Intensity = 1.0
    display.Representation = "Directional Occlusion"
    display.DirectionalOcclusion = 1
    display.LightConeAngle = 15.0
    display.ShadowingLights = 0
    display.UpdateVTKObjects()
    shaded = pixels(view, "%s/lights-sun-shaded.png" % args.output).astype(float)
    display.ShadowingLights = 1
    display.UpdateVTKObjects()
    cast = pixels(view, "%s/lights-sun-cast.png" % args.output).astype(float)
    half = cast.shape[1] // 2
    kept = [float(cast[:, part].sum() / max(shaded[:, part].sum(), 1.0))
            for part in (slice(0, half), slice(half, None))]
    check("a Light Inspector light casts shadows, on the side away from it",
          kept[0] < 0.8 * kept[1] and cast.mean() < shaded.mean(),
          "light kept casting: left half %.3f, right half %.3f; mean %.1f against %.1f"
          % (kept[0], kept[1], cast.mean(), shaded.mean()))
    pv.RemoveLight(sun)
    close(pv, display, view, reader)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
