/**
 * @class vtkDOExtinctionVolume
 * @brief The volume's optical depth per ScalarOpacityUnitDistance, averaged
 * over blocks of 2^3 voxels, for the coarse occlusion passes.
 *
 * An occlusion buffer texel covers several image pixels. Point-sampling the
 * opacity along its centre ray aliases thin layers (a CT's one-voxel skin)
 * into stripes; the mean extinction over the texel's footprint is the right
 * prefilter for the transmittance it carries. Rebuilt only when the scalars or
 * the opacity table change. Gradient opacity cannot be prefiltered this way,
 * so the mapper point-samples when it is on.
 */

#ifndef vtkDOExtinctionVolume_h
#define vtkDOExtinctionVolume_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

#include <vector> // for std::vector

class vtkDataArray;
class vtkDOUploadProgress;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOExtinctionVolume : public vtkObject
{
public:
  static vtkDOExtinctionVolume* New();
  vtkTypeMacro(vtkDOExtinctionVolume, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Voxels per block edge.
  static constexpr int Factor = 2;

  /**
   * Rebuild if `scalars` (times) or `opacity` (entries over tableRange, time)
   * changed since the last build; a rebuild advances `progress` (when given)
   * by ExtinctionCost per voxel.
   */
  bool Update(vtkOpenGLRenderWindow* context, vtkDataArray* scalars, const int dims[3],
    vtkMTimeType scalarsTime, const std::vector<float>& opacity, const double tableRange[2],
    vtkMTimeType opacityTime, vtkDOUploadProgress* progress = nullptr);

  vtkTextureObject* GetTexture() { return this->Texture; }

  /// Volume texture coordinates times this give this texture's coordinates.
  void GetTextureScale(float scale[3]) const;

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOExtinctionVolume() = default;
  ~vtkDOExtinctionVolume() override;

private:
  vtkDOExtinctionVolume(const vtkDOExtinctionVolume&) = delete;
  void operator=(const vtkDOExtinctionVolume&) = delete;

  vtkNew<vtkTextureObject> Texture;
  int Dimensions[3] = { 0, 0, 0 };
  int Blocks[3] = { 0, 0, 0 };
  vtkMTimeType ScalarsTime = 0;
  vtkMTimeType OpacityTime = 0;
};

#endif
