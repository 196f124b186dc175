/**
 * @file vtkDORenderToImage.h
 * @brief The pictures of RenderToImage (vtkDirectionalOcclusionVolumeMapper),
 * made on the CPU from what the sweep read back, as
 * vtkOpenGLGPUVolumeRayCastMapper makes its own: an 8-bit RGBA colour image,
 * the volume over a transparent white background, and a one-component depth
 * image of window depths in [0, 1].
 */

#ifndef vtkDORenderToImage_h
#define vtkDORenderToImage_h

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkImageData;
class vtkMatrix4x4;
class vtkPlaneCollection;

namespace vtkDORenderToImage
{
/// A volume's box: data bounds and the data-to-world matrix (vtkVolume::GetMatrix()).
struct Box
{
  std::array<double, 6> Bounds;
  vtkMatrix4x4* DataToWorld = nullptr;
};

/// "No depth": what the eye pass's first-hit target holds where no sample had opacity.
constexpr float NoDepth = 2.0f;

/**
 * Per pixel of a width x height viewport, rows bottom to top: the window
 * depth of the first sample the pixel's ray takes in a box, one
 * `sampleStep` (world units) behind where it enters the nearest box past
 * the near plane on the kept side of every clipping plane, or NoDepth
 * where the ray misses or the entry is behind the scene's depth
 * (`sceneDepth`, one per pixel). `worldToNdc` is the camera's composite
 * projection matrix.
 */
std::vector<float> EntryDepths(vtkMatrix4x4* worldToNdc, int width, int height,
  const std::vector<Box>& boxes, vtkPlaneCollection* clippingPlanes, double sampleStep,
  const std::vector<float>& sceneDepth);

/**
 * `image` becomes width x height x 1 of 4 unsigned chars: the premultiplied
 * float RGBA `rgba` over (1, 1, 1, 0), i.e. C + (1 - A) and A, rounded.
 */
void MakeColorImage(const std::vector<float>& rgba, int width, int height, vtkImageData* image);

/**
 * `image` becomes width x height x 1 of one `scalarType` component (VTK_FLOAT,
 * or VTK_UNSIGNED_CHAR / VTK_UNSIGNED_SHORT scaled to their range): the
 * first hit where there is one, else the entry depth when `entries` is not
 * empty and has one, else 1.
 */
void MakeDepthImage(const std::vector<float>& hits, const std::vector<float>& entries, int width,
  int height, int scalarType, vtkImageData* image);
}

#endif
