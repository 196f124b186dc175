#include "dovrOptions.h"

#include "dovrPresets.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dovr
{

const char* const HelpText = R"HELP(Usage: dovr-render [INPUT] [options]

Renders a volume with vtkDirectionalOcclusionVolumeMapper (or, to compare,
VTK's GPU ray caster) in a vtkRenderWindow and writes the image.

INPUT                 .mhd/.mha, .nii/.nii.gz, .nrrd/.nhdr, .vti or .slc
                      with one-component point scalars (NIfTI scl_slope and
                      scl_inter are applied). Without INPUT: the CT head
                      $DOVR_DATA_DIR/cranium_ct.mhd (DOVR_DATA_DIR defaults
                      to ${XDG_CACHE_HOME:-$HOME/.cache}/dovr), fetched with
                      the project's scripts/fetch-data.sh when missing.

Output
  -o FILE             PNG (default dovr.png; by default none is written with
                      --exr, --frames or --interactive)
  --exr FILE          linear float RGBA OpenEXR, FLOAT channels R,G,B,A.
                      do: the mapper's premultiplied float image composited
                      over the background in float, rgb = C + (1 - A) * bg,
                      A = 1. raycast*: the window read back with
                      GetRGBAPixelData, so 8-bit precision only; A = 1.
  --size W H          window size in pixels, 1..16384 (default 512 512)
  --background R,G,B  background colour, components in [0,1] (default 0.08,0.08,0.1)

Mapper
  --mapper M          do (default): vtkDirectionalOcclusionVolumeMapper.
                      raycast: vtkOpenGLGPUVolumeRayCastMapper, compositing.
                      raycast-shadows: the same with VTK's volumetric
                      shadows: GlobalIlluminationReach 0.5,
                      VolumetricScatteringBlending 1.0 and shading forced on.
                      The ray casters run with AutoAdjustSampleDistances and
                      LockSampleDistanceToInputSpacing off, at the sample
                      distance the do mapper uses.
  --sample-distance D slice/sample spacing in world units, >= 0; 0 or absent:
                      the smallest voxel spacing
  --blend MODE        composite (default: directional occlusion), mip
                      (maximum intensity), minip (minimum intensity),
                      average, additive, iso (isosurfaces, with
                      directional occlusion) or slice (the volume on a
                      plane), vtkVolumeMapper's blend modes as VTK
                      defines them; the others ignore the occlusion
  --iso V[,V...]      isosurface values in data units, at most 16 (--blend
                      iso; default: the first scalar where the preset's
                      opacity reaches half its maximum)
  --slice ox,oy,oz,nx,ny,nz
                      the slice plane (--blend slice; default: through the
                      volume's centre, facing the default camera)
  --average-range LO,HI
                      scalars the average counts (--blend average; default
                      all)
  --cone-angle DEG    occlusion cone half-angle, 0..89 (default 30; do only)
  --kernel N          cone directions (straight-lines: rounded up to a
                      multiple of 4, at most 16) or disk taps (disk-blur),
                      1..64 (default 8; do only)
  --no-occlusion      plain emission-absorption compositing (do only)
  --occlusion-mode M  straight-lines (default): one transmittance per cone
                      direction, followed along straight lines (converges
                      to the model). disk-blur: Schott et al.'s recursive
                      disk blur, the default before (do only)
  --no-preintegration classify each slab at its middle instead of from the
                      scalars at its two ends (default on; do only)
  --old-defaults      the mapper's defaults before issue 12 (disk-blur,
                      --occlusion-image-sample-distance 4, --near-field 0,
                      --no-preintegration), to compare; later options
                      still apply (do only)
  --occlusion-image-sample-distance N
                      pixels between two occlusion samples, 0..8 (default
                      0: automatic, an occlusion texel about 2.5 voxels
                      wide; do only)
  --slices-per-occlusion-update N
                      slices one occlusion update spans, 1..7 (default 4;
                      1 is the paper's update). straight-lines with D
                      directions allows at most 8 - D/4 (do only)
  --near-field N      slabs in front of each sample whose occlusion the eye
                      pass adds at full resolution, -1..32 (default 0: none;
                      -1: automatic, an occlusion texel's width; do only)
  --no-jittering      no per-pixel sample offset (default on; do only)
  --no-occlusion-prefilter
                      with --occlusion-image-sample-distance above 1, the
                      occlusion point-samples the volume instead of reading
                      its extinction averaged over 2^3 voxels (default on;
                      do only)
  --no-early-ray-termination
                      rays go on past opacity 0.998 and the sweep does not
                      stop early (default on; do only)
  --no-empty-space-skipping
                      no jumps over transparent 8^3 blocks (default on;
                      do only)
  --no-tight-slicing  slices cover the whole volume box rather than the box
                      cut by the clipping planes (default on; do only)
  --no-lod            no level of detail while interacting
                      (AutoAdjustSampleDistances; default on; do only; it
                      acts in --interactive while a button is down)
  --print-settings    after rendering, print the mapper's settings as it
                      holds them ("settings: ...") and, for do, the
                      counters of the last frame ("last-frame: ...")

Transfer function
  --preset NAME       ct-skin, ct-bone or mri (default: ct-skin when the
                      scalar range goes below -500, else mri). CT presets
                      are in Hounsfield units, mri follows the scalar range.
  --tf FILE           transfer-function file layered over the preset
                      (format: docs/tf-format.md)
  --shade             Phong shading on (default off)
  --light-azimuth A   adds a light in place of the headlight, A degrees about
                      the camera's view-up from the view direction (as
                      vtkLightKit's key light: a camera light that turns with
                      the camera); repeatable, at most 6 lights
  --light-elevation E the last added light's elevation, degrees toward the
                      view-up (default 0)
  --light-color R,G,B the last added light's diffuse and specular colour,
                      each in [0, 1] (default 1,1,1)
  --shadowing-lights N how many lights cast directional occlusion toward
                      themselves (docs/lights.md): -1 all, 0 none (only the
                      eye cone), N the first N; default all the
                      --light-azimuth lights, none without any (do only)
  --light-cone DEG    half-angle of each shadowing light's cone, 0..60: 0
                      hard shadows (default 30; do only)
  --light-volume V    voxels per texel of each shadowing light's visibility
                      volume, 0.5..8 (default: the mapper's; do only)
  --light-fixed       the --light-azimuth lights are placed from the first
                      camera and then stay in the scene (scene lights) while
                      the camera moves (--frames, --interactive)

Camera (by default the camera looks along -y with +z up, after ResetCamera
on the volume: the CT head is seen from the front, face upright)
  --azimuth A         degrees about the view-up axis, applied after the
                      default orientation (default 0)
  --elevation E       degrees, after the azimuth (default 0)
  --zoom Z            camera zoom, > 0 (default 1.5)
  --parallel          parallel projection
  --clip ox,oy,oz,nx,ny,nz
                      clipping plane through (ox,oy,oz) with normal
                      (nx,ny,nz), world coordinates; keeps the side the
                      normal points to; repeatable

Modes
  --frames N          render N frames (1..100000) after one untimed warm-up
                      frame, turning the camera 1 degree in azimuth per
                      frame, glFinish after each; the last line printed is
                      "ms/frame median=X min=Y frames=N". -o is written at
                      the end only if given.
  --update-rate FPS   with --frames: the frame rate the window asks for, as
                      an interaction does (0.001..1000; the mappers' level
                      of detail then spreads the slices; default: none,
                      full quality)
  --interactive       open a window to explore the volume: trackball camera
                      (left drag rotates, middle pans, right or wheel
                      zooms) and a clipping-plane widget through the
                      centre (one more clipping plane; drag the plane to
                      push it, its arrow to turn it). The text at the
                      bottom shows ms/frame and the settings. While a
                      button is down the window asks for 10 frames/s and
                      the do mapper spreads its slices to keep up; at
                      rest it renders at full quality. Keys:
                        , .   cone angle -/+ 5 degrees, 0..89 (do only)
                        [ ]   sample distance finer/coarser (x 1/1.25, x 1.25)
                        o     occlusion mode disk blur/straight lines (do only)
                        d     directional occlusion on/off (do only)
                        n N   next/previous preset (colour and opacity; the
                              --tf layer goes, shading stays)
                        x z   add (at most 4) / remove the last plane widget
                        h     list the keys;  r reset the camera;  q quit
                      -o, if given, is written from the first frame (with
                      the widget and the text)
  --print-data-dir    print the data folder (DOVR_DATA_DIR, else
                      $XDG_CACHE_HOME/dovr, else $HOME/.cache/dovr, made
                      absolute) and exit
  -h, --help          show this text

On success prints "wrote FILE (WxH, mapper=M, slices=S, sample-distance=D)"
(slices=0 for the ray casters, which sample along rays). On failure prints one
line "dovr-render: error: ..." on stderr, writes no file and exits with 1,
or 2 for command-line errors.
)HELP";

//------------------------------------------------------------------------------
std::string OneLine(const std::string& text)
{
  std::string line = text;
  for (char& c : line)
  {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
    {
      c = '?'; // a newline or escape from a file name or argument
    }
  }
  return line;
}

//------------------------------------------------------------------------------
void Fail(const std::string& message)
{
  throw Failure{ ExitError, OneLine(message) };
}

namespace
{
[[noreturn]] void Usage(const std::string& message)
{
  throw Failure{ ExitUsage, OneLine(message) + " (see --help)" };
}

double ToDouble(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v))
  {
    Usage(option + ": '" + text + "' is not a number");
  }
  return v;
}

double ToDoubleIn(const std::string& option, const std::string& text, double lo, double hi)
{
  const double v = ToDouble(option, text);
  if (v < lo || v > hi)
  {
    char range[128];
    std::snprintf(range, sizeof(range), "[%g, %g]", lo, hi);
    Usage(option + ": " + text + " is out of range " + range);
  }
  return v;
}

int ToInt(const std::string& option, const std::string& text, int lo, int hi)
{
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || errno != 0 || end != text.c_str() + text.size())
  {
    Usage(option + ": '" + text + "' is not an integer");
  }
  if (v < lo || v > hi)
  {
    Usage(option + ": " + text + " is out of range [" + std::to_string(lo) + ", " +
      std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

// Comma-separated numbers, as many as given (at least one).
std::vector<double> ToNumbers(const std::string& option, const std::string& text)
{
  std::vector<double> values;
  size_t start = 0;
  while (true)
  {
    const size_t comma = text.find(',', start);
    values.push_back(ToDouble(option, text.substr(start, comma - start)));
    if (comma == std::string::npos)
    {
      return values;
    }
    start = comma + 1;
  }
}

std::vector<double> ToList(const std::string& option, const std::string& text, size_t count)
{
  const std::vector<double> values = ToNumbers(option, text);
  if (values.size() != count)
  {
    Usage(option + ": expected " + std::to_string(count) + " comma-separated numbers, got '" +
      text + "'");
  }
  return values;
}
} // namespace

//------------------------------------------------------------------------------
namespace
{
const char* const BlendNames[] = { "composite", "mip", "minip", "average", "additive", "iso",
  "slice" };
}

std::string BlendModeName(int mode)
{
  return mode >= 0 && mode < 7 ? BlendNames[mode] : "blend-" + std::to_string(mode);
}

bool BlendModeFromName(const std::string& name, int* mode)
{
  const char* const* names = BlendNames;
  for (int m = 0; m < 7; ++m)
  {
    if (name == names[m])
    {
      if (mode)
      {
        *mode = m; // vtkVolumeMapper's COMPOSITE_BLEND ... ISOSURFACE_BLEND
      }
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
Options ParseCommandLine(int argc, const char* const argv[])
{
  Options opt;
  bool sawPositional = false;
  bool optionsEnded = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    // The next value of an option that takes one.
    auto value = [&](int n = 0) -> std::string
    {
      if (i + 1 + n >= argc)
      {
        Usage(
          arg + " needs " + (n == 0 ? std::string("a value") : std::to_string(n + 1) + " values"));
      }
      return argv[i + 1 + n];
    };

    if (optionsEnded || arg.empty() || arg[0] != '-' || arg == "-")
    {
      if (sawPositional)
      {
        Usage("more than one INPUT given ('" + opt.Input + "', '" + arg + "')");
      }
      opt.Input = arg;
      sawPositional = true;
    }
    else if (arg == "--")
    {
      optionsEnded = true;
    }
    else if (arg == "-h" || arg == "--help")
    {
      opt.Help = true;
      return opt;
    }
    else if (arg == "-o")
    {
      opt.Png = value();
      opt.PngGiven = true;
      ++i;
    }
    else if (arg == "--exr")
    {
      opt.Exr = value();
      ++i;
    }
    else if (arg == "--size")
    {
      const std::string w = value(0), h = value(1);
      opt.Width = ToInt(arg, w, 1, 16384);
      opt.Height = ToInt(arg, h, 1, 16384);
      i += 2;
    }
    else if (arg == "--mapper")
    {
      opt.Mapper = value();
      if (opt.Mapper != "do" && opt.Mapper != "raycast" && opt.Mapper != "raycast-shadows")
      {
        Usage("--mapper: unknown mapper '" + opt.Mapper + "' (do, raycast, raycast-shadows)");
      }
      ++i;
    }
    else if (arg == "--preset")
    {
      opt.Preset = value();
      const auto& names = dovr::PresetNames();
      if (std::find(names.begin(), names.end(), opt.Preset) == names.end())
      {
        std::string list;
        for (const auto& n : names)
        {
          list += (list.empty() ? "" : ", ") + n;
        }
        Usage("--preset: unknown preset '" + opt.Preset + "' (" + list + ")");
      }
      ++i;
    }
    else if (arg == "--tf")
    {
      opt.TFFile = value();
      ++i;
    }
    else if (arg == "--cone-angle")
    {
      opt.ConeAngle = ToDoubleIn(arg, value(), 0.0, 89.0);
      ++i;
    }
    else if (arg == "--sample-distance")
    {
      opt.SampleDistance = ToDoubleIn(arg, value(), 0.0, 1.0e30);
      ++i;
    }
    else if (arg == "--kernel")
    {
      opt.Kernel = ToInt(arg, value(), 1, 64);
      ++i;
    }
    else if (arg == "--no-occlusion")
    {
      opt.Occlusion = false;
    }
    else if (arg == "--shade")
    {
      opt.Shade = true;
    }
    else if (arg == "--light-azimuth")
    {
      if (opt.Lights.size() == 6)
      {
        Usage("--light-azimuth: at most 6 lights");
      }
      LightOption light;
      light.Azimuth = ToDouble(arg, value());
      opt.Lights.push_back(light);
      ++i;
    }
    else if (arg == "--shadowing-lights")
    {
      opt.ShadowingLights = ToInt(arg, value(), -1, 6);
      ++i;
    }
    else if (arg == "--light-cone")
    {
      opt.LightCone = ToDoubleIn(arg, value(), 0.0, 60.0);
      ++i;
    }
    else if (arg == "--light-fixed")
    {
      opt.LightFixed = true;
    }
    else if (arg == "--light-volume")
    {
      opt.LightVolume = ToDoubleIn(arg, value(), 0.5, 8.0);
      ++i;
    }
    else if (arg == "--light-elevation" || arg == "--light-color")
    {
      if (opt.Lights.empty())
      {
        Usage(arg + ": give --light-azimuth first (it adds the light this sets)");
      }
      if (arg == "--light-elevation")
      {
        opt.Lights.back().Elevation = ToDouble(arg, value());
      }
      else
      {
        const auto rgb = ToList(arg, value(), 3);
        for (int c = 0; c < 3; ++c)
        {
          if (rgb[c] < 0.0 || rgb[c] > 1.0)
          {
            Usage(arg + ": components must be in [0, 1], got '" + std::string(argv[i + 1]) + "'");
          }
          opt.Lights.back().Color[c] = rgb[c];
        }
      }
      ++i;
    }
    else if (arg == "--background")
    {
      const auto rgb = ToList(arg, value(), 3);
      for (int c = 0; c < 3; ++c)
      {
        if (rgb[c] < 0.0 || rgb[c] > 1.0)
        {
          Usage(
            "--background: components must be in [0, 1], got '" + std::string(argv[i + 1]) + "'");
        }
        opt.Background[c] = rgb[c];
      }
      ++i;
    }
    else if (arg == "--azimuth")
    {
      opt.Azimuth = ToDouble(arg, value());
      ++i;
    }
    else if (arg == "--elevation")
    {
      opt.Elevation = ToDouble(arg, value());
      ++i;
    }
    else if (arg == "--zoom")
    {
      opt.Zoom = ToDoubleIn(arg, value(), 1.0e-3, 1.0e3);
      ++i;
    }
    else if (arg == "--parallel")
    {
      opt.Parallel = true;
    }
    else if (arg == "--clip")
    {
      const auto p = ToList(arg, value(), 6);
      if (p[3] == 0.0 && p[4] == 0.0 && p[5] == 0.0)
      {
        Usage("--clip: the normal must not be zero");
      }
      opt.Clips.push_back({ p[0], p[1], p[2], p[3], p[4], p[5] });
      ++i;
    }
    else if (arg == "--frames")
    {
      opt.Frames = ToInt(arg, value(), 1, 100000);
      ++i;
    }
    else if (arg == "--update-rate")
    {
      opt.UpdateRate = ToDoubleIn(arg, value(), 0.001, 1000.0);
      ++i;
    }
    else if (arg == "--interactive")
    {
      opt.Interactive = true;
    }
    else if (arg == "--blend")
    {
      opt.Blend = value();
      if (!BlendModeFromName(opt.Blend))
      {
        Usage("--blend: unknown mode '" + opt.Blend +
          "' (composite, mip, minip, average, additive, iso, slice)");
      }
      ++i;
    }
    else if (arg == "--iso")
    {
      opt.IsoValues = ToNumbers(arg, value());
      if (opt.IsoValues.size() > 16)
      {
        Usage("--iso: at most 16 values, got " + std::to_string(opt.IsoValues.size()));
      }
      ++i;
    }
    else if (arg == "--slice")
    {
      const auto p = ToList(arg, value(), 6);
      if (p[3] == 0.0 && p[4] == 0.0 && p[5] == 0.0)
      {
        Usage("--slice: the normal must not be zero");
      }
      opt.SlicePlane = { p[0], p[1], p[2], p[3], p[4], p[5] };
      opt.SlicePlaneGiven = true;
      ++i;
    }
    else if (arg == "--average-range")
    {
      const auto range = ToList(arg, value(), 2);
      if (!(range[0] <= range[1]))
      {
        Usage("--average-range: LO must not exceed HI, got '" + std::string(argv[i + 1]) + "'");
      }
      opt.AverageRange = { range[0], range[1] };
      opt.AverageRangeGiven = true;
      ++i;
    }
    else if (arg == "--occlusion-mode")
    {
      opt.OcclusionMode = value();
      if (opt.OcclusionMode != "disk-blur" && opt.OcclusionMode != "straight-lines")
      {
        Usage(
          "--occlusion-mode: unknown mode '" + opt.OcclusionMode + "' (disk-blur, straight-lines)");
      }
      ++i;
    }
    else if (arg == "--occlusion-image-sample-distance")
    {
      opt.OcclusionImageSampleDistance = ToInt(arg, value(), 0, 8);
      ++i;
    }
    else if (arg == "--slices-per-occlusion-update")
    {
      opt.SlicesPerOcclusionUpdate = ToInt(arg, value(), 1, 7);
      ++i;
    }
    else if (arg == "--no-preintegration")
    {
      opt.PreIntegration = false;
    }
    else if (arg == "--old-defaults")
    {
      opt.OcclusionMode = "disk-blur";
      opt.OcclusionImageSampleDistance = 4;
      opt.NearFieldSlices = 0;
      opt.PreIntegration = false;
    }
    else if (arg == "--near-field")
    {
      opt.NearFieldSlices = ToInt(arg, value(), -1, 32);
      ++i;
    }
    else if (arg == "--no-jittering")
    {
      opt.Jittering = false;
    }
    else if (arg == "--no-occlusion-prefilter")
    {
      opt.OcclusionPrefilter = false;
    }
    else if (arg == "--no-early-ray-termination")
    {
      opt.EarlyRayTermination = false;
    }
    else if (arg == "--no-empty-space-skipping")
    {
      opt.EmptySpaceSkipping = false;
    }
    else if (arg == "--no-tight-slicing")
    {
      opt.TightSlicing = false;
    }
    else if (arg == "--no-lod")
    {
      opt.LevelOfDetail = false;
    }
    else if (arg == "--print-settings")
    {
      opt.PrintSettings = true;
    }
    else if (arg == "--print-data-dir")
    {
      opt.PrintDataDir = true;
    }
    else
    {
      Usage("unknown option '" + arg + "'");
    }
  }

  if (opt.OcclusionMode == "straight-lines")
  {
    // The mapper's limit: eight colour attachments, D/4 of them for state.
    const int directions = std::min(16, (opt.Kernel + 3) / 4 * 4);
    const int most = 8 - directions / 4;
    if (opt.SlicesPerOcclusionUpdate > most)
    {
      Usage("--slices-per-occlusion-update: " + std::to_string(opt.SlicesPerOcclusionUpdate) +
        " is out of range [1, " + std::to_string(most) + "] for --occlusion-mode straight-lines " +
        "with " + std::to_string(directions) + " directions (--kernel " +
        std::to_string(opt.Kernel) + ")");
    }
  }
  if (!opt.IsoValues.empty() && opt.Blend != "iso")
  {
    Usage("--iso needs --blend iso");
  }
  if (opt.SlicePlaneGiven && opt.Blend != "slice")
  {
    Usage("--slice needs --blend slice");
  }
  if (opt.AverageRangeGiven && opt.Blend != "average")
  {
    Usage("--average-range needs --blend average");
  }
  if (opt.Frames > 0 && opt.Interactive)
  {
    Usage("--frames and --interactive cannot be combined");
  }
  if (!opt.PngGiven && opt.Exr.empty() && opt.Frames == 0 && !opt.Interactive)
  {
    opt.Png = "dovr.png";
  }
  if (!opt.Png.empty() && opt.Png == opt.Exr)
  {
    Usage("-o and --exr name the same file");
  }
  return opt;
}

} // namespace dovr
