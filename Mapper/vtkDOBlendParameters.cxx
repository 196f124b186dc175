#include "vtkDOBlendParameters.h"

#include "vtkContourValues.h"
#include "vtkDOLimits.h"
#include "vtkDOScalarNormalization.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkShaderProgram.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vtkNew.h"

namespace
{
// A normalised value as a float the shader can compare with: +-infinity
// beyond float's range (an AverageIPScalarRange of +-VTK_FLOAT_MAX).
float ToShaderFloat(double t)
{
  constexpr double most = std::numeric_limits<float>::max();
  return t > most ? std::numeric_limits<float>::infinity()
    : t < -most   ? -std::numeric_limits<float>::infinity()
                  : static_cast<float>(t);
}
}

bool vtkDOBlendParameters::Update(int blend, vtkVolumeProperty* property, int components,
  const std::array<const double*, 4>& ranges, const double averageRange[2], std::string& error)
{
  this->Blend = blend;
  this->IsoValues.clear();
  this->IsoComponent = 0;
  this->SlicePlane = nullptr;
  if (blend == vtkDOLimits::CompositeBlend)
  {
    return true;
  }
  const bool independent = components > 1 && property->GetIndependentComponents();
  const int classes = independent ? components : 1;
  for (int c = 0; c < 4; ++c)
  {
    const int k = std::min(c, components - 1);
    this->ComponentWeights[c] =
      independent ? static_cast<float>(property->GetComponentWeight(k)) : 1.0f;
    this->AdditiveScale[c] =
      static_cast<float>(1.0 / std::max(property->GetScalarOpacityUnitDistance(k), 1e-12));
    const vtkDOScalarNormalization normalize(ranges[k]);
    this->AverageLow[c] = ToShaderFloat(normalize(averageRange[0]));
    this->AverageHigh[c] = ToShaderFloat(normalize(averageRange[1]));
  }
  if (blend == vtkDOLimits::SliceBlend)
  {
    auto* plane = vtkPlane::SafeDownCast(property->GetSliceFunction());
    if (!plane)
    {
      error = "The slice blend mode needs a vtkPlane as the vtkVolumeProperty's SliceFunction.";
      return false;
    }
    double n[3];
    plane->GetNormal(n);
    if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)
    {
      error = "The slice plane's normal is zero.";
      return false;
    }
    vtkNew<vtkPlane> copy;
    copy->SetOrigin(plane->GetOrigin());
    copy->SetNormal(n);
    this->SlicePlane = vtkSmartPointer<vtkPlaneCollection>::New();
    this->SlicePlane->AddItem(copy);
    return true;
  }
  if (blend != vtkDOLimits::IsoSurfaceBlend)
  {
    return true;
  }
  if (components > 1 && !independent)
  {
    error = "The isosurface blend mode needs one component or independent components.";
    return false;
  }
  // As VTK: the surfaces are of the component with the largest weight.
  for (int c = 1; c < classes; ++c)
  {
    if (property->GetComponentWeight(c) > property->GetComponentWeight(this->IsoComponent))
    {
      this->IsoComponent = c;
    }
  }
  vtkContourValues* values = property->GetIsoSurfaceValues();
  const int count = values ? values->GetNumberOfContours() : 0;
  const vtkDOScalarNormalization normalize(ranges[this->IsoComponent]);
  for (int i = 0; i < count; ++i)
  {
    const double v = values->GetValue(i);
    if (std::isfinite(v))
    {
      this->IsoValues.push_back(static_cast<float>(normalize(v)));
    }
  }
  std::sort(this->IsoValues.begin(), this->IsoValues.end());
  this->IsoValues.erase(
    std::unique(this->IsoValues.begin(), this->IsoValues.end()), this->IsoValues.end());
  if (static_cast<int>(this->IsoValues.size()) > vtkDOLimits::MaximumNumberOfIsoValues)
  {
    error = "The isosurface blend mode takes at most " +
      std::to_string(vtkDOLimits::MaximumNumberOfIsoValues) + " distinct finite values, not " +
      std::to_string(this->IsoValues.size()) + ".";
    return false;
  }
  return true;
}

vtkPlaneCollection* vtkDOBlendParameters::GetSlicePlane() const
{
  return this->SlicePlane;
}

void vtkDOBlendParameters::SetUniforms(vtkShaderProgram* program) const
{
  switch (this->Blend)
  {
    case vtkDOLimits::CompositeBlend:
      return;
    case vtkDOLimits::IsoSurfaceBlend:
      if (!this->IsoValues.empty())
      {
        program->SetUniform1fv(
          "isoValues", static_cast<int>(this->IsoValues.size()), this->IsoValues.data());
      }
      program->SetUniformi("isoComponent", this->IsoComponent);
      return;
    default:
      program->SetUniform4f("componentWeights", this->ComponentWeights.data());
      program->SetUniform4f("averageLow", this->AverageLow.data());
      program->SetUniform4f("averageHigh", this->AverageHigh.data());
      program->SetUniform4f("additiveScale", this->AdditiveScale.data());
  }
}
