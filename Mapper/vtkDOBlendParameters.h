/**
 * @file vtkDOBlendParameters.h
 * @brief What a blend mode other than composite needs in the eye pass: the
 * isosurface values, the average's range and the components' weights and
 * unit distances, normalised as the volume texture stores its scalars.
 *
 * vtkOpenGLGPUVolumeRayCastMapper's definitions are followed (one volume):
 * maximum and minimum intensity take the transfer functions at the extreme
 * sample; average is the mean of opacity * scalar over the samples inside
 * AverageIPScalarRange; additive the sum of opacity * scalar over the ray,
 * per ScalarOpacityUnitDistance; isosurfaces composite the colour and
 * opacity of each value the ray crosses; slice samples the volume where the
 * ray meets vtkVolumeProperty's SliceFunction plane. Scalars are those normalised over
 * each component's finite range, as VTK's are.
 */

#ifndef vtkDOBlendParameters_h
#define vtkDOBlendParameters_h

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkPlaneCollection;
class vtkShaderProgram;
class vtkVolumeProperty;

class vtkDOBlendParameters
{
public:
  /**
   * For `blend` (vtkVolumeMapper's mode), the property of a volume of
   * `components` components whose texture holds component c normalised over
   * ranges[c], and the mapper's AverageIPScalarRange (data units). False,
   * with `error` set, when the mode cannot render this input.
   */
  bool Update(int blend, vtkVolumeProperty* property, int components,
    const std::array<const double*, 4>& ranges, const double averageRange[2], std::string& error);

  int GetBlend() const { return this->Blend; }

  /// Isosurface values, normalised and ascending (isosurface blend).
  const std::vector<float>& GetIsoValues() const { return this->IsoValues; }

  /// The slice blend mode's plane (world coordinates), else null.
  vtkPlaneCollection* GetSlicePlane() const;

  /// Sets the pass's uniforms of the mode (none for composite; the slice
  /// plane is the caller's, in texture coordinates).
  void SetUniforms(vtkShaderProgram* program) const;

private:
  int Blend = 0;
  std::vector<float> IsoValues;
  int IsoComponent = 0;
  std::array<float, 4> ComponentWeights = { { 1.0f, 1.0f, 1.0f, 1.0f } };
  std::array<float, 4> AverageLow = { { 0.0f, 0.0f, 0.0f, 0.0f } };
  std::array<float, 4> AverageHigh = { { 1.0f, 1.0f, 1.0f, 1.0f } };
  std::array<float, 4> AdditiveScale = { { 1.0f, 1.0f, 1.0f, 1.0f } };
  vtkSmartPointer<vtkPlaneCollection> SlicePlane;
};

#endif
// VTK-HeaderTest-Exclude: vtkDOBlendParameters.h
