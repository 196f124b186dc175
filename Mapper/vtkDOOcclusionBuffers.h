/**
 * @class vtkDOOcclusionBuffers
 * @brief Float render targets of the slice sweep.
 *
 * - Eye buffers (full viewport, RGBA32F, premultiplied colour and alpha), two
 *   for ping-pong: each eye pass reads one and writes the other. For
 *   RenderToImage each has a second target (R32F): the window depth of the
 *   ray's first sample with opacity, 2 where there is none yet.
 * - Occlusion state (the viewport divided by the occlusion sample distance),
 *   two sets for ping-pong: what occludes the view toward the viewer, carried
 *   from slice to slice, one R32F target of occlusion 1 - V for the disk blur,
 *   or K/4 RGBA32F targets holding one occlusion 1 - T per cone direction
 *   for the straight lines. Both start at 0 and grow by sums, which keep their
 *   float precision over thousands of faint slices.
 * - The visibility stack (R32F 3D texture, one layer per slice of the current
 *   group of slices): each occlusion pass also stores the blurred visibility of
 *   its slice there, for the eye pass that composites the group.
 * - A copy of the scene's depth buffer, to stop at opaque geometry.
 *
 * All are 32-bit float: the occlusion accumulates thousands of small
 * contributions, which 8- or 16-bit targets cannot hold.
 */

#ifndef vtkDOOcclusionBuffers_h
#define vtkDOOcclusionBuffers_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOLimits.h"                    // for the most state targets
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

#include <array>  // for std::array
#include <vector> // for std::vector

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

  /**
   * (Re)allocate for a viewport of width x height pixels; occlusion state of
   * ceil(size / occlusionFactor) in `stateTargets` (1 to 4) targets of
   * `stateComponents` (1 or 4) floats, and a stack of `stackDepth` layers of
   * `stackComponents` floats (2 with a near field: the far field at an
   * update's start and end), or none when `occlusion` is off; the eye
   * buffers' first-hit targets when `firstHit`. Does nothing when nothing
   * changed.
   */
  bool Allocate(vtkOpenGLRenderWindow* context, int width, int height, bool occlusion,
    int occlusionFactor, int stackDepth, int stateTargets = 1, int stateComponents = 1,
    int stackComponents = 1, bool firstHit = false);

  /**
   * Copy the depth of the framebuffer bound for drawing now, from the
   * rectangle at (x, y) of our size, into the depth texture. Returns false when
   * the copy failed; the depth texture then holds "far" everywhere.
   */
  bool CaptureSceneDepth(int x, int y);

  /// Eye buffers to 0, first hits to 2 (none); occlusion buffers and the stack to 1 (fully visible).
  void Clear();

  /// Bind eye buffer k (and its first-hit target) for drawing.
  void BindEyeTarget(int k);

  /**
   * Bind occlusion state set k (attachments 0 .. stateTargets - 1) and stack
   * layers firstLayer .. firstLayer + layers - 1 (the next attachments; eight in all at most).
   */
  void BindOcclusionTarget(int k, int firstLayer, int layers);

  vtkTextureObject* GetEyeTexture(int k) { return this->Eye[k]; }
  /// Eye buffer k's first-hit target; null without one.
  vtkTextureObject* GetFirstHitTexture(int k)
  {
    return this->HasFirstHit ? this->Hit[k].Get() : nullptr;
  }
  vtkTextureObject* GetOcclusionTexture(int k, int target = 0)
  {
    return this->Occlusion[k][target];
  }
  int GetNumberOfStateTargets() const { return this->StateTargets; }
  vtkTextureObject* GetStackTexture() { return this->Stack; }
  vtkTextureObject* GetDepthTexture() { return this->Depth; }
  vtkOpenGLFramebufferObject* GetEyeFramebuffer(int k) { return this->EyeTargets[k]; }

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }
  int GetOcclusionWidth() const { return this->OcclusionWidth; }
  int GetOcclusionHeight() const { return this->OcclusionHeight; }
  int GetStackDepth() const { return this->StackDepth; }

  ///@{
  /**
   * Read back, rows bottom to top: eye buffer k (premultiplied RGBA), its
   * first-hit target (one float a pixel; needs them allocated) and the
   * captured scene depth (window depth). The caller saves the framebuffer
   * bindings.
   */
  void ReadEye(int k, std::vector<float>& rgba);
  void ReadFirstHit(int k, std::vector<float>& depths);
  void ReadSceneDepth(std::vector<float>& depths);
  /// Line state target `target` of set k over `rect` (x, y, width, height texels), RGBA.
  void ReadState(int k, int target, const std::array<int, 4>& rect, std::vector<float>& rgba);
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOOcclusionBuffers() = default;
  ~vtkDOOcclusionBuffers() override;

private:
  vtkDOOcclusionBuffers(const vtkDOOcclusionBuffers&) = delete;
  void operator=(const vtkDOOcclusionBuffers&) = delete;

  bool AllocateOcclusion();
  bool AllocateDepth();
  int SceneDepthFormat(unsigned int framebuffer);

  // vtkTextureObject's depth formats, plus depth-stencil.
  static constexpr int DepthStencil = 100;
  int DepthFormat = DepthStencil;

  vtkNew<vtkOpenGLFramebufferObject> EyeTargets[2];
  vtkNew<vtkTextureObject> Eye[2];
  vtkNew<vtkTextureObject> Hit[2];
  vtkNew<vtkOpenGLFramebufferObject> OcclusionTargets[2];
  vtkNew<vtkTextureObject> Occlusion[2][vtkDOLimits::MaximumNumberOfLineTargets];
  vtkNew<vtkTextureObject> Stack;
  vtkNew<vtkOpenGLFramebufferObject> DepthTarget;
  vtkNew<vtkTextureObject> Depth;
  vtkNew<vtkTextureObject> DepthColor; // completes the depth framebuffer
  vtkOpenGLRenderWindow* Context = nullptr;
  int Width = 0;
  int Height = 0;
  bool HasOcclusion = false;
  bool HasFirstHit = false;
  int OcclusionFactor = 1;
  int OcclusionWidth = 0;
  int OcclusionHeight = 0;
  int StackDepth = 0;
  int StateTargets = 1;
  int StackComponents = 1;
  int StateComponents = 1;
};

#endif
