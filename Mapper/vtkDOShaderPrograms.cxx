#include "vtkDOShaderPrograms.h"

#include "vtkDOLimits.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkDOShaderPrograms);

class vtkDOShaderPrograms::Quad
{
public:
  vtkSmartPointer<vtkShaderProgram> Program = vtkSmartPointer<vtkShaderProgram>::New();
  vtkNew<vtkOpenGLVertexArrayObject> VAO;

  void ReleaseGraphicsResources(vtkOpenGLRenderWindow* context)
  {
    if (context)
    {
      context->MakeCurrent();
      // The cache may still hold this program as the one bound.
      context->GetShaderCache()->ReleaseCurrentShader();
    }
    this->Program->ReleaseGraphicsResources(context);
    this->VAO->ReleaseGraphicsResources();
  }
};

vtkDOShaderPrograms::vtkDOShaderPrograms()
  : CacheSize(vtkDOLimits::ProgramCacheSize)
{
}

vtkDOShaderPrograms::~vtkDOShaderPrograms() = default;

std::unique_ptr<vtkDOShaderPrograms::Quad> vtkDOShaderPrograms::Compile(
  vtkOpenGLRenderWindow* context, const vtkDOShaderSource::Program& source)
{
  if (!source.Error.empty())
  {
    vtkErrorMacro("Cannot build a program for this frame: " << source.Error << ".");
    return nullptr;
  }
  auto quad = std::make_unique<Quad>();
  quad->Program->GetVertexShader()->SetSource(source.Vertex);
  quad->Program->GetFragmentShader()->SetSource(source.Fragment);
  quad->Program->SetNumberOfOutputs(source.Outputs);
  // Compiles (the program is not entered in the window's cache) and binds.
  if (!context->GetShaderCache()->ReadyShaderProgram(quad->Program))
  {
    vtkErrorMacro("Could not build a shader program of the directional occlusion mapper.");
    quad->ReleaseGraphicsResources(context);
    return nullptr;
  }
  vtkOpenGLBufferObject* vertices = context->GetTQuad2DVBO();
  const int stride = 4 * sizeof(float);
  quad->VAO->Bind();
  const bool bound = quad->VAO->AddAttributeArray(
                       quad->Program, vertices, "ndCoordIn", 0, stride, VTK_FLOAT, 2, false) &&
    quad->VAO->AddAttributeArray(
      quad->Program, vertices, "texCoordIn", 2 * sizeof(float), stride, VTK_FLOAT, 2, false);
  quad->VAO->Release();
  if (!bound)
  {
    vtkErrorMacro("Could not bind the screen quad's vertices to a shader program.");
    quad->ReleaseGraphicsResources(context);
    return nullptr;
  }
  return quad;
}

vtkDOShaderPrograms::Quad* vtkDOShaderPrograms::BindPass(
  vtkOpenGLRenderWindow* context, const vtkDOShaderSource::Request& request)
{
  auto found = this->Index.find(request.Key);
  if (found != this->Index.end())
  {
    this->Passes.splice(this->Passes.begin(), this->Passes, found->second);
    Quad* quad = this->Passes.front().second.get();
    Use(context, quad);
    return quad;
  }
  // Only a program not in the cache has its source put together.
  std::unique_ptr<Quad> quad = this->Compile(context, vtkDOShaderSource::Build(request));
  if (!quad)
  {
    return nullptr;
  }
  ++this->NumberOfCompiles;
  while (static_cast<int>(this->Passes.size()) >= this->CacheSize)
  {
    this->Passes.back().second->ReleaseGraphicsResources(context);
    this->Index.erase(this->Passes.back().first);
    this->Passes.pop_back();
  }
  this->Passes.emplace_front(request.Key, std::move(quad));
  this->Index[request.Key] = this->Passes.begin();
  Quad* bound = this->Passes.front().second.get();
  Use(context, bound); // releasing an evicted program unbinds whatever was bound
  return bound;
}

vtkDOShaderPrograms::Quad* vtkDOShaderPrograms::BindOcclusionProgram(
  vtkOpenGLRenderWindow* context, const SliceFeatures& features)
{
  return this->BindPass(context, vtkDOShaderSource::OcclusionRequest(features));
}

vtkDOShaderPrograms::Quad* vtkDOShaderPrograms::BindEyeProgram(
  vtkOpenGLRenderWindow* context, const SliceFeatures& features)
{
  return this->BindPass(context, vtkDOShaderSource::EyeRequest(features));
}

vtkDOShaderPrograms::Quad* vtkDOShaderPrograms::BindLightProgram(
  vtkOpenGLRenderWindow* context, const SliceFeatures& features, int directions)
{
  return this->BindPass(context, vtkDOShaderSource::LightRequest(features, directions));
}

vtkDOShaderPrograms::Quad* vtkDOShaderPrograms::BindCompositeProgram(vtkOpenGLRenderWindow* context)
{
  if (!this->Composite)
  {
    this->Composite = this->Compile(context, vtkDOShaderSource::Composite());
    if (!this->Composite)
    {
      return nullptr;
    }
  }
  Use(context, this->Composite.get());
  return this->Composite.get();
}

void vtkDOShaderPrograms::Use(vtkOpenGLRenderWindow* context, Quad* quad)
{
  context->GetShaderCache()->ReadyShaderProgram(quad->Program);
}

vtkShaderProgram* vtkDOShaderPrograms::GetProgram(Quad* quad)
{
  return quad->Program;
}

void vtkDOShaderPrograms::Draw(Quad* quad)
{
  quad->VAO->Bind();
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  quad->VAO->Release();
}

void vtkDOShaderPrograms::ReleaseGraphicsResources(vtkWindow* window)
{
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(window);
  for (Entry& entry : this->Passes)
  {
    entry.second->ReleaseGraphicsResources(context);
  }
  this->Passes.clear();
  this->Index.clear();
  if (this->Composite)
  {
    this->Composite->ReleaseGraphicsResources(context);
  }
  this->Composite.reset();
}

void vtkDOShaderPrograms::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CacheSize: " << this->CacheSize << "\n";
  os << indent << "NumberOfPrograms: " << this->Passes.size() << "\n";
  os << indent << "NumberOfCompiles: " << this->NumberOfCompiles << "\n";
  os << indent << "Composite: " << (this->Composite ? "built" : "none") << "\n";
}
