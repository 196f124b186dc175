#include "vtkDOLightVisibility.h"

#include "vtkDOTextures.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDOLightVisibility);

vtkDOLightVisibility::vtkDOLightVisibility() = default;
vtkDOLightVisibility::~vtkDOLightVisibility() = default;

void vtkDOLightVisibility::Layout::LayerPatch(int layer, Vec3& origin, Vec3& u, Vec3& v) const
{
  origin = this->BoxMin;
  u = v = Vec3{ 0, 0, 0 };
  origin[this->Axis] += layer * this->TexelSize[this->Axis];
  const int x = this->Across[0];
  const int y = this->Across[1];
  origin[x] -= 0.5 * this->TexelSize[x];
  origin[y] -= 0.5 * this->TexelSize[y];
  u[x] = this->Dimensions[0] * this->TexelSize[x];
  v[y] = this->Dimensions[1] * this->TexelSize[y];
}

vtkDOLightVisibility::Layout vtkDOLightVisibility::Plan(const Vec3& boxMin, const Vec3& boxMax,
  const std::array<int, 3>& grid, const Vec3& toLight, const std::vector<Vec3>& cone)
{
  Layout l;
  l.BoxMin = boxMin;
  Vec3 inTexels{ 0, 0, 0 }; // toLight in texels per world unit
  for (int a = 0; a < 3; ++a)
  {
    l.TexelSize[a] = std::max(boxMax[a] - boxMin[a], 1e-30) / std::max(grid[a] - 1, 1);
    inTexels[a] = toLight[a] / l.TexelSize[a];
  }
  // The layers cross the axis along which the light's direction moves the
  // most texels: the other two then move at most as many per layer.
  l.Axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(inTexels[a]) > std::abs(inTexels[l.Axis]))
    {
      l.Axis = a;
    }
  }
  const int axis = l.Axis;
  l.Across = { (axis + 1) % 3, (axis + 2) % 3 };
  l.Dimensions = { grid[l.Across[0]], grid[l.Across[1]], grid[axis] };
  l.LightOnPlusSide = inTexels[axis] >= 0.0;
  const double side = l.LightOnPlusSide ? 1.0 : -1.0;

  // One layer toward the light along direction d (texels per world unit):
  // a world length of 1 / |d_axis|, moving d_across / |d_axis| texels
  // sideways. Directions nearly parallel to the layers are steered toward
  // the axis (vtkDOLimits::LightSweepMinimumAxisFraction).
  const auto step = [&](const Vec3& d, double& length, double across[2])
  {
    Vec3 t{ d[0] / l.TexelSize[0], d[1] / l.TexelSize[1], d[2] / l.TexelSize[2] };
    const double norm = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    const double along =
      std::max(side * t[axis], vtkDOLimits::LightSweepMinimumAxisFraction * norm);
    length = along > 0.0 ? 1.0 / along : 0.0;
    across[0] = t[l.Across[0]] * length;
    across[1] = t[l.Across[1]] * length;
  };
  const size_t k = cone.size();
  l.Offsets.resize(2 * k);
  l.Lengths.resize(k);
  for (size_t i = 0; i < k; ++i)
  {
    double length = 0.0, across[2];
    step(cone[i], length, across);
    l.Offsets[2 * i] = static_cast<float>(across[0] / l.Dimensions[0]);
    l.Offsets[2 * i + 1] = static_cast<float>(across[1] / l.Dimensions[1]);
    l.Lengths[i] = static_cast<float>(length);
  }
  double length = 0.0, across[2];
  step(toLight, length, across);
  l.SlabMiddle = Vec3{ 0, 0, 0 };
  l.SlabMiddle[axis] = 0.5 * side * l.TexelSize[axis];
  l.SlabMiddle[l.Across[0]] = 0.5 * across[0] * l.TexelSize[l.Across[0]];
  l.SlabMiddle[l.Across[1]] = 0.5 * across[1] * l.TexelSize[l.Across[1]];

  // Texel i along frame axis a sits at boxMin + i * size; the 3D texture's
  // coordinate c of its axis a(c) is (i + 1/2) / n.
  const int axes[3] = { l.Across[0], l.Across[1], axis };
  l.FrameToLight.fill(0.0);
  for (int c = 0; c < 3; ++c)
  {
    const int a = axes[c];
    const double n = l.Dimensions[c];
    const double scale = 1.0 / (l.TexelSize[a] * n);
    l.FrameToLight[4 * a + c] = scale;
    l.FrameToLight[12 + c] = 0.5 / n - boxMin[a] * scale;
  }
  l.FrameToLight[15] = 1.0;
  return l;
}

std::array<int, 3> vtkDOLightVisibility::GridFor(const Vec3& voxels, double sampleDistance)
{
  std::array<int, 3> grid;
  double scale = 1.0 / std::max(sampleDistance, 1e-3);
  for (int pass = 0; pass < 2; ++pass)
  {
    double texels = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      const double n = std::ceil(std::max(voxels[a], 0.0) * scale - 1e-9) + 1.0;
      grid[a] = static_cast<int>(
        std::min<double>(std::max(n, 2.0), vtkDOLimits::MaximumLightVolumeDimension));
      texels *= grid[a];
    }
    if (texels <= vtkDOLimits::MaximumLightVolumeTexels)
    {
      break;
    }
    // Over the budget: coarser along every axis alike.
    scale *= std::cbrt(vtkDOLimits::MaximumLightVolumeTexels / texels) * 0.999;
  }
  return grid;
}

bool vtkDOLightVisibility::Allocate(vtkOpenGLRenderWindow* context, int directions)
{
  if (this->Context && this->Context != context)
  {
    this->ReleaseGraphicsResources(this->Context);
  }
  this->Context = context;
  const int targets = directions / vtkDOLimits::LineDirectionsPerTarget;
  if (targets != this->StateTargets || !this->Target)
  {
    if (this->Target)
    {
      this->Target->ReleaseGraphicsResources(context);
    }
    this->Target = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->StateSize = { 0, 0 }; // the states too, for the new count
  }
  this->StateTargets = targets;
  this->Target->SetContext(context);
  return true;
}

bool vtkDOLightVisibility::PrepareSlot(int slot, const Layout& layout)
{
  vtkOpenGLRenderWindow* context = this->Context;
  if (this->VolumeDimensions[slot] != layout.Dimensions || !this->Volumes[slot]->GetHandle())
  {
    vtkTextureObject* volume = this->Volumes[slot];
    volume->ReleaseGraphicsResources(context);
    vtkDOTextures::SetSampling(volume, context, true);
    const std::array<int, 3>& d = layout.Dimensions;
    // V in [0, 1] needs no more than half floats (steps of 2^-11 near 1), and
    // the eye pass reads it at every sample: half the memory traffic.
    volume->SetInternalFormat(GL_R16F);
    if (!volume->Allocate3D(d[0], d[1], d[2], 1, VTK_FLOAT))
    {
      vtkErrorMacro("Could not allocate a light visibility volume of " << d[0] << "x" << d[1] << "x"
                                                                       << d[2] << " texels.");
      this->VolumeDimensions[slot] = { 0, 0, 0 };
      return false;
    }
    vtkDOTextures::SendParameters(volume);
    this->VolumeDimensions[slot] = d;
    this->Keys[slot].clear();
  }
  const std::array<int, 2> size{ layout.Dimensions[0], layout.Dimensions[1] };
  if (size != this->StateSize || !this->States[0][this->StateTargets - 1]->GetHandle())
  {
    for (int k = 0; k < 2; ++k)
    {
      for (int i = 0; i < MostTargets; ++i)
      {
        this->States[k][i]->ReleaseGraphicsResources(context);
      }
      for (int i = 0; i < this->StateTargets; ++i)
      {
        vtkTextureObject* state = this->States[k][i];
        vtkDOTextures::SetSampling(state, context, true);
        // A line that leaves the layer's sides has nothing more to cross.
        state->SetWrapS(vtkTextureObject::ClampToBorder);
        state->SetWrapT(vtkTextureObject::ClampToBorder);
        state->SetBorderColor(0.0f, 0.0f, 0.0f, 0.0f);
        if (!state->Allocate2D(size[0], size[1], 4, VTK_FLOAT))
        {
          vtkErrorMacro("Could not allocate the line states of a light visibility volume.");
          this->StateSize = { 0, 0 };
          return false;
        }
        vtkDOTextures::SendParameters(state);
      }
    }
    this->StateSize = size;
  }
  return true;
}

void vtkDOLightVisibility::ClearStates(int k)
{
  this->Target->Bind(GL_DRAW_FRAMEBUFFER);
  for (int i = 0; i < this->StateTargets; ++i)
  {
    this->Target->AddColorAttachment(i, this->States[k][i]);
  }
  vtkDOTextures::DrawBuffers(this->Context->GetState(), this->StateTargets);
  const float none[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  for (int i = 0; i < this->StateTargets; ++i)
  {
    glClearBufferfv(GL_COLOR, i, none);
  }
}

void vtkDOLightVisibility::BindLayerTarget(int k, int slot, int layer)
{
  this->Target->Bind(GL_DRAW_FRAMEBUFFER);
  for (int i = 0; i < this->StateTargets; ++i)
  {
    this->Target->AddColorAttachment(i, this->States[k][i]);
  }
  // vtkOpenGLFramebufferObject attaches 3D textures at layer 0 only.
  glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + this->StateTargets,
    this->Volumes[slot]->GetHandle(), 0, layer);
  vtkDOTextures::DrawBuffers(this->Context->GetState(), this->StateTargets + 1);
}

bool vtkDOLightVisibility::Holds(int slot, const std::vector<double>& key) const
{
  return !this->Keys[slot].empty() && this->Keys[slot] == key;
}

void vtkDOLightVisibility::Remember(int slot, const std::vector<double>& key)
{
  this->Keys[slot] = key;
}

void vtkDOLightVisibility::Forget(int slot)
{
  this->Keys[slot].clear();
}

void vtkDOLightVisibility::ReleaseGraphicsResources(vtkWindow* window)
{
  for (int s = 0; s < Most; ++s)
  {
    this->Volumes[s]->ReleaseGraphicsResources(window);
    this->VolumeDimensions[s] = { 0, 0, 0 };
    this->Keys[s].clear();
  }
  for (int k = 0; k < 2; ++k)
  {
    for (int i = 0; i < MostTargets; ++i)
    {
      this->States[k][i]->ReleaseGraphicsResources(window);
    }
  }
  this->StateSize = { 0, 0 };
  if (this->Target)
  {
    this->Target->ReleaseGraphicsResources(window);
  }
  this->Target = nullptr;
  this->Context = nullptr;
}

void vtkDOLightVisibility::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int s = 0; s < Most; ++s)
  {
    const std::array<int, 3>& d = this->VolumeDimensions[s];
    os << indent << "Volume" << s << ": " << d[0] << " x " << d[1] << " x " << d[2] << "\n";
  }
  os << indent << "StateTargets: " << this->StateTargets << "\n";
  os << indent << "LayersDrawn: " << this->LayersDrawn << "\n";
}
