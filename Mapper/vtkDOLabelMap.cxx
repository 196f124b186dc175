#include "vtkDOLabelMap.h"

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
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <set>

vtkStandardNewMacro(vtkDOLabelMap);

vtkDOLabelMap::~vtkDOLabelMap() = default;

namespace
{
// The largest label above 0 that has a function, or 0.
int LargestLabel(vtkVolumeProperty* property)
{
  const std::set<int> labels = property->GetLabelMapLabels();
  return labels.empty() ? 0 : std::max(0, *labels.crbegin());
}

// Function f sampled at n scalars spread evenly over `range` (each value on
// its own where the range's width overflows).
template<typename Function, typename Sample>
void SampleOver(const double range[2], int n, Function* f, double* out, Sample sample)
{
  const vtkDOScalarNormalization normalize(range);
  if (normalize.HasFiniteWidth())
  {
    f->GetTable(normalize.Value(0.0), normalize.Value(1.0), n, out);
    return;
  }
  for (int i = 0; i < n; ++i)
  {
    sample(f, normalize.Value(i / (n - 1.0)), out + i);
  }
}
}

bool vtkDOLabelMap::HasLabelFunctions(vtkVolumeProperty* property)
{
  return LargestLabel(property) > 0;
}

vtkMTimeType vtkDOLabelMap::LabelFunctionTime(vtkVolumeProperty* property)
{
  vtkMTimeType time = property->GetMTime();
  for (int label : property->GetLabelMapLabels())
  {
    vtkObject* functions[3] = { property->GetLabelColor(label),
      property->GetLabelScalarOpacity(label), property->GetLabelGradientOpacity(label) };
    for (vtkObject* f : functions)
    {
      time = f ? std::max(time, f->GetMTime()) : time;
    }
  }
  return time;
}

bool vtkDOLabelMap::Update(vtkOpenGLRenderWindow* context, vtkImageData* labels,
  vtkVolumeProperty* property, const vtkDOVolumeTexture* volume, std::string& error)
{
  const int rows = LargestLabel(property) + 1;
  if (rows > vtkTextureObject::GetMaximumTextureSize(context))
  {
    error = "The largest label with a function, " + std::to_string(rows - 1) +
      ", is beyond the table rows this context holds (" +
      std::to_string(vtkTextureObject::GetMaximumTextureSize(context)) + ").";
    return false;
  }
  this->Rows = rows;
  vtkDataArray* values = labels->GetPointData()->GetScalars();
  const vtkMTimeType labelsTime = std::max(labels->GetMTime(), values ? values->GetMTime() : 0);
  if (!this->Labels->GetHandle() || labels != this->LabelsFor || rows != this->LabelRows ||
    labelsTime > this->LabelTime)
  {
    if (!this->UploadLabels(context, labels, error))
    {
      return false;
    }
  }
  const double* range = volume->GetScalarRange(0);
  if (!this->Table->GetHandle() || property != this->TableFor || rows != this->TableRows ||
    range[0] != this->TableRange[0] || range[1] != this->TableRange[1] ||
    LabelFunctionTime(property) > this->TableTime)
  {
    if (!this->BuildTables(context, property, range, error))
    {
      return false;
    }
  }
  return true;
}

bool vtkDOLabelMap::UploadLabels(
  vtkOpenGLRenderWindow* context, vtkImageData* labels, std::string& error)
{
  vtkDataArray* values = labels->GetPointData()->GetScalars();
  int dims[3];
  labels->GetDimensions(dims);
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (!values || values->GetNumberOfTuples() != count)
  {
    error = "The label-map mask has no point scalars to read labels from.";
    return false;
  }
  // Each voxel's row: its label where it has one, else 0 (main functions).
  const int rows = this->Rows;
  auto row = [values, rows](vtkIdType v)
  {
    const double value = values->GetComponent(v, 0);
    const double label = std::isfinite(value) ? std::round(value) : 0.0;
    return label >= 1.0 && label < rows ? static_cast<int>(label) : 0;
  };
  bool ok = false;
  if (rows <= 256)
  {
    std::vector<unsigned char> texels(count);
    vtkSMPTools::For(0, count,
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType v = first; v < last; ++v)
        {
          texels[v] = static_cast<unsigned char>(row(v));
        }
      });
    ok = vtkDOTextures::Create3D(
      this->Labels, context, dims, 1, VTK_UNSIGNED_CHAR, texels.data(), false);
    this->LabelScale = 255.0f;
  }
  else
  {
    std::vector<unsigned short> texels(count);
    vtkSMPTools::For(0, count,
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType v = first; v < last; ++v)
        {
          texels[v] = static_cast<unsigned short>(row(v));
        }
      });
    ok = vtkDOTextures::Create3D(
      this->Labels, context, dims, 1, VTK_UNSIGNED_SHORT, texels.data(), false);
    this->LabelScale = 65535.0f;
  }
  if (!ok)
  {
    error = "The label-map mask's texture (" + std::to_string(dims[0]) + "x" +
      std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + ") could not be created.";
    return false;
  }
  this->LabelsFor = labels;
  this->LabelRows = rows;
  this->LabelTime.Modified();
  ++this->Uploads;
  return true;
}

bool vtkDOLabelMap::BuildTables(vtkOpenGLRenderWindow* context, vtkVolumeProperty* property,
  const double range[2], std::string& error)
{
  const int n = Entries;
  const int rows = this->Rows;
  std::vector<float> table(static_cast<size_t>(4) * n * rows, 0.0f);
  std::vector<double> rgb(3 * n), opacity(n);
  this->MaximumOpacity.assign(n, 0.0f);
  auto colorAt = [](vtkColorTransferFunction* f, double x, double* out) { f->GetColor(x, out); };
  auto valueAt = [](vtkPiecewiseFunction* f, double x, double* out) { *out = f->GetValue(x); };
  for (int r = 1; r < rows; ++r)
  {
    // A label without a function takes the main one, as VTK's table does.
    vtkColorTransferFunction* color = property->GetLabelColor(r);
    if (color)
    {
      SampleOver(range, n, color, rgb.data(), colorAt);
    }
    else if (property->GetColorChannels(0) == 1)
    {
      SampleOver(range, n, property->GetGrayTransferFunction(0), opacity.data(), valueAt);
      for (int i = 0; i < n; ++i)
      {
        rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = opacity[i];
      }
    }
    else
    {
      SampleOver(range, n, property->GetRGBTransferFunction(0), rgb.data(), colorAt);
    }
    vtkPiecewiseFunction* scalarOpacity = property->GetLabelScalarOpacity(r);
    SampleOver(range, n, scalarOpacity ? scalarOpacity : property->GetScalarOpacity(0),
      opacity.data(), valueAt);
    float* out = table.data() + static_cast<size_t>(4) * n * r;
    for (int i = 0; i < n; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        out[4 * i + k] = static_cast<float>(std::min(1.0, std::max(0.0, rgb[3 * i + k])));
      }
      out[4 * i + 3] = static_cast<float>(std::min(1.0, std::max(0.0, opacity[i])));
      this->MaximumOpacity[i] = std::max(this->MaximumOpacity[i], out[4 * i + 3]);
    }
  }
  if (!vtkDOTextures::CreateTable(this->Table, context, n, 4, table.data(), rows))
  {
    error = "The label-map table could not be created.";
    return false;
  }

  // Gradient opacity: every row over [0, the largest end of any label's
  // function], a function clamped beyond its own range.
  this->UsesGradientOpacity = false;
  this->GradientMaximum = 0.0;
  for (int r = 1; r < rows; ++r)
  {
    if (vtkPiecewiseFunction* f = property->GetLabelGradientOpacity(r))
    {
      this->GradientMaximum = std::max(this->GradientMaximum, f->GetRange()[1]);
      this->UsesGradientOpacity = true;
    }
  }
  this->GradientMaximum = this->GradientMaximum > 0.0 ? this->GradientMaximum : 1.0;
  std::vector<float> gradient(static_cast<size_t>(n) * rows, 1.0f);
  if (this->UsesGradientOpacity)
  {
    std::vector<double> values(n);
    for (int r = 1; r < rows; ++r)
    {
      if (vtkPiecewiseFunction* f = property->GetLabelGradientOpacity(r))
      {
        f->GetTable(0.0, this->GradientMaximum, n, values.data());
        std::transform(values.begin(), values.end(), gradient.begin() + static_cast<size_t>(n) * r,
          [](double v) { return static_cast<float>(std::min(1.0, std::max(0.0, v))); });
      }
    }
  }
  if (!vtkDOTextures::CreateTable(this->GradientOpacity, context, n, 1, gradient.data(),
        this->UsesGradientOpacity ? rows : 1))
  {
    error = "The label-map gradient opacity table could not be created.";
    return false;
  }
  const vtkDOScalarNormalization normalize(range);
  this->ScalarSpan = normalize.Value(1.0) - normalize.Value(0.0);
  this->ScalarSpan = std::isfinite(this->ScalarSpan) ? this->ScalarSpan : 1.7e308;
  this->TableFor = property;
  this->TableRange = { { range[0], range[1] } };
  this->TableRows = rows;
  this->TableTime.Modified();
  ++this->TableBuilds;
  return true;
}

void vtkDOLabelMap::GetNormalizedScalarToTexture(float& scale, float& shift) const
{
  scale = static_cast<float>((Entries - 1.0) / Entries);
  shift = static_cast<float>(0.5 / Entries);
}

void vtkDOLabelMap::GetGradientToTexture(float& scale, float& shift) const
{
  // Normalised units per world unit times the range's width: data units.
  scale = static_cast<float>(this->ScalarSpan / this->GradientMaximum * (Entries - 1.0) / Entries);
  shift = static_cast<float>(0.5 / Entries);
}

void vtkDOLabelMap::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Labels->ReleaseGraphicsResources(window);
  this->Table->ReleaseGraphicsResources(window);
  this->GradientOpacity->ReleaseGraphicsResources(window);
  this->LabelsFor = nullptr;
  this->TableFor = nullptr;
}

void vtkDOLabelMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rows: " << this->Rows << "\n";
  os << indent << "UsesGradientOpacity: " << this->UsesGradientOpacity << "\n";
  os << indent << "TableBuilds: " << this->TableBuilds << "\n";
  os << indent << "Uploads: " << this->Uploads << "\n";
}
