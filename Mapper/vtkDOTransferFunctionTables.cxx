#include "vtkDOTransferFunctionTables.h"

#include "vtkDOLimits.h"
#include "vtkDOScalarNormalization.h"
#include "vtkDOTextures.h"
#include "vtkDOVolumeTexture.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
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

// Entry i of n holds the function at the scalar that normalises to
// i / (n - 1) over `range`. VTK's GetTable steps by (x1 - x0) / (n - 1),
// which overflows over the whole double range; then each entry is
// evaluated on its own.
class TableSampler
{
public:
  TableSampler(const double range[2], int n)
    : Normalize(range)
    , N(n)
  {
    this->X0 = range[0];
    this->X1 = range[1] > range[0] ? range[1] : range[0] + 1.0;
  }

  void Opacity(vtkPiecewiseFunction* f, double* out) const
  {
    if (this->Normalize.HasFiniteWidth())
    {
      f->GetTable(this->X0, this->X1, this->N, out);
      return;
    }
    for (int i = 0; i < this->N; ++i)
    {
      out[i] = f->GetValue(this->Normalize.Value(i / (this->N - 1.0)));
    }
  }

  // RGB of channel c of the property (gray or colour function).
  void Color(vtkVolumeProperty* property, int c, double* rgb) const
  {
    if (property->GetColorChannels(c) == 1)
    {
      std::vector<double> gray(this->N);
      this->Opacity(property->GetGrayTransferFunction(c), gray.data());
      for (int i = 0; i < this->N; ++i)
      {
        rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = gray[i];
      }
      return;
    }
    vtkColorTransferFunction* f = property->GetRGBTransferFunction(c);
    if (this->Normalize.HasFiniteWidth())
    {
      f->GetTable(this->X0, this->X1, this->N, rgb);
      return;
    }
    for (int i = 0; i < this->N; ++i)
    {
      f->GetColor(this->Normalize.Value(i / (this->N - 1.0)), &rgb[3 * i]);
    }
  }

private:
  vtkDOScalarNormalization Normalize;
  int N;
  double X0;
  double X1;
};

float Clamp01(double v)
{
  return static_cast<float>(std::min(1.0, std::max(0.0, v)));
}
}

bool vtkDOTransferFunctionTables::Update(
  vtkOpenGLRenderWindow* context, vtkVolumeProperty* property, const vtkDOVolumeTexture* volume)
{
  const int components = volume->GetNumberOfComponents();
  std::array<double, 8> ranges{};
  for (int c = 0; c < components; ++c)
  {
    ranges[2 * c] = volume->GetScalarRange(c)[0];
    ranges[2 * c + 1] = volume->GetScalarRange(c)[1];
  }
  const bool independent = components > 1 && property->GetIndependentComponents() != 0;
  const bool current = this->ColorOpacity->GetHandle() && this->GradientOpacity->GetHandle() &&
    property == this->BuiltFor && property->GetMTime() <= this->BuildTime &&
    ranges == this->BuiltRanges && components == this->BuiltComponents &&
    independent == this->BuiltIndependent && this->BuiltTableSize == this->TableSize;
  if (current)
  {
    return true;
  }

  if (!independent && components != 1 && components != 2 && components != 4)
  {
    vtkErrorMacro("With IndependentComponents off the input needs 1, 2 (colour, opacity) or 4 "
                  "(RGB, opacity) components; it has "
      << components << ".");
    return false;
  }
  this->UsesTransferFunction2D = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  if (this->UsesTransferFunction2D && components != 1)
  {
    vtkErrorMacro("2D transfer functions are supported for single-component input only; it has "
      << components << " components.");
    return false;
  }
  this->NumberOfClasses = independent ? components : 1;
  std::vector<float> colorOpacity; // the rows, for the pre-integration below
  if (!this->BuildColorOpacity(context, property, volume, independent, components, colorOpacity) ||
    !this->BuildGradientOpacity(context, property) ||
    (this->UsesTransferFunction2D && !this->BuildTransfer2D(context, property)))
  {
    return false;
  }
  for (int c = 0; c < 4; ++c)
  {
    const int k = c < this->NumberOfClasses ? c : 0;
    const double weight = independent ? property->GetComponentWeight(k) : 1.0;
    const double unit = std::max(property->GetScalarOpacityUnitDistance(k), 1e-12);
    this->ExtinctionScales[c] = static_cast<float>(weight / unit);
    this->ClassWeights[c] = static_cast<float>(weight);
  }
  this->BuiltComponents = components;
  if (this->SupportsPreintegration())
  {
    if (!this->BuildPreintegrated(context, colorOpacity))
    {
      return false;
    }
  }
  else
  {
    this->Preintegrated->ReleaseGraphicsResources(context);
  }
  this->BuiltRanges = ranges;
  this->BuiltIndependent = independent;
  this->BuiltFor = property;
  this->BuiltTableSize = this->TableSize;
  this->BuildTime.Modified();
  ++this->BuildCount;
  return true;
}

bool vtkDOTransferFunctionTables::BuildColorOpacity(vtkOpenGLRenderWindow* context,
  vtkVolumeProperty* property, const vtkDOVolumeTexture* volume, bool independent, int components,
  std::vector<float>& table)
{
  const int n = this->TableSize;
  const int rows = this->NumberOfClasses;
  table.assign(4 * static_cast<size_t>(n) * rows, 0.0f);
  std::vector<double> rgb(3 * static_cast<size_t>(n));
  std::vector<double> opacity(n);
  this->Channels.assign(rows, OpacityChannel());
  for (int row = 0; row < rows; ++row)
  {
    // Which component the colour and the opacity of this row read.
    const int colorComponent = independent ? row : 0;
    const int opacityComponent = independent ? row : components - 1;
    const double* colorRange = volume->GetScalarRange(colorComponent);
    const double* opacityRange = volume->GetScalarRange(opacityComponent);
    this->Ranges[row] = { opacityRange[0], opacityRange[1] };
    std::fill(rgb.begin(), rgb.end(), 0.0);
    if (independent || components < 4)
    {
      TableSampler(colorRange, n).Color(property, row, rgb.data());
    }
    TableSampler(opacityRange, n).Opacity(property->GetScalarOpacity(row), opacity.data());
    OpacityChannel& channel = this->Channels[row];
    channel.Component = opacityComponent;
    channel.Values.resize(n);
    float* out = table.data() + 4 * static_cast<size_t>(n) * row;
    for (int i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        out[4 * i + c] = static_cast<float>(rgb[3 * i + c]);
      }
      out[4 * i + 3] = channel.Values[i] = Clamp01(opacity[i]);
    }
  }
  if (!vtkDOTextures::CreateTable(this->ColorOpacity, context, n, 4, table.data(), rows))
  {
    vtkErrorMacro("Could not create the colour/opacity table texture.");
    return false;
  }
  return true;
}

bool vtkDOTransferFunctionTables::SupportsPreintegration() const
{
  return this->NumberOfClasses == 1 && this->BuiltComponents == 1 && !this->UsesGradientOpacity &&
    !this->UsesTransferFunction2D;
}

void vtkDOTransferFunctionTables::GetNormalizedScalarToPreintegrated(
  float& scale, float& shift) const
{
  const double unitRange[2] = { 0.0, 1.0 };
  TextureMapping(unitRange, 1.0, vtkDOLimits::PreintegrationTableSize, scale, shift);
}

bool vtkDOTransferFunctionTables::BuildPreintegrated(
  vtkOpenGLRenderWindow* context, const std::vector<float>& table)
{
  // Extinction k and k * colour of the fine table's entries, and their
  // integrals over the entry index (trapezoids: the GPU interpolates the
  // fine table linearly between entries).
  const int n = this->TableSize;
  std::vector<std::array<double, 4>> entry(n), integral(n);
  for (int i = 0; i < n; ++i)
  {
    const double a = std::min(std::max(static_cast<double>(table[4 * i + 3]), 0.0), 0.999999);
    const double k = -std::log1p(-a);
    entry[i] = { k * table[4 * i], k * table[4 * i + 1], k * table[4 * i + 2], k };
    for (int c = 0; c < 4; ++c)
    {
      integral[i][c] = i == 0 ? 0.0 : integral[i - 1][c] + 0.5 * (entry[i - 1][c] + entry[i][c]);
    }
  }
  // Linear interpolation at fine index x of the entries (integral false)
  // or of their integrals.
  auto at = [&](double x, bool integrated)
  {
    const std::vector<std::array<double, 4>>& v = integrated ? integral : entry;
    const int i = std::min(std::max(static_cast<int>(std::floor(x)), 0), n - 2);
    const double u = x - i;
    std::array<double, 4> r;
    for (int c = 0; c < 4; ++c)
    {
      r[c] = (1.0 - u) * v[i][c] + u * v[i + 1][c];
    }
    return r;
  };
  constexpr int m = vtkDOLimits::PreintegrationTableSize;
  std::vector<float> out(4 * static_cast<size_t>(m) * m);
  for (int b = 0; b < m; ++b)
  {
    for (int a = 0; a < m; ++a)
    {
      const double xa = (n - 1.0) * a / (m - 1.0);
      const double xb = (n - 1.0) * b / (m - 1.0);
      std::array<double, 4> mean;
      if (a == b)
      {
        mean = at(xa, false);
      }
      else
      {
        const std::array<double, 4> pa = at(xa, true);
        const std::array<double, 4> pb = at(xb, true);
        for (int c = 0; c < 4; ++c)
        {
          mean[c] = (pb[c] - pa[c]) / (xb - xa);
        }
      }
      // Associated colour (mean of k * colour) and mean k: interpolated
      // between entries, more absorbing black material can only darken.
      float* o = out.data() + 4 * (static_cast<size_t>(b) * m + a);
      for (int c = 0; c < 4; ++c)
      {
        o[c] = static_cast<float>(std::max(mean[c], 0.0));
      }
    }
  }
  // (Half floats were tried: the colour, associated colour over extinction,
  // lost its monotonicity in faint entries, TestDOInvariants.)
  if (!vtkDOTextures::CreateTable(this->Preintegrated, context, m, 4, out.data(), m))
  {
    vtkErrorMacro("Could not create the pre-integrated transfer function texture.");
    return false;
  }
  return true;
}

bool vtkDOTransferFunctionTables::BuildGradientOpacity(
  vtkOpenGLRenderWindow* context, vtkVolumeProperty* property)
{
  const int rows = this->NumberOfClasses;
  this->UsesGradientOpacity = false;
  std::vector<float> gradient(static_cast<size_t>(GradientTableSize) * rows, 1.0f);
  for (int row = 0; row < rows; ++row)
  {
    this->GradientRanges[row] = { 0.0, 1.0 };
    if (this->UsesTransferFunction2D || !property->HasGradientOpacity(row) ||
      property->GetDisableGradientOpacity(row))
    {
      continue;
    }
    this->UsesGradientOpacity = true;
    vtkPiecewiseFunction* gtf = property->GetGradientOpacity(row);
    double* range = this->GradientRanges[row].data();
    gtf->GetRange(range);
    if (!(range[1] > range[0]))
    {
      range[1] = range[0] + 1.0;
    }
    std::vector<double> g(GradientTableSize);
    gtf->GetTable(range[0], range[1], GradientTableSize, g.data());
    for (int i = 0; i < GradientTableSize; ++i)
    {
      gradient[static_cast<size_t>(GradientTableSize) * row + i] = Clamp01(g[i]);
    }
  }
  if (!vtkDOTextures::CreateTable(
        this->GradientOpacity, context, GradientTableSize, 1, gradient.data(), rows))
  {
    vtkErrorMacro("Could not create the gradient opacity table texture.");
    return false;
  }
  return true;
}

bool vtkDOTransferFunctionTables::BuildTransfer2D(
  vtkOpenGLRenderWindow* context, vtkVolumeProperty* property)
{
  vtkImageData* image = property->GetTransferFunction2D(0);
  vtkDataArray* values = image ? image->GetPointData()->GetScalars() : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!values || values->GetNumberOfComponents() != 4 || dims[0] < 1 || dims[1] < 1 || dims[2] != 1)
  {
    vtkErrorMacro("The 2D transfer function must be a 2D vtkImageData with 4-component (RGBA) "
                  "point scalars.");
    return false;
  }
  const int nx = dims[0], ny = dims[1];
  std::vector<float> rgba(4 * static_cast<size_t>(nx) * ny);
  OpacityChannel channel;
  channel.Values.assign(nx, 0.0f);
  for (int y = 0; y < ny; ++y)
  {
    for (int x = 0; x < nx; ++x)
    {
      const vtkIdType id = static_cast<vtkIdType>(y) * nx + x;
      for (int c = 0; c < 4; ++c)
      {
        const double v = values->GetComponent(id, c);
        // Opacity in [0, 1]; a colour that is not finite would poison its
        // filtered neighbours: black.
        rgba[4 * id + c] = c == 3 ? Clamp01(v) : (std::isfinite(v) ? static_cast<float>(v) : 0.0f);
      }
      channel.Values[x] = std::max(channel.Values[x], rgba[4 * id + 3]);
    }
  }
  if (nx == 1)
  {
    channel.Values.push_back(channel.Values[0]); // a table needs two entries
  }
  this->Channels.assign(1, channel);
  this->Transfer2DSize = { nx, ny };
  this->Transfer2D->ReleaseGraphicsResources(context);
  vtkDOTextures::SetSampling(this->Transfer2D, context, true);
  if (!this->Transfer2D->Create2DFromRaw(nx, ny, 4, VTK_FLOAT, rgba.data()))
  {
    vtkErrorMacro("Could not create the 2D transfer function texture.");
    return false;
  }
  vtkDOTextures::SendParameters(this->Transfer2D);
  return true;
}

void vtkDOTransferFunctionTables::GetNormalizedScalarToTexture(float& scale, float& shift) const
{
  const double unitRange[2] = { 0.0, 1.0 };
  TextureMapping(unitRange, 1.0, this->TableSize, scale, shift);
}

void vtkDOTransferFunctionTables::GetGradientToTexture(int c, float& scale, float& shift) const
{
  const std::array<double, 2>& r = this->Ranges[c];
  // Halves, so that the span of the whole double range stays finite.
  const double halfSpan = r[1] > r[0] ? 0.5 * r[1] - 0.5 * r[0] : 0.5;
  const double halfGradient[2] = { 0.5 * this->GradientRanges[c][0],
    0.5 * this->GradientRanges[c][1] };
  TextureMapping(halfGradient, halfSpan, GradientTableSize, scale, shift);
}

void vtkDOTransferFunctionTables::GetTransfer2DMapping(float m[4]) const
{
  const double unitRange[2] = { 0.0, 1.0 };
  TextureMapping(unitRange, 1.0, this->Transfer2DSize[0], m[0], m[1]);
  TextureMapping(unitRange, 1.0, this->Transfer2DSize[1], m[2], m[3]);
}

void vtkDOTransferFunctionTables::ReleaseGraphicsResources(vtkWindow* window)
{
  this->ColorOpacity->ReleaseGraphicsResources(window);
  this->GradientOpacity->ReleaseGraphicsResources(window);
  this->Transfer2D->ReleaseGraphicsResources(window);
  this->Preintegrated->ReleaseGraphicsResources(window);
  this->BuiltFor = nullptr;
}

void vtkDOTransferFunctionTables::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TableSize: " << this->TableSize << "\n";
  os << indent << "NumberOfClasses: " << this->NumberOfClasses << "\n";
  for (int c = 0; c < this->NumberOfClasses; ++c)
  {
    os << indent << "Class " << c << ": range " << this->Ranges[c][0] << " " << this->Ranges[c][1]
       << ", gradient range " << this->GradientRanges[c][0] << " " << this->GradientRanges[c][1]
       << ", extinction scale " << this->ExtinctionScales[c] << ", weight " << this->ClassWeights[c]
       << "\n";
  }
  os << indent << "UsesGradientOpacity: " << this->UsesGradientOpacity << "\n";
  os << indent << "UsesTransferFunction2D: " << this->UsesTransferFunction2D << "\n";
  os << indent << "BuildCount: " << this->BuildCount << "\n";
}
