/**
 * @class vtkDOShaderPrograms
 * @brief The mapper's GLSL programs: one slice program per feature set, and
 * the composite program.
 *
 * The slice fragment shader (Shaders/vtkDOSliceFS.glsl) is specialised with
 * #defines, so a frame without shading, clipping or occlusion runs none of that
 * code. Variants are kept until ReleaseGraphicsResources; the render window's
 * shader cache owns the compiled programs.
 */

#ifndef vtkDOShaderPrograms_h
#define vtkDOShaderPrograms_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkObject.h"

#include <map>    // for std::map
#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOShaderPrograms : public vtkObject
{
public:
  static vtkDOShaderPrograms* New();
  vtkTypeMacro(vtkDOShaderPrograms, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What one slice program must do.
  struct SliceFeatures
  {
    bool Occlusion = true;
    int KernelTaps = 8;
    bool Shade = false;
    bool GradientOpacity = false;
    int ClipPlanes = 0;
    bool Cropping = false;
    bool Perspective = true;

    std::string Defines() const;
  };

  /// Most lights the shading loop takes from the renderer.
  static constexpr int MaximumNumberOfLights = 6;

  /**
   * The slice program for `features`, compiled on first use and bound
   * (ready for uniforms). nullptr, with an error, if it does not compile.
   */
  vtkOpenGLQuadHelper* BindSliceProgram(vtkOpenGLRenderWindow* context, const SliceFeatures& f);

  /// The composite program, bound.
  vtkOpenGLQuadHelper* BindCompositeProgram(vtkOpenGLRenderWindow* context);

  /// Number of slice-program variants built so far.
  int GetNumberOfSliceVariants() const { return static_cast<int>(this->Slice.size()); }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOShaderPrograms();
  ~vtkDOShaderPrograms() override;

private:
  vtkDOShaderPrograms(const vtkDOShaderPrograms&) = delete;
  void operator=(const vtkDOShaderPrograms&) = delete;

  vtkOpenGLQuadHelper* Bind(vtkOpenGLRenderWindow* context, std::unique_ptr<vtkOpenGLQuadHelper>& h,
    const char* vs, const std::string& fs);

  std::map<std::string, std::unique_ptr<vtkOpenGLQuadHelper>> Slice;
  std::unique_ptr<vtkOpenGLQuadHelper> Composite;
};

#endif
