#include "vtkDOTransferFunctionTables.h"

#include "vtkDOScalarNormalization.h"
#include "vtkDOTextures.h"

#include "vtkColorTransferFunction.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkDOTransferFunctionTables);

vtkDOTransferFunctionTables::~vtkDOTransferFunctionTables() = default;

namespace
{
// Table coordinate of x is x * scale + shift, centred on the table's texels;
// x is in units of `unit` (the range is in plain units).
void TextureMapping(const double range[2], double unit, int size, float& scale, float& shift)
{
  const double width = range[1] - range[0];
  const double s = width > 0.0 ? (size - 1.0) / (size * width) : 0.0;
  scale = static_cast<float>(s * unit);
  shift = static_cast<float>(0.5 / size - range[0] * s);
}
}

bool vtkDOTransferFunctionTables::Update(
  vtkOpenGLRenderWindow* context, vtkVolumeProperty* property, const double scalarRange[2])
{
  const bool current = this->ColorOpacity->GetHandle() && this->GradientOpacity->GetHandle() &&
    property == this->BuiltFor && property->GetMTime() <= this->BuildTime &&
    scalarRange[0] == this->Range[0] && scalarRange[1] == this->Range[1] &&
    this->BuiltTableSize == this->TableSize;
  if (current)
  {
    return true;
  }

  const int n = this->TableSize;
  this->Range[0] = scalarRange[0];
  this->Range[1] = scalarRange[1];
  // A constant volume still needs a table that spans something.
  const double x1 = this->Range[1] > this->Range[0] ? this->Range[1] : this->Range[0] + 1.0;
  // Entry i holds the functions at the scalar that normalises to i / (n - 1).
  // VTK's GetTable steps by (x1 - x0) / (n - 1), which overflows over the
  // whole double range; then each entry is evaluated on its own.
  const vtkDOScalarNormalization normalize(this->Range);
  const bool stepped = normalize.HasFiniteWidth();
  auto sample = [&](vtkPiecewiseFunction* f, double* out)
  {
    if (stepped)
    {
      f->GetTable(this->Range[0], x1, n, out);
      return;
    }
    for (int i = 0; i < n; ++i)
    {
      out[i] = f->GetValue(normalize.Value(i / (n - 1.0)));
    }
  };

  std::vector<double> rgb(3 * static_cast<size_t>(n));
  if (property->GetColorChannels(0) == 1)
  {
    std::vector<double> gray(n);
    sample(property->GetGrayTransferFunction(0), gray.data());
    for (int i = 0; i < n; ++i)
    {
      rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = gray[i];
    }
  }
  else if (stepped)
  {
    property->GetRGBTransferFunction(0)->GetTable(this->Range[0], x1, n, rgb.data());
  }
  else
  {
    for (int i = 0; i < n; ++i)
    {
      property->GetRGBTransferFunction(0)->GetColor(normalize.Value(i / (n - 1.0)), &rgb[3 * i]);
    }
  }
  std::vector<double> opacity(n);
  sample(property->GetScalarOpacity(0), opacity.data());

  std::vector<float> table(4 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      table[4 * i + c] = static_cast<float>(rgb[3 * i + c]);
    }
    table[4 * i + 3] = static_cast<float>(std::min(1.0, std::max(0.0, opacity[i])));
  }
  this->OpacityValues.resize(n);
  for (int i = 0; i < n; ++i)
  {
    this->OpacityValues[i] = table[4 * i + 3];
  }
  if (!vtkDOTextures::CreateTable(this->ColorOpacity, context, n, 4, table.data()))
  {
    vtkErrorMacro("Could not create the colour/opacity table texture.");
    return false;
  }

  this->UsesGradientOpacity = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_1D &&
    property->HasGradientOpacity(0) && !property->GetDisableGradientOpacity(0);
  std::vector<float> gradient(GradientTableSize, 1.0f);
  this->GradientRange[0] = 0.0;
  this->GradientRange[1] = 1.0;
  if (this->UsesGradientOpacity)
  {
    vtkPiecewiseFunction* gtf = property->GetGradientOpacity(0);
    gtf->GetRange(this->GradientRange);
    if (!(this->GradientRange[1] > this->GradientRange[0]))
    {
      this->GradientRange[1] = this->GradientRange[0] + 1.0;
    }
    std::vector<double> g(GradientTableSize);
    gtf->GetTable(this->GradientRange[0], this->GradientRange[1], GradientTableSize, g.data());
    for (int i = 0; i < GradientTableSize; ++i)
    {
      gradient[i] = static_cast<float>(std::min(1.0, std::max(0.0, g[i])));
    }
  }
  if (!vtkDOTextures::CreateTable(
        this->GradientOpacity, context, GradientTableSize, 1, gradient.data()))
  {
    vtkErrorMacro("Could not create the gradient opacity table texture.");
    return false;
  }

  this->UnitDistance = property->GetScalarOpacityUnitDistance(0);
  this->BuiltFor = property;
  this->BuiltTableSize = n;
  this->BuildTime.Modified();
  ++this->BuildCount;
  return true;
}

void vtkDOTransferFunctionTables::GetNormalizedScalarToTexture(float& scale, float& shift) const
{
  const double unitRange[2] = { 0.0, 1.0 };
  TextureMapping(unitRange, 1.0, this->TableSize, scale, shift);
}

void vtkDOTransferFunctionTables::GetTableRange(double range[2]) const
{
  range[0] = this->Range[0];
  range[1] = this->Range[1] > this->Range[0] ? this->Range[1] : this->Range[0] + 1.0;
}

void vtkDOTransferFunctionTables::GetGradientToTexture(float& scale, float& shift) const
{
  double range[2];
  this->GetTableRange(range);
  // Halves, so that the span of the whole double range stays finite.
  const double halfSpan = 0.5 * range[1] - 0.5 * range[0];
  const double halfGradient[2] = { 0.5 * this->GradientRange[0], 0.5 * this->GradientRange[1] };
  TextureMapping(halfGradient, halfSpan, GradientTableSize, scale, shift);
}

void vtkDOTransferFunctionTables::ReleaseGraphicsResources(vtkWindow* window)
{
  this->ColorOpacity->ReleaseGraphicsResources(window);
  this->GradientOpacity->ReleaseGraphicsResources(window);
  this->BuiltFor = nullptr;
}

void vtkDOTransferFunctionTables::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TableSize: " << this->TableSize << "\n";
  os << indent << "Range: " << this->Range[0] << " " << this->Range[1] << "\n";
  os << indent << "GradientRange: " << this->GradientRange[0] << " " << this->GradientRange[1]
     << "\n";
  os << indent << "UnitDistance: " << this->UnitDistance << "\n";
  os << indent << "UsesGradientOpacity: " << this->UsesGradientOpacity << "\n";
  os << indent << "BuildCount: " << this->BuildCount << "\n";
}
