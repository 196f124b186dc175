#include "vtkDOOcclusionBuffers.h"

#include "vtkDOLimits.h"

#include "vtkDOTextures.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

vtkStandardNewMacro(vtkDOOcclusionBuffers);

vtkDOOcclusionBuffers::~vtkDOOcclusionBuffers() = default;

namespace
{
bool Complete(const char*& status)
{
  return vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_DRAW_FRAMEBUFFER, status);
}

using vtkDOTextures::DrawBuffers;
}

bool vtkDOOcclusionBuffers::Allocate(vtkOpenGLRenderWindow* context, int width, int height,
  bool occlusion, int occlusionFactor, int stackDepth, int stateTargets, int stateComponents,
  int stackComponents, bool firstHit)
{
  const bool same = context == this->Context && width == this->Width && height == this->Height &&
    occlusion == this->HasOcclusion && firstHit == this->HasFirstHit &&
    (!occlusion ||
      (occlusionFactor == this->OcclusionFactor && stackDepth == this->StackDepth &&
        stateTargets == this->StateTargets && stateComponents == this->StateComponents &&
        stackComponents == this->StackComponents)) &&
    this->Eye[0]->GetHandle();
  if (same)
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
  this->HasOcclusion = occlusion;
  this->HasFirstHit = firstHit;
  this->OcclusionFactor = occlusionFactor;
  this->OcclusionWidth = (width + occlusionFactor - 1) / occlusionFactor;
  this->OcclusionHeight = (height + occlusionFactor - 1) / occlusionFactor;
  this->StackDepth = occlusion ? stackDepth : 0;
  this->StateTargets = stateTargets;
  this->StateComponents = stateComponents;
  this->StackComponents = stackComponents;

  vtkOpenGLState* state = context->GetState();
  state->PushFramebufferBindings();
  const char* status = "";
  bool ok = true;
  for (int k = 0; k < 2 && ok; ++k)
  {
    ok = vtkDOTextures::Allocate2D(this->Eye[k], context, width, height, 4, false) &&
      (!firstHit || vtkDOTextures::Allocate2D(this->Hit[k], context, width, height, 1, false));
    if (ok)
    {
      this->EyeTargets[k]->SetContext(context);
      this->EyeTargets[k]->Bind(GL_DRAW_FRAMEBUFFER);
      this->EyeTargets[k]->AddColorAttachment(0, this->Eye[k]);
      if (firstHit)
      {
        this->EyeTargets[k]->AddColorAttachment(1, this->Hit[k]);
      }
      DrawBuffers(state, firstHit ? 2 : 1);
      ok = Complete(status);
    }
  }
  ok = ok && (!occlusion || this->AllocateOcclusion()) && this->AllocateDepth();
  if (ok)
  {
    for (int k = 0; k < (occlusion ? 2 : 0) && ok; ++k)
    {
      this->BindOcclusionTarget(k, 0, 1);
      ok = Complete(status);
    }
    if (ok)
    {
      this->DepthTarget->Bind(GL_DRAW_FRAMEBUFFER);
      ok = Complete(status);
    }
  }
  state->PopFramebufferBindings();
  if (!ok)
  {
    vtkErrorMacro("Could not create the float render targets of " << width << "x" << height
                                                                  << " pixels: " << status);
    this->ReleaseGraphicsResources(context);
  }
  return ok;
}

bool vtkDOOcclusionBuffers::AllocateOcclusion()
{
  vtkOpenGLRenderWindow* context = this->Context;
  for (int k = 0; k < 2; ++k)
  {
    for (int i = 0; i < this->StateTargets; ++i)
    {
      // Read between texels by the cone kernel, so filtered linearly.
      if (!vtkDOTextures::Allocate2D(this->Occlusion[k][i], context, this->OcclusionWidth,
            this->OcclusionHeight, this->StateComponents, true))
      {
        return false;
      }
    }
    this->OcclusionTargets[k]->SetContext(context);
  }
  vtkDOTextures::SetSampling(this->Stack, context, true);
  // Per slice the visibility, or with a near field the far field at the
  // update's start (r) and end (g). (Half floats were tried: their rounding
  // of V let more absorption brighten a pixel by 2e-4, TestDOInvariants.)
  if (!this->Stack->Allocate3D(this->OcclusionWidth, this->OcclusionHeight, this->StackDepth,
        this->StackComponents, VTK_FLOAT))
  {
    return false;
  }
  vtkDOTextures::SendParameters(this->Stack);
  return true;
}

bool vtkDOOcclusionBuffers::AllocateDepth()
{
  // A blit copies depth only between equal formats, so the texture takes the
  // format of the scene's depth buffer (DepthFormat), found at capture time.
  vtkOpenGLRenderWindow* context = this->Context;
  vtkDOTextures::SetSampling(this->Depth, context, false);
  bool ok = false;
  switch (this->DepthFormat)
  {
    case DepthStencil:
      // GL_DEPTH24_STENCIL8; a float depth-stencil scene fails the blit (warned).
      ok = this->Depth->AllocateDepthStencil(this->Width, this->Height);
      break;
    default:
      ok = this->Depth->AllocateDepth(this->Width, this->Height, this->DepthFormat);
      break;
  }
  if (!ok ||
    !vtkDOTextures::Allocate2D(this->DepthColor, context, this->Width, this->Height, 4, false))
  {
    return false;
  }
  this->DepthTarget->SetContext(context);
  this->DepthTarget->Bind(GL_DRAW_FRAMEBUFFER);
  this->DepthTarget->AddDepthAttachment(this->Depth);
  this->DepthTarget->AddColorAttachment(0, this->DepthColor);
  DrawBuffers(context->GetState(), 1);
  return true;
}

int vtkDOOcclusionBuffers::SceneDepthFormat(unsigned int framebuffer)
{
  const GLenum attachment = framebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  int bits = 0, stencil = 0, type = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
  if (stencil > 0)
  {
    return DepthStencil;
  }
  if (type == GL_FLOAT)
  {
    return vtkTextureObject::Float32;
  }
  return bits <= 16 ? vtkTextureObject::Fixed16
                    : (bits <= 24 ? vtkTextureObject::Fixed24 : vtkTextureObject::Fixed32);
}

bool vtkDOOcclusionBuffers::CaptureSceneDepth(int x, int y)
{
  vtkOpenGLState* state = this->Context->GetState();
  int sceneFramebuffer = 0;
  state->vtkglGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &sceneFramebuffer);
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned int>(sceneFramebuffer));
  while (glGetError() != GL_NO_ERROR)
  {
  }
  const int format = this->SceneDepthFormat(static_cast<unsigned int>(sceneFramebuffer));
  if (format != this->DepthFormat)
  {
    this->DepthTarget->ReleaseGraphicsResources(this->Context);
    this->Depth->ReleaseGraphicsResources(this->Context);
    this->Depth->ResetFormatAndType();
    this->DepthFormat = format;
    if (!this->AllocateDepth())
    {
      vtkErrorMacro("Could not allocate a depth texture like the scene's.");
    }
  }
  this->DepthTarget->Bind(GL_DRAW_FRAMEBUFFER);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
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
  // Nothing in front yet: zero occlusion (disk) or optical depth (lines).
  const float unoccluded[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  const float noHit[4] = { 2.0f, 2.0f, 2.0f, 2.0f };
  for (int k = 0; k < 2; ++k)
  {
    this->BindEyeTarget(k);
    glClearBufferfv(GL_COLOR, 0, transparent);
    if (this->HasFirstHit)
    {
      glClearBufferfv(GL_COLOR, 1, noHit);
    }
  }
  if (this->HasOcclusion)
  {
    for (int k = 0; k < 2; ++k)
    {
      this->BindOcclusionTarget(k, 0, 1);
      for (int i = 0; i < this->StateTargets; ++i)
      {
        glClearBufferfv(GL_COLOR, i, unoccluded);
      }
    }
  }
}

void vtkDOOcclusionBuffers::BindEyeTarget(int k)
{
  this->EyeTargets[k]->Bind(GL_DRAW_FRAMEBUFFER);
  DrawBuffers(this->Context->GetState(), this->HasFirstHit ? 2 : 1);
}

void vtkDOOcclusionBuffers::BindOcclusionTarget(int k, int firstLayer, int layers)
{
  vtkOpenGLFramebufferObject* target = this->OcclusionTargets[k];
  target->Bind(GL_DRAW_FRAMEBUFFER);
  for (int i = 0; i < this->StateTargets; ++i)
  {
    target->AddColorAttachment(i, this->Occlusion[k][i]);
  }
  // vtkOpenGLFramebufferObject does not re-attach the same texture at another
  // layer, so the stack layers are attached here directly.
  for (int m = 0; m < layers; ++m)
  {
    glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + this->StateTargets + m,
      this->Stack->GetHandle(), 0, firstLayer + m);
  }
  DrawBuffers(this->Context->GetState(), this->StateTargets + layers);
}

void vtkDOOcclusionBuffers::ReadEye(int k, std::vector<float>& rgba)
{
  rgba.resize(4 * static_cast<size_t>(this->Width) * this->Height);
  this->EyeTargets[k]->Bind(GL_READ_FRAMEBUFFER);
  this->EyeTargets[k]->ActivateReadBuffer(0);
  this->Context->GetState()->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, this->Width, this->Height, GL_RGBA, GL_FLOAT, rgba.data());
}

void vtkDOOcclusionBuffers::ReadState(
  int k, int target, const std::array<int, 4>& rect, std::vector<float>& rgba)
{
  rgba.resize(4 * static_cast<size_t>(rect[2]) * rect[3]);
  vtkOpenGLFramebufferObject* framebuffer = this->OcclusionTargets[k];
  // The sweep attached the state targets (BindOcclusionTarget).
  framebuffer->Bind(GL_READ_FRAMEBUFFER);
  framebuffer->ActivateReadBuffer(target);
  this->Context->GetState()->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(rect[0], rect[1], rect[2], rect[3], GL_RGBA, GL_FLOAT, rgba.data());
}

void vtkDOOcclusionBuffers::ReadFirstHit(int k, std::vector<float>& depths)
{
  depths.assign(static_cast<size_t>(this->Width) * this->Height, 2.0f);
  if (!this->HasFirstHit)
  {
    return;
  }
  this->EyeTargets[k]->Bind(GL_READ_FRAMEBUFFER);
  this->EyeTargets[k]->ActivateReadBuffer(1);
  this->Context->GetState()->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, this->Width, this->Height, GL_RED, GL_FLOAT, depths.data());
  this->EyeTargets[k]->ActivateReadBuffer(0);
}

void vtkDOOcclusionBuffers::ReadSceneDepth(std::vector<float>& depths)
{
  depths.resize(static_cast<size_t>(this->Width) * this->Height);
  this->DepthTarget->Bind(GL_READ_FRAMEBUFFER);
  this->Context->GetState()->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, this->Width, this->Height, GL_DEPTH_COMPONENT, GL_FLOAT, depths.data());
}

void vtkDOOcclusionBuffers::ReleaseGraphicsResources(vtkWindow* window)
{
  for (int k = 0; k < 2; ++k)
  {
    this->EyeTargets[k]->ReleaseGraphicsResources(window);
    this->Eye[k]->ReleaseGraphicsResources(window);
    this->Hit[k]->ReleaseGraphicsResources(window);
    this->OcclusionTargets[k]->ReleaseGraphicsResources(window);
    for (auto& texture : this->Occlusion[k])
    {
      texture->ReleaseGraphicsResources(window);
    }
  }
  this->Stack->ReleaseGraphicsResources(window);
  this->DepthTarget->ReleaseGraphicsResources(window);
  this->Depth->ReleaseGraphicsResources(window);
  this->DepthColor->ReleaseGraphicsResources(window);
  this->Width = this->Height = 0;
  this->HasFirstHit = false;
  this->Context = nullptr;
}

void vtkDOOcclusionBuffers::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Width << "x" << this->Height << "\n";
  os << indent << "Occlusion: " << (this->HasOcclusion ? "on" : "off") << ", "
     << this->OcclusionWidth << "x" << this->OcclusionHeight << " (factor " << this->OcclusionFactor
     << ")\n";
  os << indent << "StackDepth: " << this->StackDepth << "\n";
  os << indent << "FirstHit: " << (this->HasFirstHit ? "on" : "off") << "\n";
}
