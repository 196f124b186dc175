#include "vtkDOTextures.h"

#include "vtkDOLimits.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

namespace vtkDOTextures
{
void SetSampling(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, bool linear)
{
  texture->SetContext(context);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  texture->SetMinificationFilter(filter);
  texture->SetMagnificationFilter(filter);
}

void SendParameters(vtkTextureObject* texture)
{
  texture->Activate();
  texture->SendParameters();
  texture->Deactivate();
}

bool Create3D(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, const int dims[3],
  int components, int vtkType, void* data, bool linear)
{
  texture->ReleaseGraphicsResources(context);
  SetSampling(texture, context, linear);
  if (!texture->Create3DFromRaw(dims[0], dims[1], dims[2], components, vtkType, data))
  {
    return false;
  }
  SendParameters(texture);
  return true;
}

bool CreateTable(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, int width,
  int components, float* data, int rows)
{
  texture->ReleaseGraphicsResources(context);
  SetSampling(texture, context, true);
  if (!texture->Create2DFromRaw(width, rows, components, VTK_FLOAT, data))
  {
    return false;
  }
  SendParameters(texture);
  return true;
}

bool Allocate2D(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, int width, int height,
  int components, bool linear)
{
  SetSampling(texture, context, linear);
  if (!texture->Allocate2D(width, height, components, VTK_FLOAT))
  {
    return false;
  }
  SendParameters(texture);
  return true;
}

// vtkOpenGLState re-reads only the first draw buffer when a framebuffer is
// bound, so its cache of the others can be stale and would skip a needed
// glDrawBuffers. Setting a different list first forces the wanted one through.
void DrawBuffers(vtkOpenGLState* state, int count)
{
  constexpr int most = vtkDOLimits::MaximumNumberOfDrawBuffers;
  unsigned int buffers[most];
  std::fill(buffers, buffers + most, GL_NONE);
  buffers[0] = GL_COLOR_ATTACHMENT0;
  count = std::min(count, most);
  state->vtkglDrawBuffers(most, buffers);
  for (int i = 1; i < count; ++i)
  {
    buffers[i] = GL_COLOR_ATTACHMENT0 + i;
  }
  if (count > 1)
  {
    state->vtkglDrawBuffers(most, buffers);
  }
}
}
