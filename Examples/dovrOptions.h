/**
 * The command line of dovr-render: its options, their parser and the --help
 * text, plus the error type every part of the program throws.
 */

#ifndef dovrOptions_h
#define dovrOptions_h

#include <array>
#include <string>
#include <vector>

namespace dovr
{

// Exit codes.
constexpr int ExitError = 1; // bad input, failed render or write
constexpr int ExitUsage = 2; // bad command line

/** Thrown for every failure; main prints it as one "dovr-render: error:" line. */
struct Failure
{
  int Code;
  std::string Message;
};

/** `text` with control characters (newlines, escapes) replaced by '?'. */
std::string OneLine(const std::string& text);

/** Throws Failure{ ExitError, OneLine(message) }. */
[[noreturn]] void Fail(const std::string& message);

/** A light placed as vtkLightKit places its key light: a camera light. */
struct LightOption
{
  double Azimuth = 0.0;   ///< degrees, about the camera's view-up
  double Elevation = 0.0; ///< degrees, toward the view-up
  std::array<double, 3> Color = { 1.0, 1.0, 1.0 };
};

/** What the command line asked for; defaults as in --help. */
struct Options
{
  std::string Input;
  std::string Png;
  bool PngGiven = false;
  std::string Exr;
  int Width = 512;
  int Height = 512;
  std::string Mapper = "do";
  std::string Blend = "composite"; // BlendModeFromName's names
  std::vector<double> IsoValues;   // data units; empty: from the preset
  std::array<double, 2> AverageRange = { -1.0e300, 1.0e300 };
  bool AverageRangeGiven = false;
  std::array<double, 6> SlicePlane = { 0.0, 0.0, 0.0, 0.0, 1.0, 0.0 }; // origin, normal
  bool SlicePlaneGiven = false;
  std::string Preset; // empty: by scalar range
  std::string TFFile;
  double ConeAngle = 30.0;
  double SampleDistance = 0.0; // 0: smallest spacing
  int Kernel = 8;
  bool Occlusion = true;
  bool Shade = false;
  std::vector<LightOption> Lights; // empty: the renderer's headlight
  int ShadowingLights = -2;        // -2: all the --light-azimuth lights (none without)
  double LightCone = 30.0;         // degrees
  double LightVolume = 0.0;        // voxels per light-volume texel; 0: the mapper's default
  bool LightFixed = false;         // the lights stay in the scene as the camera moves
  double UpdateRate = 0.0;         // --frames: the window's DesiredUpdateRate (0: full quality)
  std::array<double, 3> Background = { 0.08, 0.08, 0.1 };
  double Azimuth = 0.0;
  double Elevation = 0.0;
  double Zoom = 1.5;
  bool Parallel = false;
  std::vector<std::array<double, 6>> Clips;
  int Frames = 0;
  bool Interactive = false;
  // The do mapper's knobs (vtkDirectionalOcclusionVolumeMapper.h).
  std::string OcclusionMode = "straight-lines"; // or "disk-blur"
  int OcclusionImageSampleDistance = 0;
  int SlicesPerOcclusionUpdate = 4;
  int NearFieldSlices = 0;
  bool PreIntegration = true;
  bool Jittering = true;
  bool OcclusionPrefilter = true;
  bool EarlyRayTermination = true;
  bool EmptySpaceSkipping = true;
  bool TightSlicing = true;
  bool LevelOfDetail = true; // AutoAdjustSampleDistances
  bool PrintSettings = false;
  bool PrintDataDir = false; // print DataDirectory() and stop
  bool Help = false;         // -h/--help seen: print HelpText and stop
};

/**
 * Whether `name` is a --blend mode (composite, mip, minip, average, additive,
 * iso, slice); if so and `mode` is given, sets it to vtkVolumeMapper's blend mode.
 */
bool BlendModeFromName(const std::string& name, int* mode = nullptr);

/** The --blend name of vtkVolumeMapper's blend mode `mode`. */
std::string BlendModeName(int mode);

/**
 * Parses the command line. Throws Failure{ ExitUsage, ... } when it is bad;
 * stops at -h/--help with Help set. Never exits the process.
 */
Options ParseCommandLine(int argc, const char* const argv[]);

/** The --help text. */
extern const char* const HelpText;

} // namespace dovr

#endif
