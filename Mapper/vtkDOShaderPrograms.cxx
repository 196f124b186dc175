#include "vtkDOShaderPrograms.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"

#include "vtkDOCompositeFS.h"
#include "vtkDOSliceFS.h"
#include "vtkDOSliceVS.h"

#include <sstream>

vtkStandardNewMacro(vtkDOShaderPrograms);

vtkDOShaderPrograms::vtkDOShaderPrograms() = default;
vtkDOShaderPrograms::~vtkDOShaderPrograms() = default;

std::string vtkDOShaderPrograms::SliceFeatures::Defines() const
{
  std::ostringstream d;
  if (this->Occlusion)
  {
    d << "#define DOVR_OCCLUSION\n#define DOVR_KERNEL_TAPS " << this->KernelTaps << "\n";
  }
  if (this->Shade)
  {
    d << "#define DOVR_SHADE\n#define DOVR_MAX_LIGHTS " << MaximumNumberOfLights << "\n";
  }
  if (this->GradientOpacity)
  {
    d << "#define DOVR_GRADIENT_OPACITY\n";
  }
  if (this->Shade || this->GradientOpacity)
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
  return d.str();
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

vtkOpenGLQuadHelper* vtkDOShaderPrograms::BindSliceProgram(
  vtkOpenGLRenderWindow* context, const SliceFeatures& features)
{
  const std::string defines = features.Defines();
  std::string fs = vtkDOSliceFS;
  const std::string marker = "//DOVR::Defines";
  fs.replace(fs.find(marker), marker.size(), defines);
  return this->Bind(context, this->Slice[defines], vtkDOSliceVS, fs);
}

vtkOpenGLQuadHelper* vtkDOShaderPrograms::BindCompositeProgram(vtkOpenGLRenderWindow* context)
{
  return this->Bind(context, this->Composite, nullptr, vtkDOCompositeFS);
}

void vtkDOShaderPrograms::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& variant : this->Slice)
  {
    if (variant.second)
    {
      variant.second->ReleaseGraphicsResources(window);
    }
  }
  this->Slice.clear();
  if (this->Composite)
  {
    this->Composite->ReleaseGraphicsResources(window);
  }
  this->Composite.reset();
}

void vtkDOShaderPrograms::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSliceVariants: " << this->Slice.size() << "\n";
  os << indent << "Composite: " << (this->Composite ? "built" : "none") << "\n";
}
