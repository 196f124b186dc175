#include "vtkDOConeKernel.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDOConeKernel);

const std::vector<float>& vtkDOConeKernel::GetTaps()
{
  if (this->TapsBuiltFor != this->NumberOfTaps)
  {
    const int n = this->NumberOfTaps;
    const double goldenAngle = M_PI * (3.0 - std::sqrt(5.0));
    this->Taps.resize(2 * static_cast<size_t>(n));
    for (int k = 0; k < n; ++k)
    {
      // Equal-area rings: radius sqrt((k + 1/2) / n); one tap sits at the centre.
      const double r = n == 1 ? 0.0 : std::sqrt((k + 0.5) / n);
      const double phi = k * goldenAngle;
      this->Taps[2 * k] = static_cast<float>(r * std::cos(phi));
      this->Taps[2 * k + 1] = static_cast<float>(r * std::sin(phi));
    }
    this->TapsBuiltFor = n;
  }
  return this->Taps;
}

void vtkDOConeKernel::SetNumberOfDirections(int count, double theta)
{
  const double goldenAngle = M_PI * (3.0 - std::sqrt(5.0));
  const double oneMinusCos = 1.0 - std::cos(theta);
  this->Offsets.resize(2 * static_cast<size_t>(count));
  this->Secants.resize(count);
  for (int k = 0; k < count; ++k)
  {
    const double cosAlpha = 1.0 - oneMinusCos * (k + 0.5) / count;
    const double tanAlpha = std::sqrt(std::max(0.0, 1.0 - cosAlpha * cosAlpha)) / cosAlpha;
    const double phi = k * goldenAngle;
    this->Offsets[2 * k] = static_cast<float>(tanAlpha * std::cos(phi));
    this->Offsets[2 * k + 1] = static_cast<float>(tanAlpha * std::sin(phi));
    this->Secants[k] = static_cast<float>(1.0 / cosAlpha);
  }
}

std::vector<std::array<double, 3>> vtkDOConeKernel::GetDirectionsAround(
  const std::array<double, 3>& axis) const
{
  // An orthonormal basis (u, v, axis); each direction is
  // (tan(alpha) (cos(phi) u + sin(phi) v) + axis) cos(alpha).
  const std::array<double, 3> helper =
    std::abs(axis[2]) < 0.9 ? std::array<double, 3>{ 0, 0, 1 } : std::array<double, 3>{ 1, 0, 0 };
  std::array<double, 3> u = { helper[1] * axis[2] - helper[2] * axis[1],
    helper[2] * axis[0] - helper[0] * axis[2], helper[0] * axis[1] - helper[1] * axis[0] };
  const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u)
  {
    c /= n;
  }
  const std::array<double, 3> v = { axis[1] * u[2] - axis[2] * u[1],
    axis[2] * u[0] - axis[0] * u[2], axis[0] * u[1] - axis[1] * u[0] };
  std::vector<std::array<double, 3>> directions(this->Secants.size());
  for (size_t k = 0; k < directions.size(); ++k)
  {
    const double x = this->Offsets[2 * k], y = this->Offsets[2 * k + 1];
    for (int c = 0; c < 3; ++c)
    {
      directions[k][c] = (x * u[c] + y * v[c] + axis[c]) / this->Secants[k];
    }
  }
  return directions;
}

double vtkDOConeKernel::MeanSecant(double theta)
{
  // (1 / (1 - cos t)) * integral_0^t sec(a) sin(a) da = -ln(cos t) / (1 - cos t)
  const double c = std::cos(theta);
  if (theta < 1e-4)
  {
    return 1.0 + 0.25 * theta * theta; // series, avoids 0/0
  }
  return -std::log(c) / (1.0 - c);
}

double vtkDOConeKernel::DiskRadius(double theta, double ds)
{
  return ds * std::tan(theta);
}

void vtkDOConeKernel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTaps: " << this->NumberOfTaps << "\n";
  os << indent << "NumberOfDirections: " << this->Secants.size() << "\n";
}
