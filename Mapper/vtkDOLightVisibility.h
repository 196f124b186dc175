/**
 * @class vtkDOLightVisibility
 * @brief The visibility volumes toward the shadowing lights: one R16F 3D
 * texture per light holding V_l, the mean transmittance toward the light
 * over its cone (docs/lights.md), and how a sweep along the volume's axes
 * fills them.
 *
 * A light's volume spans the frame's texture box. Its layers are
 * perpendicular to the texture axis closest to the direction toward the
 * light (in texels), filled one by one from the light's side: each texel's
 * straight lines, one per cone direction, step one layer toward the light
 * and read the previous layer there (Shaders/vtkDOLightFS.glsl). Every light
 * direction works the same, beside or behind the volume; the view does not
 * enter, so a light fixed in the scene keeps its volume while the camera
 * moves (the sweep re-fills a volume only when its key changes).
 *
 * Plan() is the geometry alone (no OpenGL); the rest owns the textures: the
 * volumes, two sets of line-state targets (ping-pong, shared by the lights),
 * and the framebuffer that writes one layer with them.
 */

#ifndef vtkDOLightVisibility_h
#define vtkDOLightVisibility_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOLimits.h"                    // for the most shadowing lights
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOLightVisibility : public vtkObject
{
public:
  static vtkDOLightVisibility* New();
  vtkTypeMacro(vtkDOLightVisibility, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using Vec3 = std::array<double, 3>;

  /// How one light's volume is laid out and swept.
  struct Layout
  {
    int Axis = 2;                      ///< frame texture axis the layers are perpendicular to
    std::array<int, 2> Across{ 0, 1 }; ///< the texture axes of a layer's x and y
    std::array<int, 3> Dimensions{ 2, 2, 2 }; ///< the 3D texture's: across x, across y, layers
    bool LightOnPlusSide = true;              ///< the sweep starts at the last layer
    std::vector<float> Offsets; ///< per direction, layer texture units toward the light (x, y)
    std::vector<float> Lengths; ///< per direction, world length between two layers
    Vec3 SlabMiddle{ 0, 0, 0 }; ///< texture offset from a texel to its slab's middle
    /// Frame texture coordinates -> the 3D texture's, column-major 4x4.
    std::array<double, 16> FrameToLight{};
    /// Texel (0, 0) of layer `layer` and the steps of one layer's width and
    /// height, in frame texture coordinates (the slice vertex shader's patch:
    /// the quad's corners, half a texel outside the texel centres).
    void LayerPatch(int layer, Vec3& origin, Vec3& u, Vec3& v) const;
    Vec3 BoxMin{ 0, 0, 0 };
    Vec3 TexelSize{ 1, 1, 1 }; ///< texture distance between texel centres per frame axis
  };

  /**
   * The layout of a light's volume with `grid` texels along the frame
   * texture axes over the box [boxMin, boxMax] (texel centres on its faces),
   * for the direction toward the light `toLight` and the cone's directions
   * `cone` (frame texture units per world unit; the cone's around toLight).
   */
  static Layout Plan(const Vec3& boxMin, const Vec3& boxMax, const std::array<int, 3>& grid,
    const Vec3& toLight, const std::vector<Vec3>& cone);

  /**
   * Texels along the frame texture axes for a box of `voxels` voxel
   * intervals (frame volume's) per axis, one texel per `sampleDistance`
   * voxels, within vtkDOLimits' light-volume bounds.
   */
  static std::array<int, 3> GridFor(const Vec3& voxels, double sampleDistance);

  /**
   * Use `context`, with the line states of `directions` directions; the
   * volumes and states themselves are (re)allocated by PrepareSlot. A key
   * (Holds) covers the grid, so nothing here needs to know it.
   */
  bool Allocate(vtkOpenGLRenderWindow* context, int directions);

  /// Prepare light `slot`'s volume for `layout` (its 3D texture's axes).
  bool PrepareSlot(int slot, const Layout& layout);

  /// Line-state set k (0, 1) to no occlusion.
  void ClearStates(int k);

  /// Bind state set k and layer `layer` (its index along the layers' axis)
  /// of light `slot`'s volume for drawing; the viewport is the caller's.
  void BindLayerTarget(int k, int slot, int layer);

  vtkTextureObject* GetState(int k, int target) { return this->States[k][target]; }
  vtkTextureObject* GetVolume(int slot) { return this->Volumes[slot]; }
  int GetNumberOfStateTargets() const { return this->StateTargets; }

  /**
   * Whether light `slot`'s volume was filled for `key` (everything it
   * depends on, as numbers); Remember stores the key after a fill, Forget
   * drops it (a fill that failed).
   */
  bool Holds(int slot, const std::vector<double>& key) const;
  void Remember(int slot, const std::vector<double>& key);
  void Forget(int slot);

  /// Layers filled since this object was made (a statistic for the tests).
  vtkGetMacro(LayersDrawn, long long);
  void AddLayersDrawn(int n) { this->LayersDrawn += n; }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOLightVisibility();
  ~vtkDOLightVisibility() override;

private:
  vtkDOLightVisibility(const vtkDOLightVisibility&) = delete;
  void operator=(const vtkDOLightVisibility&) = delete;

  static constexpr int Most = vtkDOLimits::MaximumNumberOfShadowingLights;
  static constexpr int MostTargets = vtkDOLimits::MaximumNumberOfLineTargets;

  vtkOpenGLRenderWindow* Context = nullptr;
  vtkNew<vtkTextureObject> Volumes[Most];
  std::array<int, 3> VolumeDimensions[Most] = {};
  std::vector<double> Keys[Most];
  vtkNew<vtkTextureObject> States[2][MostTargets];
  std::array<int, 2> StateSize{ 0, 0 };
  // Made again when the number of state targets changes, so that no
  // attachment of the last layout stays behind.
  vtkSmartPointer<vtkOpenGLFramebufferObject> Target;
  int StateTargets = 0;
  long long LayersDrawn = 0;
};

#endif
