#include "vtkDOSweep.h"

#include "vtkCamera.h"
#include "vtkDOBlendParameters.h"
#include "vtkDOConeKernel.h"
#include "vtkDOLightVisibility.h"
#include "vtkDOLimits.h"
#include "vtkDOOcclusionBuffers.h"
#include "vtkDORenderStatistics.h"
#include "vtkDOSliceGeometry.h"
#include "vtkDOTransferFunctionTables.h"
#include "vtkDOUniforms.h"
#include "vtkDOVolumeInput.h"
#include "vtkDOVolumeTexture.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkDOSweep);

using vtkDOUniforms::SetMat3;
using vtkDOUniforms::SetVec3;

vtkDOSweep::vtkDOSweep() = default;
vtkDOSweep::~vtkDOSweep() = default;

bool vtkDOSweep::SelectFeatures(vtkRenderer* renderer, vtkVolumeProperty* property)
{
  const Settings& s = this->Frame;
  vtkDOShaderSource::SliceFeatures& f = this->Features;
  f = vtkDOShaderSource::SliceFeatures();
  f.Occlusion = s.Occlusion;
  f.KernelTaps = s.KernelTaps;
  f.LineDirections = s.LineDirections;
  f.IncomingLines = s.IncomingLines != nullptr && s.LineDirections > 0 && s.Occlusion;
  f.OcclusionStride = s.OcclusionStride;
  f.PrefilteredExtinction = s.PrefilteredExtinction;
  f.NearField = s.Occlusion ? s.NearField : 0;
  f.FirstHit = s.FirstHit;
  f.Shade = property->GetShade(0) != 0;
  this->Lights = EyeLights();
  if (f.Shade || this->LightsMayCast())
  {
    this->GatherLights(renderer);
  }
  if (f.Shade)
  {
    f.NormalFromOpacity = s.NormalFromOpacity;
    f.PositionalLights = this->Lights.Positional;
  }
  // Casting lights change the emission only with a visibility volume, or
  // without Shade where their colours are not white of intensity 1.
  const EyeLights& lights = this->Lights;
  const bool whiteEye = lights.EyeCastColor[0] == 1.0f && lights.EyeCastColor[1] == 1.0f &&
    lights.EyeCastColor[2] == 1.0f;
  f.CastingLights = lights.Casting && (lights.Slots > 0 || (!f.Shade && !whiteEye));
  f.ShadowingLights = f.CastingLights ? lights.Slots : 0;
  this->Statistics->ShadowingLights = f.ShadowingLights;
  f.Volumes.clear();
  for (const vtkDOVolumeInput* volume : *this->Volumes)
  {
    f.Volumes.push_back(volume->GetFeatures());
    f.Volumes.back().OpacityWeighted = f.Volumes.back().Independent && s.OpacityWeightedComponents;
  }
  f.Volumes.front().Preintegrated = s.Preintegration && this->Volumes->size() == 1 &&
    this->Volumes->front()->GetTables()->SupportsPreintegration() &&
    !f.Volumes.front().LabelMap; // the slab table knows one set of functions
  this->Statistics->PreIntegrated = f.Volumes.front().Preintegrated;
  f.ClipPlanes = static_cast<int>(this->ClipPlanes.size() / 4);
  f.Cropping = s.Cropping;
  f.Bricks = this->Volumes->front()->GetTexture()->GetNumberOfBricks();
  f.ViewOcclusion = s.DirectionalOcclusion && !s.Occlusion;
  f.AlignedVolumes = s.AlignedVolumes;
  f.EmptySpaceSkipping = s.EmptySpaceSkipping;
  if (s.Blend && s.Blend->GetBlend() != vtkDOLimits::CompositeBlend)
  {
    f.Blend = s.Blend->GetBlend();
    f.IsoValues = static_cast<int>(s.Blend->GetIsoValues().size());
    f.Volumes.front().GradientOpacity = false; // VTK's other modes leave it out too
  }

  return true;
}

bool vtkDOSweep::BindPrograms()
{
  const vtkDOShaderSource::SliceFeatures& f = this->Features;
  this->OcclusionQuad =
    this->Frame.Occlusion ? this->Programs->BindOcclusionProgram(this->Context, f) : nullptr;
  this->EyeQuad = this->Programs->BindEyeProgram(this->Context, f);
  return this->EyeQuad && (!this->Frame.Occlusion || this->OcclusionQuad);
}

bool vtkDOSweep::LightsMayCast() const
{
  const Settings& s = this->Frame;
  const int blend = s.Blend ? s.Blend->GetBlend() : vtkDOLimits::CompositeBlend;
  return s.ShadowingLights != 0 && s.DirectionalOcclusion &&
    (blend == vtkDOLimits::CompositeBlend || blend == vtkDOLimits::IsoSurfaceBlend);
}

bool vtkDOSweep::BindTextures()
{
  vtkDOOcclusionBuffers* buffers = this->Buffers;
  std::vector<vtkTextureObject*>& textures = this->Textures;
  textures = { buffers->GetDepthTexture(), buffers->GetEyeTexture(0), buffers->GetEyeTexture(1) };
  if (this->Frame.FirstHit)
  {
    textures.push_back(buffers->GetFirstHitTexture(0));
    textures.push_back(buffers->GetFirstHitTexture(1));
  }
  for (const vtkDOVolumeInput* volume : *this->Volumes)
  {
    volume->AddTextures(
      textures, this->Features.PrefilteredExtinction, this->Features.Volumes.front().Preintegrated);
  }
  if (this->Frame.Occlusion)
  {
    for (int k = 0; k < 2; ++k)
    {
      for (int i = 0; i < buffers->GetNumberOfStateTargets(); ++i)
      {
        textures.push_back(buffers->GetOcclusionTexture(k, i));
      }
    }
    textures.push_back(buffers->GetStackTexture());
    for (int i = 0; this->Features.IncomingLines && i < this->Features.StateTargets(); ++i)
    {
      textures.push_back(this->Frame.IncomingLines[i]);
    }
  }
  for (int slot = 0; slot < this->Features.ShadowingLights; ++slot)
  {
    textures.push_back(this->LightVolumes->GetVolume(slot));
  }
  if (static_cast<int>(textures.size()) > this->Frame.TextureUnits)
  {
    vtkErrorMacro("This frame needs " << textures.size() << " textures (" << this->Features.Bricks
                                      << " volume bricks, " << this->Features.ShadowingLights
                                      << " light visibility volumes) but the context has "
                                      << this->Frame.TextureUnits
                                      << " texture units; raise BrickMemoryLimit or lower "
                                         "ShadowingLights.");
    textures.clear();
    return false;
  }
  for (vtkTextureObject* t : textures)
  {
    t->Activate();
  }
  return true;
}

void vtkDOSweep::SetCommonUniforms(vtkShaderProgram* program, bool gradient)
{
  vtkDOSliceGeometry* geometry = this->Geometry;
  const vtkDOVolumeInput* frame = this->Volumes->front();
  const bool multiple = this->Volumes->size() > 1;
  for (const vtkDOVolumeInput* volume : *this->Volumes)
  {
    volume->SetUniforms(program, geometry, frame, multiple, gradient,
      this->Features.PrefilteredExtinction, this->Features.Volumes.front().Preintegrated);
  }
  SetVec3(program, "boxMin", geometry->GetTextureBoxMin());
  SetVec3(program, "boxMax", geometry->GetTextureBoxMax());
  program->SetUniformf("sliceSpacing", static_cast<float>(geometry->GetSliceSpacing()));
  program->SetUniformi("perspective", geometry->GetParallelProjection() ? 0 : 1);
  SetMat3(program, "eyeToTexture", geometry->GetEyeToTextureLinear());
  if (!this->ClipPlanes.empty())
  {
    program->SetUniform4fv(
      "clipPlanes", static_cast<int>(this->ClipPlanes.size() / 4), this->ClipPlanes.data());
  }
  if (this->Frame.Cropping)
  {
    const std::array<double, 6> crop =
      geometry->CroppingPlanesToTexture(this->Frame.CroppingPlanes);
    float cropping[6];
    for (int i = 0; i < 6; i += 2)
    {
      // A plane pair given in decreasing order still bounds the middle band.
      cropping[i] = static_cast<float>(std::min(crop[i], crop[i + 1]));
      cropping[i + 1] = static_cast<float>(std::max(crop[i], crop[i + 1]));
    }
    program->SetUniform1fv("croppingPlanes", 6, cropping);
    program->SetUniformi("croppingFlags", this->Frame.CroppingFlags);
  }
}

void vtkDOSweep::SetEyeUniforms(vtkShaderProgram* program, bool gradient)
{
  this->SetCommonUniforms(program, gradient);
  program->SetUniformi("sceneDepth", this->Buffers->GetDepthTexture()->GetTextureUnit());
  const glm::dvec4& dc = this->Geometry->GetDepthCoefficients();
  const float depthCoefficients[4] = { static_cast<float>(dc.x), static_cast<float>(dc.y),
    static_cast<float>(dc.z), static_cast<float>(dc.w) };
  program->SetUniform4f("depthCoefficients", depthCoefficients);
  const double termination =
    this->Frame.EarlyRayTermination ? vtkDOLimits::TerminationOpacity : vtkDOLimits::NeverTerminate;
  program->SetUniformf("terminationOpacity", static_cast<float>(termination));
  program->SetUniformf("nearDepth", static_cast<float>(this->Geometry->GetNearDepth()));
  program->SetUniformf("jitterScale", this->Frame.Jitter ? 1.0f : 0.0f);
  if (this->Frame.Blend)
  {
    this->Frame.Blend->SetUniforms(program);
    if (vtkPlaneCollection* slice = this->Frame.Blend->GetSlicePlane())
    {
      const glm::dvec4 p = this->Geometry->PlanesToTexture(slice).front();
      const double n = std::max(glm::length(glm::dvec3(p)), 1e-300);
      const float plane[4] = { static_cast<float>(p.x / n), static_cast<float>(p.y / n),
        static_cast<float>(p.z / n), static_cast<float>(p.w / n) };
      program->SetUniform4f("slicePlane", plane);
    }
  }
}

void vtkDOSweep::GatherLights(vtkRenderer* renderer)
{
  EyeLights& l = this->Lights;
  l = EyeLights();
  std::fill(l.Slot, l.Slot + EyeLights::Most, -1);
  const bool mayCast = this->LightsMayCast();
  const int casting = this->Frame.ShadowingLights;
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  int on = 0;
  bool headlight = false;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      ++on;
      headlight = light->LightTypeIsHeadlight() && light->GetIntensity() == 1.0;
    }
  }
  const bool defaultLighting = on == 1 && headlight;

  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetModelViewTransformMatrix();
  const auto toEye = [view](const double in[3], double w, double out[3])
  {
    for (int r = 0; r < 3; ++r)
    {
      out[r] = w * view->GetElement(r, 3);
      for (int c = 0; c < 3; ++c)
      {
        out[r] += view->GetElement(r, c) * in[c];
      }
    }
  };
  // A positional light's occlusion comes from the direction of its position
  // seen from the volumes' centre (world; docs/lights.md).
  double centre[3] = { 0, 0, 0 };
  for (const vtkDOVolumeInput* volume : *this->Volumes)
  {
    const double* c = volume->GetVolume()->GetCenter();
    for (int i = 0; i < 3; ++i)
    {
      centre[i] += c[i] / this->Volumes->size();
    }
  }
  int order = -1; // among the switched-on lights
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      ++order;
    }
    if (!light->GetSwitch() || l.Count == EyeLights::Most)
    {
      continue;
    }
    double p[3], f[3], d[3], e[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    for (int c = 0; c < 3; ++c)
    {
      d[c] = p[c] - f[c];
    }
    toEye(d, 0.0, e);
    if (vtkMath::Normalize(e) == 0.0)
    {
      continue;
    }
    const int k = l.Count;
    const double* color = light->GetDiffuseColor();
    const double* specularColor = light->GetSpecularColor();
    for (int c = 0; c < 3; ++c)
    {
      l.Directions[k][c] = static_cast<float>(e[c]);
      l.Colors[k][c] = static_cast<float>(color[c] * light->GetIntensity());
      l.Speculars[k][c] = static_cast<float>(specularColor[c] * light->GetIntensity());
    }
    if (defaultLighting)
    {
      // VTK's ray caster lights with its one headlight from the camera's
      // position, a point light without attenuation.
      l.Positions[k][3] = 1.0f; // at the eye-space origin
      l.Attenuations[k][0] = 1.0f;
      l.Spots[k][3] = -2.0f;
      l.Positional = true;
    }
    else if (light->GetPositional())
    {
      double eyePoint[3];
      toEye(p, 1.0, eyePoint);
      const double* a = light->GetAttenuationValues();
      for (int c = 0; c < 3; ++c)
      {
        l.Positions[k][c] = static_cast<float>(eyePoint[c]);
        l.Spots[k][c] = -l.Directions[k][c]; // the spot's axis, from the light
        l.Attenuations[k][c] = static_cast<float>(a[c]);
      }
      l.Positions[k][3] = 1.0f;
      // As VTK's: a cone only up to 90 degrees, wider lights shine everywhere.
      l.Spots[k][3] = light->GetConeAngle() <= 90.0
        ? static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(light->GetConeAngle())))
        : -2.0f;
      l.Attenuations[k][3] = static_cast<float>(light->GetExponent());
      l.Positional = true;
    }
    if (mayCast && (casting < 0 || order < casting))
    {
      l.Casting = true;
      // In world coordinates, so that a light fixed in the scene keeps
      // exactly its volume's key while the camera moves.
      double toward[3] = { d[0], d[1], d[2] };
      if (light->GetPositional())
      {
        for (int c = 0; c < 3; ++c)
        {
          toward[c] = p[c] - centre[c];
        }
      }
      if (vtkMath::Normalize(toward) == 0.0)
      {
        std::copy(d, d + 3, toward);
        vtkMath::Normalize(toward);
      }
      // A headlight that follows the camera has its light at the eye.
      const bool atEye = light->LightTypeIsHeadlight() && renderer->GetLightFollowCamera();
      if (!atEye && l.Slots == EyeLights::MostSlots && !this->WarnedShadowingLights)
      {
        vtkWarningMacro("At most " << EyeLights::MostSlots
                                   << " lights cast occlusion through a visibility volume; the "
                                      "further ones keep the eye cone's.");
        this->WarnedShadowingLights = true;
      }
      if (atEye || l.Slots == EyeLights::MostSlots)
      {
        // The eye cone's occlusion (beyond MostSlots volumes too).
        for (int c = 0; c < 3; ++c)
        {
          l.EyeCastColor[c] += l.Colors[k][c];
        }
      }
      else
      {
        const int slot = l.Slots++;
        l.Slot[k] = slot;
        std::copy(toward, toward + 3, l.SlotToLight[slot]);
        std::copy(l.Colors[k], l.Colors[k] + 3, l.SlotColors[slot]);
      }
    }
    ++l.Count;
  }
}

void vtkDOSweep::SetLightUniforms(vtkShaderProgram* program)
{
  const EyeLights& l = this->Lights;
  constexpr int most = EyeLights::Most;
  program->SetUniform1iv("lightSlot", most, l.Slot);
  program->SetUniform3f("eyeLightColor", l.EyeCastColor);
  program->SetUniform3fv("slotColor", most, l.SlotColors);
  for (int slot = 0; slot < this->Features.ShadowingLights; ++slot)
  {
    program->SetUniformi(vtkDOUniforms::Indexed("lightVisibility", slot).c_str(),
      this->LightVolumes->GetVolume(slot)->GetTextureUnit());
    float m[16];
    std::transform(this->LightTransforms[slot].begin(), this->LightTransforms[slot].end(), m,
      [](double v) { return static_cast<float>(v); });
    program->SetUniformMatrix4x4(vtkDOUniforms::Indexed("frameToLight", slot).c_str(), m);
  }
}

bool vtkDOSweep::FillLightVolumes(bool gradient)
{
  const EyeLights& l = this->Lights;
  const int slots = this->Features.ShadowingLights;
  if (slots == 0)
  {
    return true;
  }
  const Settings& s = this->Frame;
  vtkDOSliceGeometry* geometry = this->Geometry;
  const vtkDOVolumeInput* frame = this->Volumes->front();
  const int* dims = frame->GetImage()->GetDimensions();
  const glm::dvec3 boxMin = geometry->GetTextureBoxMin();
  const glm::dvec3 boxMax = geometry->GetTextureBoxMax();
  // Nothing outside the occupied blocks absorbs or emits: the volumes need
  // span only their box (within the frame's).
  vtkDOLightVisibility::Vec3 lo{ boxMin.x, boxMin.y, boxMin.z };
  vtkDOLightVisibility::Vec3 hi{ boxMax.x, boxMax.y, boxMax.z };
  if (s.ContentBox)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(std::max(lo[a], s.ContentBox[a]), hi[a]);
      hi[a] = std::max(std::min(hi[a], s.ContentBox[a + 3]), lo[a]);
    }
  }
  vtkDOLightVisibility::Vec3 voxels;
  for (int a = 0; a < 3; ++a)
  {
    voxels[a] = (hi[a] - lo[a]) * dims[a];
  }
  const std::array<int, 3> grid =
    vtkDOLightVisibility::GridFor(voxels, s.LightVolumeSampleDistance);
  const int directions = s.LightDirections;
  vtkDOLightVisibility* volumes = this->LightVolumes;
  volumes->Allocate(this->Context, directions);
  this->LightKernel->SetNumberOfDirections(directions, s.LightConeAngle);

  // What a volume depends on besides its light: the box and grid, the
  // volumes' data, placement and classification, clipping and cropping.
  std::vector<double> content = { lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], double(grid[0]),
    double(grid[1]), double(grid[2]), double(directions), s.LightConeAngle,
    double(this->Features.PrefilteredExtinction), double(this->Features.Blend) };
  for (const vtkDOVolumeInput* volume : *this->Volumes)
  {
    vtkVolume* prop = volume->GetVolume();
    content.push_back(double(volume->GetNumberOfUploads()));
    content.push_back(double(volume->GetNumberOfTableBuilds()));
    content.push_back(double(prop->GetProperty()->GetMTime()));
    content.push_back(double(prop->GetMatrix()->GetMTime()));
    content.push_back(double(volume->GetImage()->GetMTime()));
  }
  content.insert(content.end(), this->ClipPlanes.begin(), this->ClipPlanes.end());
  if (s.Cropping)
  {
    content.insert(content.end(), s.CroppingPlanes, s.CroppingPlanes + 6);
    content.push_back(double(s.CroppingFlags));
  }

  const glm::dmat3 worldToTexture = geometry->GetWorldToTextureLinear();
  Quad* quad = nullptr;
  vtkShaderProgram* program = nullptr;
  std::vector<vtkTextureObject*> textures;
  bool ok = true;
  for (int slot = 0; slot < slots && ok; ++slot)
  {
    // The cone around the direction toward the light, in world space, then
    // in frame texture units per world unit.
    const glm::dvec3 w = glm::normalize(
      glm::dvec3(l.SlotToLight[slot][0], l.SlotToLight[slot][1], l.SlotToLight[slot][2]));
    std::vector<vtkDOLightVisibility::Vec3> cone =
      this->LightKernel->GetDirectionsAround({ w.x, w.y, w.z });
    for (vtkDOLightVisibility::Vec3& direction : cone)
    {
      const glm::dvec3 d = worldToTexture * glm::dvec3(direction[0], direction[1], direction[2]);
      direction = { d.x, d.y, d.z };
    }
    const glm::dvec3 axis = worldToTexture * w;
    const vtkDOLightVisibility::Layout layout =
      vtkDOLightVisibility::Plan(lo, hi, grid, { axis.x, axis.y, axis.z }, cone);
    this->LightTransforms[slot] = layout.FrameToLight;
    std::vector<double> key = content;
    key.insert(key.end(), { axis.x, axis.y, axis.z });
    if (volumes->Holds(slot, key))
    {
      continue;
    }
    if (!quad)
    {
      quad = this->Programs->BindLightProgram(this->Context, this->Features, directions);
      if (!quad)
      {
        return false;
      }
      program = vtkDOShaderPrograms::GetProgram(quad);
      for (const vtkDOVolumeInput* volume : *this->Volumes)
      {
        volume->AddTextures(textures, this->Features.PrefilteredExtinction,
          this->Features.Volumes.front().Preintegrated);
      }
      const int needed = static_cast<int>(textures.size()) + 2 * volumes->GetNumberOfStateTargets();
      if (needed > s.TextureUnits)
      {
        vtkErrorMacro("A light's visibility volume needs "
          << needed << " textures (" << this->Features.Bricks << " volume bricks, " << directions
          << " light directions) but the context has " << s.TextureUnits
          << " texture units; raise BrickMemoryLimit or lower LightDirections.");
        return false;
      }
      for (vtkTextureObject* t : textures)
      {
        t->Activate();
      }
      this->SetCommonUniforms(program, gradient);
      if (s.Blend)
      {
        s.Blend->SetUniforms(program); // the isosurfaces occlude
      }
      const float zero[3] = { 0.0f, 0.0f, 0.0f };
      program->SetUniform3f("eyeOrigin", zero);
      program->SetUniform3f("eyeU", zero);
      program->SetUniform3f("eyeV", zero);
    }
    if (!volumes->PrepareSlot(slot, layout))
    {
      ok = false;
      break;
    }
    const int targets = volumes->GetNumberOfStateTargets();
    for (int k = 0; k < 2; ++k)
    {
      for (int t = 0; t < targets; ++t)
      {
        volumes->GetState(k, t)->Activate();
      }
    }
    vtkDOShaderPrograms::Use(this->Context, quad);
    const std::array<int, 3>& d = layout.Dimensions;
    this->Context->GetState()->vtkglViewport(0, 0, d[0], d[1]);
    const float inverseSize[2] = { 1.0f / d[0], 1.0f / d[1] };
    program->SetUniform2f("inverseLayerSize", inverseSize);
    program->SetUniform2fv("lineOffsets", directions, layout.Offsets.data());
    program->SetUniform1fv("lineLengths", directions, layout.Lengths.data());
    const float middle[3] = { static_cast<float>(layout.SlabMiddle[0]),
      static_cast<float>(layout.SlabMiddle[1]), static_cast<float>(layout.SlabMiddle[2]) };
    program->SetUniform3f("slabMiddle", middle);
    volumes->ClearStates(0);
    int read = 0;
    for (int n = 0; n < d[2]; ++n)
    {
      const int layer = layout.LightOnPlusSide ? d[2] - 1 - n : n;
      vtkDOLightVisibility::Vec3 origin, du, dv;
      layout.LayerPatch(layer, origin, du, dv);
      SetVec3(program, "textureOrigin", glm::dvec3(origin[0], origin[1], origin[2]));
      SetVec3(program, "textureU", glm::dvec3(du[0], du[1], du[2]));
      SetVec3(program, "textureV", glm::dvec3(dv[0], dv[1], dv[2]));
      for (int t = 0; t < targets; ++t)
      {
        program->SetUniformi(vtkDOUniforms::Indexed("previousLines", t).c_str(),
          volumes->GetState(read, t)->GetTextureUnit());
      }
      volumes->BindLayerTarget(1 - read, slot, layer);
      vtkDOShaderPrograms::Draw(quad);
      read = 1 - read;
    }
    volumes->AddLayersDrawn(d[2]);
    this->Statistics->LightLayers += d[2];
    for (int k = 0; k < 2; ++k)
    {
      for (int t = 0; t < targets; ++t)
      {
        volumes->GetState(k, t)->Deactivate();
      }
    }
    volumes->Remember(slot, key);
  }
  for (vtkTextureObject* t : textures)
  {
    t->Deactivate();
  }
  return ok;
}

void vtkDOSweep::SetShadingUniforms(vtkRenderer* renderer, vtkShaderProgram* program)
{
  vtkVolumeProperty* property = this->Volumes->front()->GetVolume()->GetProperty();
  SetMat3(program, "gradientToEye", this->Geometry->GetIndexGradientToEye());
  program->SetUniformf("gradientThreshold", vtkDOLimits::ShadingGradientThreshold);
  // Each independent component's coefficients (the first's for all else).
  const int components = this->Features.Volumes.front().Components;
  const bool independent = components > 1 && this->Features.Volumes.front().Independent;
  float ambient[4], diffuse[4], specular[4], power[4];
  for (int c = 0; c < 4; ++c)
  {
    const int k = independent ? std::min(c, components - 1) : 0;
    ambient[c] = static_cast<float>(property->GetAmbient(k));
    diffuse[c] = static_cast<float>(property->GetDiffuse(k));
    specular[c] = static_cast<float>(property->GetSpecular(k));
    power[c] = static_cast<float>(property->GetSpecularPower(k));
  }
  program->SetUniform4f("ambient", ambient);
  program->SetUniform4f("diffuse", diffuse);
  program->SetUniform4f("specular", specular);
  program->SetUniform4f("specularPower", power);

  const EyeLights& l = this->Lights; // gathered by SelectFeatures this frame
  constexpr int most = EyeLights::Most;
  program->SetUniformi("numberOfLights", l.Count);
  program->SetUniform3fv("lightDirection", most, l.Directions);
  program->SetUniform3fv("lightColor", most, l.Colors);
  program->SetUniform3fv("lightSpecularColor", most, l.Speculars);
  program->SetUniformi("twoSidedLighting", renderer->GetTwoSidedLighting() ? 1 : 0);
  if (this->Features.PositionalLights)
  {
    program->SetUniform4fv("lightPosition", most, l.Positions);
    program->SetUniform4fv("lightSpot", most, l.Spots);
    program->SetUniform4fv("lightAttenuation", most, l.Attenuations);
  }
}

void vtkDOSweep::SetOcclusionUniforms(vtkShaderProgram* program, bool gradient)
{
  const int f = this->Frame.OcclusionFactor;
  const int width = this->Buffers->GetOcclusionWidth();
  const int height = this->Buffers->GetOcclusionHeight();
  this->SetCommonUniforms(program, gradient);
  if (this->Frame.Blend)
  {
    this->Frame.Blend->SetUniforms(program); // the isosurfaces occlude
  }
  const float inverseSize[2] = { 1.0f / width, 1.0f / height };
  program->SetUniform2f("inverseBufferSize", inverseSize);
  const double theta = this->Frame.ConeAngle;
  if (this->Features.LineDirections > 0)
  {
    this->Kernel->SetNumberOfDirections(this->Features.LineDirections, theta);
    program->SetUniform1fv(
      "lineSecants", this->Features.LineDirections, this->Kernel->GetDirectionSecants().data());
  }
  else
  {
    this->Kernel->SetNumberOfTaps(this->Features.KernelTaps);
    program->SetUniform2fv("kernelTaps", this->Features.KernelTaps, this->Kernel->GetTaps().data());
    program->SetUniformf(
      "occlusionPathScale", static_cast<float>(vtkDOConeKernel::MeanSecant(theta)));
  }
  // The screen rectangle at 1/f resolution, one texel wider on each side so
  // the eye pass's bilinear reads of the stack stay inside what was written.
  // (A margin of the cone's whole sideways reach was tried: on the CT head it
  // changed nothing measurable and made full-resolution lines 2.6x slower.)
  const std::array<int, 4>& rect = this->Geometry->GetScreenRect();
  int margin = 1;
  if (this->Frame.OcclusionOnly && this->Features.LineDirections > 0)
  {
    // A piece's own lines, for the pieces behind it: the state must keep
    // every line that crossed the piece, however far sideways it has gone
    // by the last update.
    double reach = 0.0;
    const std::vector<float>& lateral = this->Kernel->GetDirectionOffsets();
    for (float l : lateral)
    {
      reach = std::max(reach, std::abs(static_cast<double>(l)));
    }
    double shift = 0.0;
    const int stride = this->Features.OcclusionStride;
    for (int i = 0; i < this->Geometry->GetNumberOfSlices(); i += stride)
    {
      shift += this->UpdateShift(this->Geometry->GetSliceDepth(i));
    }
    margin += static_cast<int>(std::ceil(std::min(reach * shift, 1e6)));
  }
  const int x0 = std::max(0, rect[0] / f - margin);
  const int y0 = std::max(0, rect[1] / f - margin);
  const int x1 = std::min(width, (rect[0] + rect[2] + f - 1) / f + margin);
  const int y1 = std::min(height, (rect[1] + rect[3] + f - 1) / f + margin);
  this->CoarseRect = { x0, y0, x1 - x0, y1 - y0 };
  this->CoarsePixels = { double(x0 * f), double(y0 * f), double(x1 * f), double(y1 * f) };
}

void vtkDOSweep::SetPatch(vtkShaderProgram* program, int slice, const std::array<double, 4>* pixels)
{
  const vtkDOSliceGeometry::AffinePatch eye =
    pixels ? this->Geometry->GetEyePatch(slice, *pixels) : this->Geometry->GetEyePatch(slice);
  const vtkDOSliceGeometry::AffinePatch tex = pixels
    ? this->Geometry->GetTexturePatch(slice, *pixels)
    : this->Geometry->GetTexturePatch(slice);
  SetVec3(program, "eyeOrigin", eye.Origin);
  SetVec3(program, "eyeU", eye.U);
  SetVec3(program, "eyeV", eye.V);
  SetVec3(program, "textureOrigin", tex.Origin);
  SetVec3(program, "textureU", tex.U);
  SetVec3(program, "textureV", tex.V);
}

void vtkDOSweep::RunOcclusionUpdates(int first, int count)
{
  vtkShaderProgram* program = vtkDOShaderPrograms::GetProgram(this->OcclusionQuad);
  vtkDOShaderPrograms::Use(this->Context, this->OcclusionQuad);
  const std::array<int, 4>& coarse = this->CoarseRect;
  this->Context->GetState()->vtkglViewport(coarse[0], coarse[1], coarse[2], coarse[3]);
  const int stride = this->Features.OcclusionStride;
  const int f = this->Frame.OcclusionFactor;
  const int width = this->Buffers->GetOcclusionWidth();
  const int height = this->Buffers->GetOcclusionHeight();
  const bool lines = this->Features.LineDirections > 0;
  for (int j = 0; j < count; j += stride)
  {
    const int i = first + j;
    // Straight lines over slabs empty everywhere only move sideways: the
    // update is skipped and its shift added to the next one's. Its slabs
    // (lagging by the near field) and the stack layers the eye pass could
    // interpolate (one slice beyond each end) must all be empty.
    const int lag = this->Features.NearField;
    const bool skip = lines && !this->AnyOccupied(i - lag - 1, i + stride);
    const double depth = this->Geometry->GetSliceDepth(i);
    const double span = stride * this->Geometry->GetSliceSpacing();
    const double nearer = std::max(depth - span, 1e-12);
    const double pixelsPerUnit = this->Geometry->PixelsPerWorldUnit(nearer) / f;
    const std::vector<float>& lateral = this->Kernel->GetDirectionOffsets();
    if (lines)
    {
      // Each direction's line moves span * tan(alpha_k) sideways per update.
      const double shift = this->UpdateShift(depth);
      this->LineShift += shift;
      if (this->SharesLines() && this->FirstShifts.empty())
      {
        for (float l : lateral)
        {
          this->FirstShifts.push_back(l * this->LineShift);
        }
      }
      this->SkippedOffsets.resize(lateral.size(), 0.0f);
      for (size_t c = 0; c < lateral.size(); c += 2)
      {
        this->SkippedOffsets[c] += static_cast<float>(lateral[c] * shift / width);
        this->SkippedOffsets[c + 1] += static_cast<float>(lateral[c + 1] * shift / height);
      }
    }
    if (skip)
    {
      ++this->Statistics->SkippedOcclusionUpdates;
      continue;
    }
    const int write = 1 - this->OcclusionRead;
    this->Buffers->BindOcclusionTarget(write, j, stride);
    this->SetPatch(program, i, &this->CoarsePixels);
    program->SetUniformf("sliceDepth", static_cast<float>(depth));
    program->SetUniformi("sliceCount", count - j);
    program->SetUniformi("firstSlice", i);
    program->SetUniformi("farFieldLag", this->Frame.OcclusionOnly ? 0 : this->Features.NearField);
    // Lateral reach of the cone over one update, at the depth of the
    // previous update, in coarse texels.
    if (lines)
    {
      const int targets = this->Features.StateTargets();
      for (int t = 0; t < targets; ++t)
      {
        program->SetUniformi(vtkDOUniforms::Indexed("previousLines", t).c_str(),
          this->Buffers->GetOcclusionTexture(this->OcclusionRead, t)->GetTextureUnit());
      }
      // This update's shift and those of the updates skipped before it.
      program->SetUniform2fv(
        "lineOffsets", this->Features.LineDirections, this->SkippedOffsets.data());
      std::fill(this->SkippedOffsets.begin(), this->SkippedOffsets.end(), 0.0f);
      // Shared lines: where this update's lines cross the reference update.
      if (this->SharesLines())
      {
        this->StateShifts.resize(lateral.size());
        this->IncomingOffsets.resize(lateral.size());
        for (size_t c = 0; c < lateral.size(); c += 2)
        {
          this->StateShifts[c] = lateral[c] * this->LineShift;
          this->StateShifts[c + 1] = lateral[c + 1] * this->LineShift;
          this->IncomingOffsets[c] = static_cast<float>(this->StateShifts[c] / width);
          this->IncomingOffsets[c + 1] = static_cast<float>(this->StateShifts[c + 1] / height);
        }
      }
      if (this->Features.IncomingLines)
      {
        program->SetUniform2fv(
          "incomingOffsets", this->Features.LineDirections, this->IncomingOffsets.data());
      }
      this->StateWritten = true;
    }
    else
    {
      program->SetUniformi("previousOcclusion",
        this->Buffers->GetOcclusionTexture(this->OcclusionRead)->GetTextureUnit());
      const double radius =
        vtkDOConeKernel::DiskRadius(this->Frame.ConeAngle, span) * pixelsPerUnit;
      const float kernelScale[2] = { static_cast<float>(radius / width),
        static_cast<float>(radius / height) };
      program->SetUniform2f("kernelScale", kernelScale);
    }
    vtkDOShaderPrograms::Draw(this->OcclusionQuad);
    ++this->Statistics->OcclusionPasses;
    this->OcclusionRead = write;
  }
}

bool vtkDOSweep::SharesLines() const
{
  return this->Frame.OcclusionOnly || this->Features.IncomingLines;
}

double vtkDOSweep::UpdateShift(double depth) const
{
  const double span = this->Features.OcclusionStride * this->Geometry->GetSliceSpacing();
  const double nearer = std::max(depth - span, 1e-12);
  return span * (this->Geometry->PixelsPerWorldUnit(nearer) / this->Frame.OcclusionFactor);
}

double vtkDOSweep::ShiftBeforeFirstUpdate() const
{
  // Updates start at whole multiples of their span from the eye
  // (vtkDOSliceGeometry), so update w's first slice lies at w span +
  // spacing / 2 on every process; LineShift after update w sums the shifts
  // of the updates after the reference one, up to w.
  const double spacing = this->Geometry->GetSliceSpacing();
  const double span = this->Features.OcclusionStride * spacing;
  const double first = std::round((this->Geometry->GetSliceDepth(0) - 0.5 * spacing) / span);
  const double reference = std::floor(this->Frame.LineReferenceDepth / span);
  const double most = 1 << 22; // far more updates than any sweep has
  double sum = 0.0;
  if (first - 1.0 >= reference)
  {
    for (double w = reference + 1.0; w <= first - 1.0 && w - reference <= most; w += 1.0)
    {
      sum += this->UpdateShift(w * span + 0.5 * spacing);
    }
  }
  else
  {
    for (double w = first; w <= reference && reference - w <= most; w += 1.0)
    {
      sum -= this->UpdateShift(w * span + 0.5 * spacing);
    }
  }
  return sum;
}

bool vtkDOSweep::AnyOccupied(int first, int last) const
{
  const std::vector<unsigned char>* occupied = this->Frame.OccupiedSlices;
  if (!occupied)
  {
    return true;
  }
  const int n = static_cast<int>(occupied->size());
  for (int i = std::max(0, first); i <= std::min(n - 1, last); ++i)
  {
    if ((*occupied)[i])
    {
      return true;
    }
  }
  return false;
}

void vtkDOSweep::RunEyePass(int first, int count)
{
  vtkShaderProgram* program = vtkDOShaderPrograms::GetProgram(this->EyeQuad);
  vtkDOShaderPrograms::Use(this->Context, this->EyeQuad);
  const std::array<int, 4>& rect = this->Geometry->GetScreenRect();
  this->Context->GetState()->vtkglViewport(rect[0], rect[1], rect[2], rect[3]);
  const int write = 1 - this->EyeRead;
  this->Buffers->BindEyeTarget(write);
  this->SetPatch(program, first, nullptr);
  program->SetUniformf("firstSliceDepth", static_cast<float>(this->Geometry->GetSliceDepth(first)));
  program->SetUniformi("sliceCount", count);
  program->SetUniformi(
    "previousEye", this->Buffers->GetEyeTexture(this->EyeRead)->GetTextureUnit());
  if (this->Frame.FirstHit)
  {
    program->SetUniformi(
      "previousHit", this->Buffers->GetFirstHitTexture(this->EyeRead)->GetTextureUnit());
  }
  if (this->Features.NearField > 0)
  {
    const int stride = this->Frame.OcclusionStride;
    const int lag = this->Features.NearField;
    program->SetUniformf("slicesBefore", static_cast<float>(std::min(first, lag)));
    program->SetUniformi("occlusionStride", stride);
    float blocks[4], blocksEnd[4];
    for (int b = 0; b < 4; ++b)
    {
      blocks[b] = lag >= (b + 1) * stride ? 1.0f : 0.0f;
      blocksEnd[b] = lag >= (b + 2) * stride ? 1.0f : 0.0f;
    }
    program->SetUniform4f("nearBlocks", blocks);
    program->SetUniform4f("nearBlocksEnd", blocksEnd);
  }
  vtkDOShaderPrograms::Draw(this->EyeQuad);
  this->EyeRead = write;
  ++this->Statistics->EyePasses;
  this->Statistics->PixelSlices += double(rect[2]) * rect[3] * count;
}

bool vtkDOSweep::AnyRayOpen(int next)
{
  // The rays of the screen rectangle still open after the current eye
  // buffer, over the slices from `next` on: an occlusion query. The other
  // eye buffer is bound with colour writes off, so nothing changes.
  vtkShaderProgram* program = vtkDOShaderPrograms::GetProgram(this->OpenRayQuad);
  vtkDOShaderPrograms::Use(this->Context, this->OpenRayQuad);
  this->SetPatch(program, next, nullptr);
  program->SetUniformf("firstSliceDepth", static_cast<float>(this->Geometry->GetSliceDepth(next)));
  program->SetUniformi("sliceCount", this->Geometry->GetNumberOfSlices() - next);
  program->SetUniformi(
    "previousEye", this->Buffers->GetEyeTexture(this->EyeRead)->GetTextureUnit());
  this->Buffers->BindEyeTarget(1 - this->EyeRead);
  vtkOpenGLState* state = this->Context->GetState();
  vtkOpenGLState::ScopedglColorMask colorMask(state);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  const std::array<int, 4>& rect = this->Geometry->GetScreenRect();
  state->vtkglViewport(rect[0], rect[1], rect[2], rect[3]);
  if (!this->OpenRayQuery)
  {
    glGenQueries(1, &this->OpenRayQuery);
    this->QueryContext = this->Context;
  }
  glBeginQuery(GL_SAMPLES_PASSED, this->OpenRayQuery);
  vtkDOShaderPrograms::Draw(this->OpenRayQuad);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint open = 1;
  glGetQueryObjectuiv(this->OpenRayQuery, GL_QUERY_RESULT, &open);
  return open != 0;
}

int vtkDOSweep::Run(vtkRenderer* renderer, vtkOpenGLRenderWindow* context,
  vtkDOSliceGeometry* geometry, const std::vector<vtkDOVolumeInput*>& volumes,
  vtkDOOcclusionBuffers* buffers, vtkDOShaderPrograms* programs, const Settings& settings,
  vtkDORenderStatistics& statistics)
{
  this->Context = context;
  this->Geometry = geometry;
  this->Volumes = &volumes;
  this->Buffers = buffers;
  this->Programs = programs;
  this->Statistics = &statistics;
  this->Frame = settings;
  this->OcclusionRead = this->EyeRead = 0;
  this->SkippedOffsets.clear();
  this->StateShifts.clear();
  this->FirstShifts.clear();
  this->StateWritten = false;
  this->LineShift = 0.0;

  const std::vector<glm::dvec4> planes = geometry->PlanesToTexture(settings.ClippingPlanes);
  if (planes.size() > static_cast<size_t>(vtkDOLimits::MaximumNumberOfClippingPlanes))
  {
    vtkErrorMacro("At most " << vtkDOLimits::MaximumNumberOfClippingPlanes
                             << " clipping planes are supported; " << planes.size() << " given.");
    return -1;
  }
  this->ClipPlanes.clear();
  for (const glm::dvec4& p : planes)
  {
    // Normalised, so float precision does not depend on the world's scale.
    const double n = std::max(glm::length(glm::dvec3(p)), 1e-300);
    for (int c = 0; c < 4; ++c)
    {
      this->ClipPlanes.push_back(static_cast<float>(p[c] / n));
    }
  }
  vtkVolumeProperty* property = volumes.front()->GetVolume()->GetProperty();
  if (!this->SelectFeatures(renderer, property))
  {
    return -1;
  }

  vtkOpenGLState* state = context->GetState();
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // The lights' volumes first: their program is done with before the
  // sweep's are bound (the program cache holds three at once).
  if (!this->FillLightVolumes(this->Features.ClassifiesByGradient()) || !this->BindPrograms() ||
    !this->BindTextures())
  {
    return -1;
  }

  const bool gradient = this->Features.Shade || this->Features.ClassifiesByGradient();
  vtkShaderProgram* eye = vtkDOShaderPrograms::GetProgram(this->EyeQuad);
  vtkDOShaderPrograms::Use(context, this->EyeQuad);
  this->SetEyeUniforms(eye, gradient);
  if (settings.Occlusion)
  {
    const int f = settings.OcclusionFactor;
    eye->SetUniformi("visibilityStack", buffers->GetStackTexture()->GetTextureUnit());
    const float stackScale[2] = { 1.0f / (f * buffers->GetOcclusionWidth()),
      1.0f / (f * buffers->GetOcclusionHeight()) };
    eye->SetUniform2f("stackScale", stackScale);
    eye->SetUniformf("stackDepth", static_cast<float>(buffers->GetStackDepth()));
  }
  if (this->Features.Shade)
  {
    this->SetShadingUniforms(renderer, eye);
  }
  if (this->Features.CastingLights)
  {
    this->SetLightUniforms(eye);
  }
  if (settings.Occlusion)
  {
    eye->SetUniformf(
      "coneSecant", static_cast<float>(vtkDOConeKernel::MeanSecant(settings.ConeAngle)));
  }
  if (settings.Occlusion)
  {
    vtkDOShaderPrograms::Use(context, this->OcclusionQuad);
    vtkShaderProgram* occlusion = vtkDOShaderPrograms::GetProgram(this->OcclusionQuad);
    this->SetOcclusionUniforms(occlusion, gradient);
    if (this->Features.LineDirections > 0 && this->SharesLines())
    {
      this->LineShift = this->ShiftBeforeFirstUpdate();
    }
    if (this->Features.IncomingLines)
    {
      for (int t = 0; t < this->Features.StateTargets(); ++t)
      {
        occlusion->SetUniformi(vtkDOUniforms::Indexed("incomingLines", t).c_str(),
          settings.IncomingLines[t]->GetTextureUnit());
      }
    }
  }

  const int slices = geometry->GetNumberOfSlices();
  const int group = settings.Occlusion ? buffers->GetStackDepth() : slices;
  this->OpenRayQuad = nullptr;
  if (settings.EarlyRayTermination && slices > group && !settings.OcclusionOnly)
  {
    vtkDOShaderSource::SliceFeatures test = this->Features;
    test.OpenRayTest = true;
    this->OpenRayQuad = programs->BindEyeProgram(context, test);
    if (this->OpenRayQuad)
    {
      this->SetEyeUniforms(vtkDOShaderPrograms::GetProgram(this->OpenRayQuad), false);
    }
  }
  for (int first = 0; first < slices; first += group)
  {
    const int count = std::min(group, slices - first);
    if (settings.Occlusion)
    {
      this->RunOcclusionUpdates(first, count);
    }
    if (settings.OcclusionOnly)
    {
      statistics.NumberOfSlices = first + count;
      continue;
    }
    // A group with nothing to composite leaves the eye buffer as it is.
    if (this->AnyOccupied(first - 1, first + count))
    {
      this->RunEyePass(first, count);
    }
    else
    {
      ++statistics.SkippedEyePasses;
    }
    statistics.NumberOfSlices = first + count;
    if (this->OpenRayQuad && first + count < slices && !this->AnyRayOpen(first + count))
    {
      statistics.SkippedSlices = slices - (first + count);
      break; // every ray has stopped
    }
  }

  for (vtkTextureObject* t : this->Textures)
  {
    t->Deactivate();
  }
  this->Textures.clear();
  this->Volumes = nullptr;
  return this->EyeRead;
}

void vtkDOSweep::ReleaseGraphicsResources(vtkWindow* window)
{
  this->LightVolumes->ReleaseGraphicsResources(window);
  if (this->OpenRayQuery)
  {
    auto* context = vtkOpenGLRenderWindow::SafeDownCast(window);
    if (!context)
    {
      context = this->QueryContext;
    }
    if (context)
    {
      context->MakeCurrent();
      glDeleteQueries(1, &this->OpenRayQuery);
    }
    this->OpenRayQuery = 0;
    this->QueryContext = nullptr;
  }
}

void vtkDOSweep::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpenRayQuery: " << this->OpenRayQuery << "\n";
  os << indent << "LightVolumes:\n";
  this->LightVolumes->PrintSelf(os, indent.GetNextIndent());
}
