/**
 * @class vtkDOSliceGeometry
 * @brief Where the view-aligned slices of one frame lie, and the transforms
 * between eye, world and texture space the slice shader needs.
 *
 * Slices are planes of constant eye-space depth, spaced SampleDistance apart,
 * from the front of the volume box (or the near plane, when the camera is inside
 * the box) to its back (or the far plane). Each slice covers ScreenRect, the
 * pixel rectangle the box projects to. On a plane of constant depth, eye and
 * texture coordinates are affine in the pixel position, so three corners of the
 * rectangle describe a whole slice.
 *
 * Texture space is the volume texture's [0, 1]^3, with voxel i of n at
 * (i + 1/2) / n. Pure CPU math, usable without an OpenGL context.
 */

#ifndef vtkDOSliceGeometry_h
#define vtkDOSliceGeometry_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkObject.h"

#include <glm/glm.hpp> // for glm::dvec3, glm::dmat4

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkCamera;
class vtkImageData;
class vtkMatrix4x4;
class vtkPlaneCollection;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOSliceGeometry : public vtkObject
{
public:
  static vtkDOSliceGeometry* New();
  vtkTypeMacro(vtkDOSliceGeometry, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using Vec3 = glm::dvec3;
  using Vec4 = glm::dvec4;

  /// Affine map from the slice rectangle's (u, v) in [0, 1]^2 to a 3D space.
  struct AffinePatch
  {
    Vec3 Origin;
    Vec3 U;
    Vec3 V;
  };

  /**
   * Recompute everything for one frame. `volumeMatrix` maps the image's
   * physical coordinates to world coordinates (vtkVolume::GetMatrix()),
   * `aspect` is the renderer's tiled aspect ratio and `viewportSize` its size in
   * pixels. `contentBox` (texture coordinates, min xyz then max xyz), when
   * given, is where anything visible lies: slices and the screen rectangle then
   * cover only its part of the volume box. The first slab starts at a whole
   * multiple of `sliceAlignment` slab widths from the eye, so slices grouped
   * that many at a time (occlusion updates) group alike however the range is
   * cut. Returns false when nothing of the volume is in view.
   */
  bool Update(vtkImageData* image, vtkMatrix4x4* volumeMatrix, vtkCamera* camera, double aspect,
    const int viewportSize[2], double sampleDistance, int maximumNumberOfSlices,
    int rectAlignment = 1, const double* contentBox = nullptr, int sliceAlignment = 1);

  /**
   * What else cuts the slices down at the next Update (tight slicing): the
   * clipping planes (world space, nullptr for none) and the cropping regions
   * (planes in data coordinates and VTK's 27-region flags; planes nullptr for
   * no cropping). The slices' depth range and the screen rectangle then cover
   * only the volume box cut by the planes and the visible regions' bounds.
   */
  void SetCuts(vtkPlaneCollection* clippingPlanes, const double* croppingPlanes, int croppingFlags);

  /**
   * The box the slices must cover at the next Update, in the image's texture
   * coordinates (min x, y, z, max x, y, z), instead of its own voxel box:
   * for several volumes sampled together, the box around all of them.
   */
  void SetFrameBox(const double box[6]);

  /**
   * Texture coordinates of `image` (voxel i of n at (i + 1/2) / n) to world
   * coordinates, through `volumeMatrix` (nullptr: physical coordinates).
   */
  static glm::dmat4 TextureToWorld(vtkImageData* image, vtkMatrix4x4* volumeMatrix);

  /**
   * Pixel rectangle (x, y, width, height) covered by the slices, in viewport
   * pixels; its left and bottom edges are multiples of the rectAlignment given
   * to Update, so a coarser buffer of that factor lines up with it.
   */
  const std::array<int, 4>& GetScreenRect() const { return this->ScreenRect; }

  /// The camera's near plane, as an eye depth; slabs start in front of it.
  double GetNearDepth() const { return this->NearDepth; }

  /// Number of slices and the distance between two of them (eye depth).
  int GetNumberOfSlices() const { return this->NumberOfSlices; }
  double GetSliceSpacing() const { return this->SliceSpacing; }

  /// Eye-space distance (positive, along the view axis) of slice i's centre plane.
  double GetSliceDepth(int i) const { return this->FirstDepth + (i + 0.5) * this->SliceSpacing; }

  /**
   * Eye and texture positions across slice i, over a pixel rectangle
   * (x0, y0, x1, y1) in viewport pixels; by default the screen rectangle.
   */
  AffinePatch GetEyePatch(int i, const std::array<double, 4>& pixels) const;
  AffinePatch GetTexturePatch(int i, const std::array<double, 4>& pixels) const;
  AffinePatch GetEyePatch(int i) const { return this->GetEyePatch(i, this->RectPixels()); }
  AffinePatch GetTexturePatch(int i) const { return this->GetTexturePatch(i, this->RectPixels()); }

  /// The screen rectangle as (x0, y0, x1, y1).
  std::array<double, 4> RectPixels() const
  {
    return { double(this->ScreenRect[0]), double(this->ScreenRect[1]),
      double(this->ScreenRect[0] + this->ScreenRect[2]),
      double(this->ScreenRect[1] + this->ScreenRect[3]) };
  }

  /// Linear part of the eye-to-texture transform (steps along a ray).
  glm::dmat3 GetEyeToTextureLinear() const { return glm::dmat3(this->EyeToTexture); }
  /// World -> frame texture coordinates, linear part.
  glm::dmat3 GetWorldToTextureLinear() const { return glm::dmat3(this->WorldToTexture); }

  /// Screen length, in pixels, of a world length L lying in slice plane at eye depth d.
  double PixelsPerWorldUnit(double depth) const;

  /**
   * For each slice, whether some box (frame texture coordinates) reaches
   * its slab: 1 where one does, 0 where the slab is empty everywhere.
   */
  std::vector<unsigned char> SlicesReached(const std::vector<std::array<double, 6>>& boxes) const;

  /// Maps a gradient in index units (scalar per voxel) to eye space.
  const glm::dmat3& GetIndexGradientToEye() const { return this->GradientToEye; }

  /// Maps a gradient in index units to world units (scalar per world unit).
  const glm::dmat3& GetIndexGradientToWorld() const { return this->GradientToWorld; }

  /// Texture coordinates of voxel 0 and voxel n-1: the volume box (or the frame box).
  const Vec3& GetTextureBoxMin() const { return this->BoxMin; }
  const Vec3& GetTextureBoxMax() const { return this->BoxMax; }

  /**
   * World-space planes (kept where n . (x - o) >= 0, as in VTK) expressed in
   * texture space as (a, b, c, d): kept where a s + b t + c r + d >= 0.
   */
  std::vector<Vec4> PlanesToTexture(vtkPlaneCollection* planes) const;

  /// Cropping region planes (xmin, xmax, ..., data coordinates) in texture space.
  std::array<double, 6> CroppingPlanesToTexture(const double planes[6]) const;

  /// Projection coefficients P22, P23, P32, P33 to turn window depth back into eye depth.
  const Vec4& GetDepthCoefficients() const { return this->DepthCoefficients; }

  bool GetParallelProjection() const { return this->Parallel; }

protected:
  vtkDOSliceGeometry() = default;
  ~vtkDOSliceGeometry() override = default;

private:
  vtkDOSliceGeometry(const vtkDOSliceGeometry&) = delete;
  void operator=(const vtkDOSliceGeometry&) = delete;

  Vec3 EyePointAt(double ndcX, double ndcY, double depth) const;
  // Corners of the box [lo, hi] (texture space) cut by the clipping planes;
  // empty when nothing is left.
  std::vector<Vec3> CutCorners(const Vec3& lo, const Vec3& hi) const;
  void ClampToCroppingRegions(Vec3& reachMin, Vec3& reachMax) const;

  vtkPlaneCollection* ClippingPlanes = nullptr; // for the next Update only
  std::array<double, 6> CroppingPlanes{};
  int CroppingFlags = 0;
  bool Cropping = false;
  std::array<double, 6> FrameBox{};
  bool UseFrameBox = false;

  glm::dmat4 EyeToTexture{ 1.0 };
  glm::dmat4 WorldToTexture{ 1.0 };
  glm::dmat4 Projection{ 1.0 };
  glm::dmat3 GradientToEye{ 1.0 };
  glm::dmat3 GradientToWorld{ 1.0 };
  glm::dmat4 PhysicalToTexture{ 1.0 };
  std::array<int, 4> ScreenRect{};
  std::array<int, 2> ViewportSize{};
  Vec3 BoxMin{};
  Vec3 BoxMax{};
  Vec4 DepthCoefficients{};
  double FirstDepth = 0.0;
  double NearDepth = 0.0;
  double SliceSpacing = 1.0;
  int NumberOfSlices = 0;
  bool Parallel = false;
};

#endif
