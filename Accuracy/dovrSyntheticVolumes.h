/**
 * @file dovrSyntheticVolumes.h
 * @brief Volumes made in code, shared by the tests, the reference tool and the
 * benchmark: a soft ball, a plate in front of a backdrop, Marschner-Lobb.
 */

#ifndef dovrSyntheticVolumes_h
#define dovrSyntheticVolumes_h

#include "vtkImageData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

namespace dovr
{
/**
 * A ball of radius 0.35 in an n^3 volume on [-0.5, 0.5]^3: value
 * 1 / (1 + exp(60 (r - 0.35))) times `scale`, rounded to hundredths, stored as
 * `vtkType`.
 */
vtkSmartPointer<vtkImageData> MakeBall(int n, int vtkType = VTK_FLOAT, double scale = 1.0);

/**
 * A glowing backdrop (value 0.5, z near -0.3) and a square plate (value
 * `plate`, |x|, |y| < halfWidth, z near 0.3) in an n^3 volume on [-0.5, 0.5]^3.
 */
vtkSmartPointer<vtkImageData> MakePlateAndBackdrop(int n, double halfWidth, float plate);

/// The Marschner-Lobb signal on [-1, 1]^3 (f_M = 6, alpha = 0.25), n^3 samples.
vtkSmartPointer<vtkImageData> MakeMarschnerLobb(int n);
}

#endif
