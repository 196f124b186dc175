// ApplyTransferFunction (dovrPresets.h): the one part of the presets that needs
// VTK, apart so that the parser in dovrPresets.cxx builds without it (Testing/Fuzz).
#include "dovrPresets.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

namespace dovr
{

//------------------------------------------------------------------------------
void ApplyTransferFunction(
  const TransferFunction& tf, double defaultUnitDistance, vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  for (const auto& p : tf.Color)
  {
    color->AddRGBPoint(p[0], p[1], p[2], p[3]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& p : tf.Opacity)
  {
    opacity->AddPoint(p[0], p[1]);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  if (!tf.Gradient.empty())
  {
    vtkNew<vtkPiecewiseFunction> gradient;
    for (const auto& p : tf.Gradient)
    {
      gradient->AddPoint(p[0], p[1]);
    }
    property->SetGradientOpacity(gradient);
  }
  property->SetScalarOpacityUnitDistance(tf.UnitDistance.value_or(defaultUnitDistance));
  property->SetInterpolationTypeToLinear();
  property->SetShade(tf.Shade.value_or(false) ? 1 : 0);
  property->SetAmbient(tf.Ambient.value_or(0.2));
  property->SetDiffuse(tf.Diffuse.value_or(0.8));
  property->SetSpecular(tf.Specular.value_or(0.2));
  property->SetSpecularPower(tf.SpecularPower.value_or(15.0));
}

} // namespace dovr
