/**
 * @class vtkDOVolumeTexture
 * @brief The input scalars as a single-channel 32-bit float 3D texture.
 *
 * Every VTK scalar type is converted to float on upload, so the shader sees the
 * original scalar values and the transfer-function tables are indexed in data
 * units. The upload happens only when the scalars (or the image) changed since
 * the last one, or after ReleaseGraphicsResources.
 */

#ifndef vtkDOVolumeTexture_h
#define vtkDOVolumeTexture_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOVolumeTexture : public vtkObject
{
public:
  static vtkDOVolumeTexture* New();
  vtkTypeMacro(vtkDOVolumeTexture, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Uploads `scalars` (component 0) of `image` if they changed, and sets the
   * filtering (linear or nearest). Returns false, with an error, when the
   * volume cannot be held in a 3D texture of this context.
   */
  bool Update(vtkOpenGLRenderWindow* context, vtkImageData* image, vtkDataArray* scalars,
    bool linearInterpolation);

  vtkTextureObject* GetTexture() { return this->Texture; }

  /// Dimensions of the uploaded volume.
  const int* GetDimensions() const { return this->UploadedDimensions; }

  /// Range of the uploaded scalars.
  const double* GetScalarRange() const { return this->ScalarRange; }

  /// Number of uploads so far (for tests of the caching).
  vtkGetMacro(UploadCount, int);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOVolumeTexture() = default;
  ~vtkDOVolumeTexture() override;

private:
  vtkDOVolumeTexture(const vtkDOVolumeTexture&) = delete;
  void operator=(const vtkDOVolumeTexture&) = delete;

  vtkNew<vtkTextureObject> Texture;
  vtkTimeStamp UploadTime;
  vtkDataArray* UploadedArray = nullptr; // identity only, never dereferenced
  int UploadedDimensions[3] = { 0, 0, 0 };
  double ScalarRange[2] = { 0.0, 1.0 };
  int UploadCount = 0;
};

#endif
