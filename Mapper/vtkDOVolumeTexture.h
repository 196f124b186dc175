/**
 * @class vtkDOVolumeTexture
 * @brief The input scalars as 32-bit float 3D textures of 1 to 4 channels:
 * one, or a grid of bricks when the volume is too large for one.
 *
 * Every VTK scalar type is converted on upload to float, each component
 * normalised over its own finite range, (v - min) / (max - min), computed in
 * double (direct colour components, of dependent 4-component input, over their
 * type's range instead: 0..255 for unsigned char, [0, 1] for floats): float
 * keeps its full precision over any range (a 1e9 offset, the whole range of
 * double or long long) and the transfer-function tables, built over the same
 * range, are indexed by the normalised value directly. A volume longer than the context's GL_MAX_3D_TEXTURE_SIZE along an
 * axis, or larger than the brick memory limit, is split into at most
 * MaximumNumberOfBricks bricks along a grid. Neighbouring bricks share their
 * boundary plane of voxels, so every interpolation cell (and every gradient
 * tap, which picks its brick per sample) lies inside one brick: no seams. The
 * upload happens only when the scalars (or the image) changed since the last
 * one, or after ReleaseGraphicsResources. Each brick is filled in slabs of
 * z-slices of about UploadChunkBytes (glTexSubImage3D): only one slab of
 * floats is held at a time, and the upload reports progress between slabs.
 */

#ifndef vtkDOVolumeTexture_h
#define vtkDOVolumeTexture_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOLimits.h"                    // for MaximumNumberOfBricks
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkDOUploadProgress;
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

  /// Most bricks one volume is split into (each takes a texture unit).
  static constexpr int MaximumNumberOfBricks = vtkDOLimits::MaximumNumberOfBricks;

  /**
   * Floats converted and sent to OpenGL at a time: a slab of whole z-slices
   * of a brick this large (at least one slice). Small enough that a 128^3
   * volume takes several slabs (progress), large enough that the calls cost
   * nothing next to the copy.
   */
  static constexpr double UploadChunkBytes = 1024.0 * 1024.0;

  /// How a volume is split: bricks per axis and voxel intervals per brick.
  struct BrickGrid
  {
    std::array<int, 3> Counts = { { 1, 1, 1 } };
    std::array<int, 3> Step = { { 1, 1, 1 } };
    int GetNumberOfBricks() const { return this->Counts[0] * this->Counts[1] * this->Counts[2]; }
  };

  /**
   * The fewest bricks for `dims` with no side over `maxSide` voxels and no
   * brick over `maxBytes` of floats. False when that needs more than
   * MaximumNumberOfBricks.
   */
  static bool ComputeBrickGrid(const int dims[3], int maxSide, double maxBytes, BrickGrid& grid);

  /**
   * Uploads `scalars` (all components, at most 4) of `image` if they changed
   * or the brick limit did, and sets the filtering (linear or nearest).
   * `directColor`: components 0 to 2 are RGB given directly. Returns false,
   * with the reason in `error` (for the mapper to report), when the volume
   * cannot be held in this context's textures. An upload advances
   * `progress` (when given) by RangeCost and TextureCost per voxel and
   * component.
   */
  bool Update(vtkOpenGLRenderWindow* context, vtkImageData* image, vtkDataArray* scalars,
    bool linearInterpolation, double brickMemoryLimitBytes, bool directColor, std::string& error,
    vtkDOUploadProgress* progress = nullptr);

  /// Whether Update with these arguments uploads (the data or the limits changed).
  bool NeedsUpload(vtkImageData* image, vtkDataArray* scalars, double brickMemoryLimitBytes,
    bool directColor) const;

  int GetNumberOfBricks() const { return static_cast<int>(this->Bricks.size()); }
  vtkTextureObject* GetTexture(int brick = 0);
  const BrickGrid& GetBrickGrid() const { return this->Grid; }

  /**
   * Volume texture coordinates p map to brick `brick`'s coordinates as
   * p * scale + shift.
   */
  void GetBrickTransform(int brick, float scale[3], float shift[3]) const;

  /// Dimensions of the uploaded volume.
  const int* GetDimensions() const { return this->UploadedDimensions; }

  /// Range of component c of the uploaded scalars; normalised 0 and 1 map to
  /// it (a constant component normalises over [min, min + 1]).
  const double* GetScalarRange(int c = 0) const { return this->ScalarRanges[c].data(); }

  /// Components of the uploaded scalars (channels of the textures).
  int GetNumberOfComponents() const { return this->NumberOfComponents; }

  /// Number of uploads so far (for tests of the caching).
  vtkGetMacro(UploadCount, int);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOVolumeTexture() = default;
  ~vtkDOVolumeTexture() override;

private:
  vtkDOVolumeTexture(const vtkDOVolumeTexture&) = delete;
  void operator=(const vtkDOVolumeTexture&) = delete;

  struct Brick
  {
    vtkSmartPointer<vtkTextureObject> Texture;
    std::array<int, 3> Offset;
    std::array<int, 3> Size;
  };
  bool Upload(vtkOpenGLRenderWindow* context, vtkDataArray* scalars, const int dims[3], bool linear,
    double brickMemoryLimitBytes, bool directColor, std::string& error,
    vtkDOUploadProgress* progress);

  std::vector<Brick> Bricks;
  BrickGrid Grid;
  double BrickMemoryLimit = 0.0;
  vtkTimeStamp UploadTime;
  vtkDataArray* UploadedArray = nullptr; // identity only, never dereferenced
  int UploadedDimensions[3] = { 0, 0, 0 };
  std::array<std::array<double, 2>, 4> ScalarRanges = { { { 0.0, 1.0 }, { 0.0, 1.0 }, { 0.0, 1.0 },
    { 0.0, 1.0 } } };
  int NumberOfComponents = 1;
  bool DirectColor = false;
  int UploadCount = 0;
};

#endif
