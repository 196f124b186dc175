/**
 * @class vtkDOShaderPrograms
 * @brief The mapper's compiled GLSL programs: the occlusion pass and the eye
 * pass, one variant per feature set (vtkDOShaderSource), and the composite.
 *
 * The pass programs are owned here, not by the render window's shader cache,
 * so that they can be bounded: at most vtkDOLimits::ProgramCacheSize pass
 * programs stay compiled, and the least recently used one is deleted when
 * another is needed. An application that keeps switching options then
 * recompiles now and then instead of piling up programs (each a visible
 * hitch on real drivers, and driver memory). Each program draws the render
 * window's screen quad through a vertex array of its own.
 */

#ifndef vtkDOShaderPrograms_h
#define vtkDOShaderPrograms_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOShaderSource.h"              // for the feature sets
#include "vtkObject.h"

#include <list>   // for std::list
#include <map>    // for std::map
#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOShaderPrograms : public vtkObject
{
public:
  static vtkDOShaderPrograms* New();
  vtkTypeMacro(vtkDOShaderPrograms, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using VolumeFeatures = vtkDOShaderSource::VolumeFeatures;
  using SliceFeatures = vtkDOShaderSource::SliceFeatures;

  /// A compiled program with the vertex array that draws its screen quad.
  class Quad;

  /**
   * The occlusion-pass or eye-pass program for `features`, compiled on first
   * use (or again after it was dropped) and bound, ready for uniforms.
   * nullptr, with an error, if it does not compile.
   */
  Quad* BindOcclusionProgram(vtkOpenGLRenderWindow* context, const SliceFeatures& f);
  Quad* BindEyeProgram(vtkOpenGLRenderWindow* context, const SliceFeatures& f);
  /// The light visibility volume's layer program (vtkDOShaderSource::LightRequest).
  Quad* BindLightProgram(vtkOpenGLRenderWindow* context, const SliceFeatures& f, int directions);

  /// The composite program, bound.
  Quad* BindCompositeProgram(vtkOpenGLRenderWindow* context);

  /// Binds a program got from one of the Bind* calls again.
  static void Use(vtkOpenGLRenderWindow* context, Quad* quad);

  /// The program of a quad, for its uniforms.
  static vtkShaderProgram* GetProgram(Quad* quad);

  /// Draws the quad (a triangle strip over the viewport) with its program.
  static void Draw(Quad* quad);

  ///@{
  /**
   * Most pass programs kept compiled; default vtkDOLimits::ProgramCacheSize.
   * Range [3, 1024]: one frame holds at most three at once (occlusion, eye
   * and open-ray test; the lights' layer program is done with before them).
   */
  vtkSetClampMacro(CacheSize, int, 3, 1024);
  vtkGetMacro(CacheSize, int);
  ///@}

  /// Pass programs compiled now.
  int GetNumberOfPrograms() const { return static_cast<int>(this->Passes.size()); }

  /// Pass programs compiled so far (each compile, re-compiles included).
  vtkGetMacro(NumberOfCompiles, int);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOShaderPrograms();
  ~vtkDOShaderPrograms() override;

private:
  vtkDOShaderPrograms(const vtkDOShaderPrograms&) = delete;
  void operator=(const vtkDOShaderPrograms&) = delete;

  Quad* BindPass(vtkOpenGLRenderWindow* context, const vtkDOShaderSource::Request& request);
  std::unique_ptr<Quad> Compile(
    vtkOpenGLRenderWindow* context, const vtkDOShaderSource::Program& source);

  // Most recently used first; the map finds a program by its request's key.
  using Entry = std::pair<std::string, std::unique_ptr<Quad>>;
  std::list<Entry> Passes;
  std::map<std::string, std::list<Entry>::iterator> Index;
  std::unique_ptr<Quad> Composite;
  int CacheSize;
  int NumberOfCompiles = 0;
};

#endif
