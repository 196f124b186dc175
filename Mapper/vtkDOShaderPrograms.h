/**
 * @class vtkDOShaderPrograms
 * @brief The mapper's GLSL programs: the occlusion pass and the eye pass, one
 * variant per feature set, and the final composite.
 *
 * The pass shaders (Shaders/vtkDOOcclusionFS.glsl, vtkDOEyeFS.glsl, both
 * including vtkDOCommon.glsl, which holds vtkDOVolume.glsl once per volume)
 * are specialised with #defines, so a frame without shading, clipping or
 * occlusion runs none of that code. Variants are kept until
 * ReleaseGraphicsResources; the render window's shader cache owns the compiled
 * programs.
 */

#ifndef vtkDOShaderPrograms_h
#define vtkDOShaderPrograms_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkObject.h"

#include <map>    // for std::map
#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOShaderPrograms : public vtkObject
{
public:
  static vtkDOShaderPrograms* New();
  vtkTypeMacro(vtkDOShaderPrograms, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How one volume of the sweep is classified (vtkDOVolume.glsl).
  struct VolumeFeatures
  {
    int Components = 1;       // 1 to 4
    bool Independent = false; // components classified apart
    bool GradientOpacity = false;
    bool TransferFunction2D = false;
  };

  /// Most volumes one sweep samples together.
  static constexpr int MaximumNumberOfVolumes = 4;

  /// What one pass program must do.
  struct SliceFeatures
  {
    std::vector<VolumeFeatures> Volumes = std::vector<VolumeFeatures>(1);
    bool Occlusion = true;
    int KernelTaps = 8;
    int OcclusionStride = 1;
    int LineDirections = 0; // > 0: straight-line occlusion with this many directions
    bool PrefilteredExtinction = false;
    bool Shade = false;
    int ClipPlanes = 0;
    bool Cropping = false;
    bool Perspective = true;
    bool Jitter = false;
    bool ViewOcclusion = false; // ConeAngle 0: V from the eye pass's own opacity
    bool EmptySpaceSkipping = true;
    bool OpenRayTest = false;    // the eye pass as the "is any ray still open" query
    int Bricks = 1;              // > 1: the volume is a grid of this many brick textures
    bool AlignedVolumes = false; // several volumes on one grid and placement

    std::string Defines() const;
    // Whether some volume needs gradients for its classification.
    bool ClassifiesByGradient() const;
  };

  /// Most lights the shading loop takes from the renderer.
  static constexpr int MaximumNumberOfLights = 6;

  /**
   * The occlusion-pass or eye-pass program for `features`, compiled on first
   * use and bound (ready for uniforms). nullptr, with an error, if it does not
   * compile.
   */
  vtkOpenGLQuadHelper* BindOcclusionProgram(vtkOpenGLRenderWindow* context, const SliceFeatures& f);
  vtkOpenGLQuadHelper* BindEyeProgram(vtkOpenGLRenderWindow* context, const SliceFeatures& f);

  /// The composite program, bound.
  vtkOpenGLQuadHelper* BindCompositeProgram(vtkOpenGLRenderWindow* context);

  /// Number of pass-program variants built so far.
  int GetNumberOfVariants() const { return static_cast<int>(this->Passes.size()); }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOShaderPrograms();
  ~vtkDOShaderPrograms() override;

private:
  vtkDOShaderPrograms(const vtkDOShaderPrograms&) = delete;
  void operator=(const vtkDOShaderPrograms&) = delete;

  vtkOpenGLQuadHelper* Bind(vtkOpenGLRenderWindow* context, std::unique_ptr<vtkOpenGLQuadHelper>& h,
    const char* vs, const std::string& fs);

  vtkOpenGLQuadHelper* BindPass(
    vtkOpenGLRenderWindow* context, const char* source, const std::string& defines, int volumes);

  std::map<std::string, std::unique_ptr<vtkOpenGLQuadHelper>> Passes;
  std::unique_ptr<vtkOpenGLQuadHelper> Composite;
};

#endif
