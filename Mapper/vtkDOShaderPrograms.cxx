#include "vtkDOShaderPrograms.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"

#include "vtkDOCommon.h"
#include "vtkDOCompositeFS.h"
#include "vtkDOEyeFS.h"
#include "vtkDOOcclusionFS.h"
#include "vtkDOSliceVS.h"
#include "vtkDOVolume.h"

#include <algorithm>
#include <cstdint>
#include <sstream>

vtkStandardNewMacro(vtkDOShaderPrograms);

vtkDOShaderPrograms::vtkDOShaderPrograms() = default;
vtkDOShaderPrograms::~vtkDOShaderPrograms() = default;

std::string vtkDOShaderPrograms::SliceFeatures::Defines() const
{
  std::ostringstream d;
  if (this->Occlusion)
  {
    d << "#define DOVR_OCCLUSION\n";
  }
  if (this->KernelTaps > 0)
  {
    d << "#define DOVR_KERNEL_TAPS " << this->KernelTaps << "\n";
    d << "#define DOVR_OCCLUSION_STRIDE " << this->OcclusionStride << "\n";
    if (this->LineDirections > 0)
    {
      d << "#define DOVR_STRAIGHT_LINES\n#define DOVR_LINE_DIRECTIONS " << this->LineDirections
        << "\n";
    }
    if (this->PrefilteredExtinction)
    {
      d << "#define DOVR_PREFILTERED_EXTINCTION\n";
    }
  }
  if (this->Shade)
  {
    d << "#define DOVR_SHADE\n#define DOVR_MAX_LIGHTS " << MaximumNumberOfLights << "\n";
  }
  const int volumes = static_cast<int>(this->Volumes.size());
  d << "#define DOVR_VOLUMES " << volumes << "\n";
  if (volumes > 1)
  {
    d << "#define DOVR_MULTI\n";
    if (this->AlignedVolumes)
    {
      d << "#define DOVR_ALIGNED_VOLUMES\n";
    }
  }
  for (int v = 0; v < volumes; ++v)
  {
    const VolumeFeatures& f = this->Volumes[v];
    d << "#define DOVR_COMPONENTS_" << v << " " << f.Components << "\n";
    if (f.Independent && f.Components > 1)
    {
      d << "#define DOVR_INDEPENDENT_" << v << "\n";
    }
    if (f.GradientOpacity)
    {
      d << "#define DOVR_GRADIENT_OPACITY_" << v << "\n";
    }
    if (f.TransferFunction2D)
    {
      d << "#define DOVR_TF2D_" << v << "\n";
    }
  }
  if (this->Shade || this->ClassifiesByGradient())
  {
    d << "#define DOVR_GRADIENT\n";
  }
  if (this->ClipPlanes > 0)
  {
    d << "#define DOVR_CLIP_PLANES " << this->ClipPlanes << "\n";
  }
  if (this->Cropping)
  {
    d << "#define DOVR_CROPPING\n";
  }
  if (this->Perspective)
  {
    d << "#define DOVR_PERSPECTIVE\n";
  }
  if (this->Jitter)
  {
    d << "#define DOVR_JITTER\n";
  }
  if (this->ViewOcclusion)
  {
    d << "#define DOVR_VIEW_OCCLUSION\n";
  }
  if (this->EmptySpaceSkipping)
  {
    d << "#define DOVR_EMPTY_SPACE_SKIPPING\n";
  }
  if (this->OpenRayTest)
  {
    d << "#define DOVR_OPEN_RAY_TEST\n";
  }
  if (this->Bricks > 1)
  {
    d << "#define DOVR_BRICKS " << this->Bricks << "\n";
  }
  return d.str();
}

bool vtkDOShaderPrograms::SliceFeatures::ClassifiesByGradient() const
{
  return std::any_of(this->Volumes.begin(), this->Volumes.end(),
    [](const VolumeFeatures& f) { return f.GradientOpacity || f.TransferFunction2D; });
}

vtkOpenGLQuadHelper* vtkDOShaderPrograms::Bind(vtkOpenGLRenderWindow* context,
  std::unique_ptr<vtkOpenGLQuadHelper>& helper, const char* vs, const std::string& fs)
{
  if (!helper)
  {
    helper = std::make_unique<vtkOpenGLQuadHelper>(context, vs, fs.c_str(), "");
  }
  if (!helper->Program || !helper->Program->GetCompiled())
  {
    vtkErrorMacro("Could not build a shader program of the directional occlusion mapper.");
    return nullptr;
  }
  context->GetShaderCache()->ReadyShaderProgram(helper->Program);
  return helper.get();
}

vtkOpenGLQuadHelper* vtkDOShaderPrograms::BindPass(
  vtkOpenGLRenderWindow* context, const char* source, const std::string& defines, int volumes)
{
  std::string fs = source;
  vtkShaderProgram::Substitute(fs, "//DOVR::Defines", defines);
  vtkShaderProgram::Substitute(fs, "//DOVR::Common", vtkDOCommon);
  std::string instances;
  for (int v = 0; v < volumes; ++v)
  {
    std::string volume = vtkDOVolume;
    vtkShaderProgram::Substitute(volume, "@V@", std::to_string(v));
    instances += volume;
  }
  vtkShaderProgram::Substitute(fs, "//DOVR::Volumes", instances);
  // The source pointer tells the two passes apart in the variant key.
  const std::string key = std::to_string(reinterpret_cast<std::uintptr_t>(source)) + defines;
  return this->Bind(context, this->Passes[key], vtkDOSliceVS, fs);
}

vtkOpenGLQuadHelper* vtkDOShaderPrograms::BindOcclusionProgram(
  vtkOpenGLRenderWindow* context, const SliceFeatures& features)
{
  SliceFeatures f = features;
  f.Shade = false;
  f.Jitter = false;
  return this->BindPass(context, vtkDOOcclusionFS, f.Defines(), static_cast<int>(f.Volumes.size()));
}

vtkOpenGLQuadHelper* vtkDOShaderPrograms::BindEyeProgram(
  vtkOpenGLRenderWindow* context, const SliceFeatures& features)
{
  SliceFeatures f = features;
  f.KernelTaps = 0;
  f.LineDirections = 0;
  f.PrefilteredExtinction = false;
  return this->BindPass(context, vtkDOEyeFS, f.Defines(), static_cast<int>(f.Volumes.size()));
}

vtkOpenGLQuadHelper* vtkDOShaderPrograms::BindCompositeProgram(vtkOpenGLRenderWindow* context)
{
  return this->Bind(context, this->Composite, nullptr, vtkDOCompositeFS);
}

void vtkDOShaderPrograms::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& variant : this->Passes)
  {
    if (variant.second)
    {
      variant.second->ReleaseGraphicsResources(window);
    }
  }
  this->Passes.clear();
  if (this->Composite)
  {
    this->Composite->ReleaseGraphicsResources(window);
  }
  this->Composite.reset();
}

void vtkDOShaderPrograms::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfVariants: " << this->Passes.size() << "\n";
  os << indent << "Composite: " << (this->Composite ? "built" : "none") << "\n";
}
