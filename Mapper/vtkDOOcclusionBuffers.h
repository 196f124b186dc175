/**
 * @class vtkDOOcclusionBuffers
 * @brief Float render targets of the slice sweep: ping-pong eye and occlusion
 * buffers, and a copy of the scene's depth buffer.
 *
 * Target k (0 or 1) is a framebuffer with two colour attachments: the eye
 * buffer (premultiplied RGB and alpha accumulated front to back) and the
 * occlusion buffer (transmittance toward the viewer, in the red channel). Each
 * slice reads one target and writes the other, so no texture is read while it
 * is written. All are 32-bit float; the occlusion multiplies thousands of
 * factors close to one, which 8- or 16-bit targets cannot hold.
 */

#ifndef vtkDOOcclusionBuffers_h
#define vtkDOOcclusionBuffers_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOOcclusionBuffers : public vtkObject
{
public:
  static vtkDOOcclusionBuffers* New();
  vtkTypeMacro(vtkDOOcclusionBuffers, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// (Re)allocate for a viewport of width x height pixels, if needed.
  bool Allocate(vtkOpenGLRenderWindow* context, int width, int height);

  /**
   * Copy the depth of the framebuffer currently bound for reading, from the
   * rectangle at (x, y) of our size, into the depth texture. Returns false when
   * the copy failed (the formats do not match); the depth texture then holds
   * "far" everywhere.
   */
  bool CaptureSceneDepth(int x, int y);

  /// Eye buffers to 0, occlusion buffers to 1 (fully visible), in both targets.
  void Clear();

  /// Bind target k for drawing, with its first `attachments` (1 or 2) active.
  void BindTarget(int k, int attachments = 2);

  vtkTextureObject* GetEyeTexture(int k) { return this->Eye[k]; }
  vtkTextureObject* GetOcclusionTexture(int k) { return this->Occlusion[k]; }
  vtkTextureObject* GetDepthTexture() { return this->Depth; }
  vtkOpenGLFramebufferObject* GetTarget(int k) { return this->Targets[k]; }

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOOcclusionBuffers() = default;
  ~vtkDOOcclusionBuffers() override;

private:
  vtkDOOcclusionBuffers(const vtkDOOcclusionBuffers&) = delete;
  void operator=(const vtkDOOcclusionBuffers&) = delete;

  vtkNew<vtkOpenGLFramebufferObject> Targets[2];
  vtkNew<vtkTextureObject> Eye[2];
  vtkNew<vtkTextureObject> Occlusion[2];
  vtkNew<vtkOpenGLFramebufferObject> DepthTarget;
  vtkNew<vtkTextureObject> Depth;
  vtkNew<vtkTextureObject> DepthColor; // completes the depth framebuffer
  vtkOpenGLRenderWindow* Context = nullptr;
  int Width = 0;
  int Height = 0;
};

#endif
