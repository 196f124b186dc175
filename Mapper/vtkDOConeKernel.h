/**
 * @class vtkDOConeKernel
 * @brief Tap positions of the cone kernel that blurs the occlusion buffer.
 *
 * The taps cover the unit disk with equal area per tap (a Vogel sunflower
 * spiral), so their plain average approximates the mean over the cone's solid
 * angle for the cone half-angles the mapper allows. The mapper scales the unit
 * disk by the cone's radius projected to screen space at each slice.
 */

#ifndef vtkDOConeKernel_h
#define vtkDOConeKernel_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkObject.h"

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
};

#endif
