#include "vtkDOOcclusionBuffers.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkDOOcclusionBuffers);

vtkDOOcclusionBuffers::~vtkDOOcclusionBuffers() = default;

namespace
{
bool AllocateColor(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, int width,
  int height, int components, bool linear)
{
  texture->SetContext(context);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  texture->SetMinificationFilter(filter);
  texture->SetMagnificationFilter(filter);
  if (!texture->Allocate2D(width, height, components, VTK_FLOAT))
  {
    return false;
  }
  texture->Activate();
  texture->SendParameters();
  texture->Deactivate();
  return true;
}
}

bool vtkDOOcclusionBuffers::Allocate(vtkOpenGLRenderWindow* context, int width, int height)
{
  if (context == this->Context && width == this->Width && height == this->Height &&
    this->Eye[0]->GetHandle())
  {
    return true;
  }
  if (this->Context)
  {
    this->ReleaseGraphicsResources(this->Context);
  }
  this->Context = context;
  this->Width = width;
  this->Height = height;

  vtkOpenGLState* state = context->GetState();
  state->PushFramebufferBindings();
  bool ok = true;
  const char* status = "";
  for (int k = 0; k < 2 && ok; ++k)
  {
    // The eye buffer is read at pixel centres only; the occlusion buffer is
    // read between pixels by the cone kernel, so it filters linearly.
    ok = AllocateColor(this->Eye[k], context, width, height, 4, false) &&
      AllocateColor(this->Occlusion[k], context, width, height, 4, true);
    if (ok)
    {
      this->Targets[k]->SetContext(context);
      this->Targets[k]->Bind(GL_DRAW_FRAMEBUFFER);
      this->Targets[k]->AddColorAttachment(0, this->Eye[k]);
      this->Targets[k]->AddColorAttachment(1, this->Occlusion[k]);
      this->BindTarget(k, 2);
      ok = vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, status);
    }
  }

  if (ok)
  {
    // Same depth format as the render window's framebuffer, so a blit can copy it.
    this->Depth->SetContext(context);
    this->Depth->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Depth->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    ok = context->GetStencilCapable() ? this->Depth->AllocateDepthStencil(width, height)
                                      : this->Depth->AllocateDepth(width, height,
                                          vtkTextureObject::Float32);
    ok = ok && AllocateColor(this->DepthColor, context, width, height, 4, false);
    if (ok)
    {
      this->DepthTarget->SetContext(context);
      this->DepthTarget->Bind(GL_DRAW_FRAMEBUFFER);
      this->DepthTarget->AddDepthAttachment(this->Depth);
      this->DepthTarget->AddColorAttachment(0, this->DepthColor);
      this->DepthTarget->ActivateDrawBuffers(1);
      ok = vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, status);
    }
  }
  state->PopFramebufferBindings();
  if (!ok)
  {
    vtkErrorMacro("Could not create the float render targets (" << width << "x" << height
                                                                << "): " << status);
    this->ReleaseGraphicsResources(context);
  }
  return ok;
}

bool vtkDOOcclusionBuffers::CaptureSceneDepth(int x, int y)
{
  vtkOpenGLState* state = this->Context->GetState();
  // The scene is whatever framebuffer is bound for drawing now.
  int sceneFramebuffer = 0;
  state->vtkglGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &sceneFramebuffer);
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned int>(sceneFramebuffer));
  this->DepthTarget->Bind(GL_DRAW_FRAMEBUFFER);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  while (glGetError() != GL_NO_ERROR)
  {
  }
  glBlitFramebuffer(x, y, x + this->Width, y + this->Height, 0, 0, this->Width, this->Height,
    GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  const bool ok = glGetError() == GL_NO_ERROR;
  if (!ok)
  {
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    state->vtkglDepthMask(GL_TRUE);
    const float far = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &far);
  }
  state->PopFramebufferBindings();
  return ok;
}

void vtkDOOcclusionBuffers::Clear()
{
  vtkOpenGLState* state = this->Context->GetState();
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglColorMask colorMask(state);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const float transparent[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  const float visible[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
  for (int k = 0; k < 2; ++k)
  {
    this->BindTarget(k);
    glClearBufferfv(GL_COLOR, 0, transparent);
    glClearBufferfv(GL_COLOR, 1, visible);
  }
}

void vtkDOOcclusionBuffers::BindTarget(int k, int attachments)
{
  this->Targets[k]->Bind(GL_DRAW_FRAMEBUFFER);
  // vtkOpenGLState re-reads only the first draw buffer when a framebuffer is
  // bound, so its cache of the second can be stale and would skip the call
  // below. Setting a different second buffer first forces both through.
  unsigned int buffers[2] = { GL_COLOR_ATTACHMENT0, GL_NONE };
  vtkOpenGLState* state = this->Context->GetState();
  state->vtkglDrawBuffers(2, buffers);
  if (attachments == 2)
  {
    buffers[1] = GL_COLOR_ATTACHMENT1;
    state->vtkglDrawBuffers(2, buffers);
  }
}

void vtkDOOcclusionBuffers::ReleaseGraphicsResources(vtkWindow* window)
{
  for (int k = 0; k < 2; ++k)
  {
    this->Targets[k]->ReleaseGraphicsResources(window);
    this->Eye[k]->ReleaseGraphicsResources(window);
    this->Occlusion[k]->ReleaseGraphicsResources(window);
  }
  this->DepthTarget->ReleaseGraphicsResources(window);
  this->Depth->ReleaseGraphicsResources(window);
  this->DepthColor->ReleaseGraphicsResources(window);
  this->Width = this->Height = 0;
  this->Context = nullptr;
}

void vtkDOOcclusionBuffers::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
}
