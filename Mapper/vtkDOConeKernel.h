/**
 * @class vtkDOConeKernel
 * @brief The cone's discretisation: tap positions of the disk blur, and the
 * directions of the straight-line occlusion.
 *
 * Disk blur: the taps cover the unit disk with equal area per tap (a Vogel
 * sunflower spiral); the mapper scales the disk by the cone's radius projected
 * to screen space at each update.
 *
 * Straight lines: directions of equal solid angle on the cone's spherical cap,
 * cos(alpha_k) = 1 - (1 - cos(theta)) (k + 1/2) / K, phi_k = k times the golden
 * angle. Each has a lateral offset tan(alpha_k) (cos phi_k, sin phi_k) per unit
 * of depth and a secant 1 / cos(alpha_k), the path length per unit of depth.
 */

#ifndef vtkDOConeKernel_h
#define vtkDOConeKernel_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkObject.h"

#include <array>  // for std::array
#include <vector> // for std::vector

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOConeKernel : public vtkObject
{
public:
  static vtkDOConeKernel* New();
  vtkTypeMacro(vtkDOConeKernel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Number of taps. Range [1, 64]; default 8.
   */
  vtkSetClampMacro(NumberOfTaps, int, 1, 64);
  vtkGetMacro(NumberOfTaps, int);

  /**
   * Tap offsets on the unit disk, interleaved x, y (2 * NumberOfTaps floats).
   */
  const std::vector<float>& GetTaps();

  /// Set the straight-line directions: `count` of them in a cone of half-angle theta (radians).
  void SetNumberOfDirections(int count, double theta);

  /// Lateral offsets per unit depth, interleaved x, y (2 per direction).
  const std::vector<float>& GetDirectionOffsets() const { return this->Offsets; }

  /// Path length per unit depth of each direction.
  const std::vector<float>& GetDirectionSecants() const { return this->Secants; }

  /**
   * The straight-line directions (SetNumberOfDirections) as unit vectors in
   * a cone around the unit vector `axis` instead of +z (a light's cone).
   */
  std::vector<std::array<double, 3>> GetDirectionsAround(const std::array<double, 3>& axis) const;

  /**
   * Mean of 1 / cos(alpha) over the cone of half-angle theta (radians), by solid
   * angle: a ray at angle alpha crosses a slab of thickness ds over ds / cos(alpha),
   * so this scales the optical depth an occlusion update removes.
   */
  static double MeanSecant(double theta);

  /**
   * Radius of the cone's disk, in world units, at a distance ds from its apex.
   */
  static double DiskRadius(double theta, double ds);

protected:
  vtkDOConeKernel() = default;
  ~vtkDOConeKernel() override = default;

private:
  vtkDOConeKernel(const vtkDOConeKernel&) = delete;
  void operator=(const vtkDOConeKernel&) = delete;

  int NumberOfTaps = 8;
  int TapsBuiltFor = 0;
  std::vector<float> Taps;
  std::vector<float> Offsets;
  std::vector<float> Secants;
};

#endif
