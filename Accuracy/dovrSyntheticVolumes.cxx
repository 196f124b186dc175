#include "dovrSyntheticVolumes.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"

#include <cmath>

namespace dovr
{
namespace
{
vtkSmartPointer<vtkImageData> Allocate(int n, double lo, double hi, int vtkType)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  const double spacing = (hi - lo) / (n - 1);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(lo, lo, lo);
  image->AllocateScalars(vtkType, 1);
  return image;
}

// Calls f(x, y, z) at every voxel, x fastest, coordinates in [lo, hi].
template<typename F>
void Fill(vtkImageData* image, int n, double lo, double hi, F f)
{
  vtkDataArray* s = image->GetPointData()->GetScalars();
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i, ++id)
      {
        const double t = (hi - lo) / (n - 1);
        s->SetComponent(id, 0, f(lo + i * t, lo + j * t, lo + k * t));
      }
    }
  }
}
}

vtkSmartPointer<vtkImageData> MakeBall(int n, int vtkType, double scale)
{
  auto image = Allocate(n, -0.5, 0.5, vtkType);
  Fill(image, n, -0.5, 0.5,
    [scale](double x, double y, double z)
    {
      const double r = std::sqrt(x * x + y * y + z * z);
      const double v = 1.0 / (1.0 + std::exp((r - 0.35) * 60.0));
      return std::round(v * scale * 100.0) / 100.0;
    });
  return image;
}

vtkSmartPointer<vtkImageData> MakePlateAndBackdrop(int n, double halfWidth, float plate)
{
  auto image = Allocate(n, -0.5, 0.5, VTK_FLOAT);
  Fill(image, n, -0.5, 0.5,
    [halfWidth, plate](double x, double y, double z)
    {
      double v = std::abs(z + 0.3) < 0.05 ? 0.5 : 0.0;
      if (std::abs(z - 0.3) < 0.04 && std::abs(x) < halfWidth && std::abs(y) < halfWidth)
      {
        v = plate;
      }
      return v;
    });
  return image;
}

vtkSmartPointer<vtkImageData> MakeMarschnerLobb(int n)
{
  auto image = Allocate(n, -1.0, 1.0, VTK_FLOAT);
  Fill(image, n, -1.0, 1.0,
    [](double x, double y, double z)
    {
      const double fM = 6.0, alpha = 0.25;
      const double r = std::sqrt(x * x + y * y);
      const double rhoR = std::cos(2 * M_PI * fM * std::cos(M_PI * r / 2));
      return (1 - std::sin(M_PI * z / 2) + alpha * (1 + rhoR)) / (2 * (1 + alpha));
    });
  return image;
}
}
