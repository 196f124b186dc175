#include "vtkDOShaderSource.h"

#include "vtkDOLimits.h"

#include "vtkDOCommon.h"
#include "vtkDOCompositeFS.h"
#include "vtkDOEyeFS.h"
#include "vtkDOLightFS.h"
#include "vtkDOOcclusionFS.h"
#include "vtkDOQuadVS.h"
#include "vtkDOSliceVS.h"
#include "vtkDOVolume.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

namespace
{
// Replaces every `from` in `text` by `to`.
void ReplaceAll(std::string& text, const std::string& from, const std::string& to)
{
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
  {
    text.replace(at, from.size(), to);
  }
}

// Index ranges of the //DOVR::Repeat<X> lines: [first, last) per placeholder.
using RepeatRanges = std::map<char, std::pair<int, int>>;

// Expands each "//DOVR::Repeat<X> text" line into one copy of text per index
// of X's range, @X@ replaced by the index. An unknown X is left as it is
// (the GLSL compiler then sees a comment).
std::string ExpandRepeats(const std::string& source, const RepeatRanges& ranges)
{
  static const std::string marker = "//DOVR::Repeat<";
  std::istringstream in(source);
  std::string out;
  std::string line;
  while (std::getline(in, line))
  {
    const size_t at = line.find(marker);
    const size_t close = at == std::string::npos ? at : at + marker.size() + 1;
    auto range = at == std::string::npos ? ranges.end() : ranges.find(line[at + marker.size()]);
    if (range == ranges.end() || close >= line.size() || line[close] != '>')
    {
      out += line + "\n";
      continue;
    }
    const std::string indent = line.substr(0, at);
    const std::string body = line.substr(close + 1 + (line[close + 1] == ' ' ? 1 : 0));
    const std::string placeholder = std::string("@") + range->first + "@";
    for (int i = range->second.first; i < range->second.second; ++i)
    {
      std::string copy = body;
      ReplaceAll(copy, placeholder, std::to_string(i));
      out += indent + copy + "\n";
    }
  }
  return out;
}

// What VTK's shader cache does to a shader before compiling it, for the two
// markers these shaders use: the version line, and one `out vec4 fragOutputN`
// per gl_FragData[N] (vtkShaderProgram binds those names to the draw buffers).
int Finalize(std::string& vertex, std::string& fragment)
{
  ReplaceAll(vertex, "//VTK::System::Dec", vtkDOShaderSource::Version());
  ReplaceAll(fragment, "//VTK::System::Dec", vtkDOShaderSource::Version());
  int outputs = 0;
  std::string declarations;
  for (;; ++outputs)
  {
    const std::string from = "gl_FragData[" + std::to_string(outputs) + "]";
    const std::string to = "fragOutput" + std::to_string(outputs);
    if (fragment.find(from) == std::string::npos)
    {
      break;
    }
    ReplaceAll(fragment, from, to);
    declarations += "out vec4 " + to + ";\n";
  }
  ReplaceAll(fragment, "//VTK::Output::Dec", declarations);
  return outputs;
}
}

bool vtkDOShaderSource::SliceFeatures::ClassifiesByGradient() const
{
  return std::any_of(this->Volumes.begin(), this->Volumes.end(),
    [](const VolumeFeatures& f)
    { return f.GradientOpacity || f.TransferFunction2D || f.LabelGradientOpacity; });
}

int vtkDOShaderSource::SliceFeatures::StateTargets() const
{
  return this->LineDirections > 0 ? this->LineDirections / vtkDOLimits::LineDirectionsPerTarget : 1;
}

std::string vtkDOShaderSource::Check(const SliceFeatures& f)
{
  const int volumes = static_cast<int>(f.Volumes.size());
  if (volumes < 1 || volumes > vtkDOLimits::MaximumNumberOfVolumes)
  {
    return "between 1 and " + std::to_string(vtkDOLimits::MaximumNumberOfVolumes) +
      " volumes are supported, not " + std::to_string(volumes);
  }
  for (const VolumeFeatures& v : f.Volumes)
  {
    if (v.Components < 1 || v.Components > 4)
    {
      return "volumes have 1 to 4 components, not " + std::to_string(v.Components);
    }
    if (v.Preintegrated &&
      (volumes > 1 || v.Components > 1 || v.GradientOpacity || v.TransferFunction2D))
    {
      return "pre-integration needs one volume of one component with a 1D transfer function "
             "and no gradient opacity";
    }
    if ((v.LabelMap || v.LabelGradientOpacity) &&
      (v.Components != 1 || v.TransferFunction2D || v.Preintegrated ||
        f.Blend != vtkDOLimits::CompositeBlend || f.PrefilteredExtinction ||
        (v.LabelGradientOpacity && !v.LabelMap)))
    {
      return "label maps need one component, a 1D transfer function, the composite blend, no "
             "pre-integration and no prefiltered extinction";
    }
  }
  if (f.Bricks < 1 || f.Bricks > vtkDOLimits::MaximumNumberOfBricks)
  {
    return "at most " + std::to_string(vtkDOLimits::MaximumNumberOfBricks) + " bricks";
  }
  if (f.ClipPlanes < 0 || f.ClipPlanes > vtkDOLimits::MaximumNumberOfClippingPlanes)
  {
    return "at most " + std::to_string(vtkDOLimits::MaximumNumberOfClippingPlanes) +
      " clipping planes";
  }
  if (f.LineDirections < 0 || f.LineDirections > vtkDOLimits::MaximumNumberOfLineDirections ||
    f.LineDirections % vtkDOLimits::LineDirectionsPerTarget != 0)
  {
    return "line directions must be a multiple of 4, at most " +
      std::to_string(vtkDOLimits::MaximumNumberOfLineDirections);
  }
  if (f.NearField < 0 || f.NearField > vtkDOLimits::MaximumNearFieldSlices)
  {
    return "a near field of 0 to " + std::to_string(vtkDOLimits::MaximumNearFieldSlices) + " slabs";
  }
  if (f.Blend < vtkDOLimits::CompositeBlend || f.Blend > vtkDOLimits::SliceBlend)
  {
    return "blend modes composite (0) to slice (6), not " + std::to_string(f.Blend);
  }
  const bool iso = f.Blend == vtkDOLimits::IsoSurfaceBlend;
  if (f.Blend != vtkDOLimits::CompositeBlend)
  {
    const VolumeFeatures& v = f.Volumes.front();
    // Isosurfaces take the occlusion passes (not their near field nor the
    // prefiltered extinction); the projections and the slice none.
    if (volumes > 1 || v.Preintegrated || v.TransferFunction2D || f.NearField > 0 ||
      f.PrefilteredExtinction ||
      (!iso && (f.Occlusion || f.ViewOcclusion || f.OpenRayTest || f.KernelTaps > 0)))
    {
      return "blend modes other than composite take one volume, a 1D transfer function, no "
             "pre-integration, and occlusion only for isosurfaces";
    }
    if (iso && (f.IsoValues < 1 || f.IsoValues > vtkDOLimits::MaximumNumberOfIsoValues))
    {
      return "the isosurface blend takes 1 to " +
        std::to_string(vtkDOLimits::MaximumNumberOfIsoValues) + " values";
    }
  }
  if (f.ShadowingLights < 0 || f.ShadowingLights > vtkDOLimits::MaximumNumberOfShadowingLights ||
    (f.ShadowingLights > 0 && !f.CastingLights))
  {
    return "0 to " + std::to_string(vtkDOLimits::MaximumNumberOfShadowingLights) +
      " lights with a visibility volume, all of them casting";
  }
  // The occlusion update's own (the eye pass has no kernel taps).
  const bool update = f.KernelTaps > 0;
  if (update &&
    (f.OcclusionStride < 1 ||
      f.StateTargets() + f.OcclusionStride > vtkDOLimits::MaximumNumberOfDrawBuffers))
  {
    return "an occlusion update writes at most " +
      std::to_string(vtkDOLimits::MaximumNumberOfDrawBuffers) + " draw buffers";
  }
  return std::string();
}

std::string vtkDOShaderSource::Defines(const SliceFeatures& f)
{
  std::ostringstream d;
  d << std::setprecision(9);
  if (f.Occlusion)
  {
    d << "#define DOVR_OCCLUSION\n";
  }
  if (f.KernelTaps > 0)
  {
    d << "#define DOVR_KERNEL_TAPS " << f.KernelTaps << "\n";
    d << "#define DOVR_OCCLUSION_STRIDE " << f.OcclusionStride << "\n";
    d << "#define DOVR_STATE_TARGETS " << f.StateTargets() << "\n";
    d << "#define DOVR_OUTPUTS " << f.StateTargets() + f.OcclusionStride << "\n";
    if (f.LineDirections > 0)
    {
      d << "#define DOVR_STRAIGHT_LINES\n#define DOVR_LINE_DIRECTIONS " << f.LineDirections << "\n";
      if (f.IncomingLines)
      {
        d << "#define DOVR_INCOMING_LINES\n";
      }
    }
    if (f.PrefilteredExtinction)
    {
      d << "#define DOVR_PREFILTERED_EXTINCTION\n";
    }
  }
  if (f.Shade)
  {
    d << "#define DOVR_SHADE\n#define DOVR_MAX_LIGHTS " << vtkDOLimits::MaximumNumberOfLights
      << "\n";
    if (f.PositionalLights)
    {
      d << "#define DOVR_POSITIONAL_LIGHTS\n";
    }
    if (f.NormalFromOpacity)
    {
      d << "#define DOVR_NORMAL_FROM_OPACITY\n";
    }
  }
  const int volumes = static_cast<int>(f.Volumes.size());
  d << "#define DOVR_VOLUMES " << volumes << "\n";
  if (volumes > 1)
  {
    d << "#define DOVR_MULTI\n";
    if (f.AlignedVolumes)
    {
      d << "#define DOVR_ALIGNED_VOLUMES\n";
    }
  }
  for (int v = 0; v < volumes; ++v)
  {
    const VolumeFeatures& volume = f.Volumes[v];
    d << "#define DOVR_COMPONENTS_" << v << " " << volume.Components << "\n";
    if (volume.Independent && volume.Components > 1)
    {
      d << "#define DOVR_INDEPENDENT_" << v << "\n";
      if (volume.OpacityWeighted)
      {
        d << "#define DOVR_OPACITY_WEIGHTED_" << v << "\n";
      }
    }
    if (volume.GradientOpacity)
    {
      d << "#define DOVR_GRADIENT_OPACITY_" << v << "\n";
    }
    if (volume.TransferFunction2D)
    {
      d << "#define DOVR_TF2D_" << v << "\n";
    }
    if (volume.Preintegrated)
    {
      d << "#define DOVR_PREINTEGRATED_" << v << "\n";
    }
    if (volume.LabelMap)
    {
      d << "#define DOVR_LABEL_MAP_" << v << "\n";
    }
    if (volume.LabelGradientOpacity)
    {
      d << "#define DOVR_LABEL_GRADIENT_OPACITY_" << v << "\n";
    }
  }
  if (f.Shade || f.ClassifiesByGradient())
  {
    d << "#define DOVR_GRADIENT\n";
  }
  if (f.ClipPlanes > 0)
  {
    d << "#define DOVR_CLIP_PLANES " << f.ClipPlanes << "\n";
  }
  if (f.Cropping)
  {
    d << "#define DOVR_CROPPING\n";
  }
  if (f.NearField > 0)
  {
    d << "#define DOVR_NEAR_FIELD\n"; // its length is a uniform
  }
  if (f.ViewOcclusion)
  {
    d << "#define DOVR_VIEW_OCCLUSION\n";
  }
  if (f.EmptySpaceSkipping)
  {
    d << "#define DOVR_EMPTY_SPACE_SKIPPING\n";
  }
  switch (f.Blend)
  {
    case vtkDOLimits::MaximumIntensityBlend:
      d << "#define DOVR_BLEND_MAXIMUM\n";
      break;
    case vtkDOLimits::MinimumIntensityBlend:
      d << "#define DOVR_BLEND_MINIMUM\n";
      break;
    case vtkDOLimits::AverageIntensityBlend:
      d << "#define DOVR_BLEND_AVERAGE\n";
      break;
    case vtkDOLimits::AdditiveBlend:
      d << "#define DOVR_BLEND_ADDITIVE\n";
      break;
    case vtkDOLimits::IsoSurfaceBlend:
      d << "#define DOVR_ISO_VALUES " << f.IsoValues << "\n";
      break;
    case vtkDOLimits::SliceBlend:
      d << "#define DOVR_BLEND_SLICE\n";
      break;
    default:
      break;
  }
  if (f.OpenRayTest)
  {
    d << "#define DOVR_OPEN_RAY_TEST\n";
  }
  if (f.FirstHit)
  {
    d << "#define DOVR_FIRST_HIT\n";
  }
  if (f.CastingLights)
  {
    d << "#define DOVR_CASTING_LIGHTS\n";
    if (!f.Shade)
    {
      d << "#define DOVR_MAX_LIGHTS " << vtkDOLimits::MaximumNumberOfLights << "\n";
    }
  }
  if (f.ShadowingLights > 0)
  {
    d << "#define DOVR_SHADOWING_LIGHTS " << f.ShadowingLights << "\n";
  }
  if (f.Bricks > 1)
  {
    d << "#define DOVR_BRICKS " << f.Bricks << "\n";
  }
  d << "#define DOVR_JITTER_NOISE vec3(" << vtkDOLimits::JitterNoiseScale << ", "
    << vtkDOLimits::JitterNoiseX << ", " << vtkDOLimits::JitterNoiseY << ")\n";
  return d.str();
}

vtkDOShaderSource::Request vtkDOShaderSource::MakeRequest(
  const char* name, const char* source, const SliceFeatures& features)
{
  Request request;
  request.Source = source;
  request.Features = features;
  request.Error = Check(features);
  if (request.Error.empty())
  {
    request.Key = std::string(name) + "\n" + Defines(features);
  }
  return request;
}

vtkDOShaderSource::Program vtkDOShaderSource::Build(const Request& request)
{
  Program program;
  program.Error = request.Error;
  if (!program.Error.empty() || !request.Source)
  {
    return program;
  }
  const SliceFeatures& f = request.Features;
  std::string fs = request.Source;
  ReplaceAll(fs, "//DOVR::Defines", Defines(f));
  ReplaceAll(fs, "//DOVR::Common", vtkDOCommon);
  std::string instances;
  const int volumes = static_cast<int>(f.Volumes.size());
  for (int v = 0; v < volumes; ++v)
  {
    std::string volume = vtkDOVolume;
    ReplaceAll(volume, "@V@", std::to_string(v));
    instances += volume;
  }
  ReplaceAll(fs, "//DOVR::Volumes", instances);
  const RepeatRanges ranges = {
    { 'V', { 0, volumes } },
    { 'B', { 1, f.Bricks } },
    { 'L', { 0, f.LineDirections / vtkDOLimits::LineDirectionsPerTarget } },
    { 'O', { 0, f.KernelTaps > 0 ? f.StateTargets() + f.OcclusionStride : 1 } },
    { 'H', { 1, f.FirstHit ? 2 : 1 } },
    { 'S', { 0, f.ShadowingLights } },
  };
  program.Fragment = ExpandRepeats(fs, ranges);
  program.Vertex = vtkDOSliceVS;
  program.Outputs = Finalize(program.Vertex, program.Fragment);
  return program;
}

vtkDOShaderSource::Request vtkDOShaderSource::OcclusionRequest(const SliceFeatures& features)
{
  SliceFeatures f = features;
  if (f.KernelTaps < 1)
  {
    Request refused;
    refused.Error = "the occlusion update needs at least one kernel tap";
    return refused;
  }
  f.Occlusion = true;
  f.Shade = false;
  f.ViewOcclusion = false;
  f.OpenRayTest = false;
  f.FirstHit = false;
  f.NearField = 0; // a uniform of the update: how far behind its slabs lag
  f.IncomingLines = f.IncomingLines && f.LineDirections > 0;
  f.ShadowingLights = 0;
  f.CastingLights = false;
  for (VolumeFeatures& v : f.Volumes)
  {
    // Pre-integrated slabs, unless the slabs read the prefiltered extinction.
    v.Preintegrated = v.Preintegrated && !f.PrefilteredExtinction;
  }
  return MakeRequest("occlusion", vtkDOOcclusionFS, f);
}

vtkDOShaderSource::Request vtkDOShaderSource::LightRequest(
  const SliceFeatures& features, int directions)
{
  SliceFeatures f = features;
  // One layer: the state targets of `directions` lines, then the layer.
  f.KernelTaps = 1;
  f.LineDirections = directions;
  f.IncomingLines = false;
  f.OcclusionStride = 1;
  f.Occlusion = true;
  f.Shade = f.PositionalLights = f.NormalFromOpacity = false;
  f.ViewOcclusion = f.OpenRayTest = f.FirstHit = false;
  f.NearField = 0;
  f.ShadowingLights = 0;
  f.CastingLights = false;
  for (VolumeFeatures& v : f.Volumes)
  {
    v.Preintegrated = false; // two samples per slab
  }
  if (directions < vtkDOLimits::LineDirectionsPerTarget)
  {
    Request refused;
    refused.Error = "a light's visibility volume needs at least 4 cone directions";
    return refused;
  }
  return MakeRequest("light", vtkDOLightFS, f);
}

vtkDOShaderSource::Request vtkDOShaderSource::EyeRequest(const SliceFeatures& features)
{
  SliceFeatures f = features;
  f.KernelTaps = 0;
  f.LineDirections = 0;
  f.IncomingLines = false;
  f.PrefilteredExtinction = false;
  f.OcclusionStride = 1;
  if (f.OpenRayTest)
  {
    f.Occlusion = f.Shade = f.ViewOcclusion = f.FirstHit = f.CastingLights = false;
    f.ShadowingLights = 0;
    for (VolumeFeatures& v : f.Volumes)
    {
      v.Preintegrated = false;
    }
  }
  if (!f.Occlusion)
  {
    f.NearField = 0;
  }
  return MakeRequest("eye", vtkDOEyeFS, f);
}

vtkDOShaderSource::Program vtkDOShaderSource::OcclusionPass(const SliceFeatures& features)
{
  return Build(OcclusionRequest(features));
}

vtkDOShaderSource::Program vtkDOShaderSource::EyePass(const SliceFeatures& features)
{
  return Build(EyeRequest(features));
}

vtkDOShaderSource::Program vtkDOShaderSource::LightPass(
  const SliceFeatures& features, int directions)
{
  return Build(LightRequest(features, directions));
}

vtkDOShaderSource::Program vtkDOShaderSource::Composite()
{
  Program program;
  program.Vertex = vtkDOQuadVS;
  program.Fragment = vtkDOCompositeFS;
  program.Outputs = Finalize(program.Vertex, program.Fragment);
  return program;
}
