#include "vtkDORenderToImage.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>

namespace
{
void Transform(const double m[16], const double p[4], double out[4])
{
  for (int i = 0; i < 4; ++i)
  {
    out[i] = m[4 * i] * p[0] + m[4 * i + 1] * p[1] + m[4 * i + 2] * p[2] + m[4 * i + 3] * p[3];
  }
}

// Narrows [lo, hi] to the t where f0 + t * df >= 0.
void KeepNonNegative(double f0, double df, double& lo, double& hi)
{
  if (df > 0.0)
  {
    lo = std::max(lo, -f0 / df);
  }
  else if (df < 0.0)
  {
    hi = std::min(hi, -f0 / df);
  }
  else if (f0 < 0.0)
  {
    hi = -1.0;
  }
}

void Prepare(vtkImageData* image, int width, int height, vtkDataArray* scalars)
{
  image->Initialize();
  image->SetOrigin(0.0, 0.0, 0.0);
  image->SetSpacing(1.0, 1.0, 1.0);
  image->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  image->GetPointData()->SetScalars(scalars);
}
}

std::vector<float> vtkDORenderToImage::EntryDepths(vtkMatrix4x4* worldToNdc, int width, int height,
  const std::vector<Box>& boxes, vtkPlaneCollection* clippingPlanes, double sampleStep,
  const std::vector<float>& sceneDepth)
{
  std::vector<float> entries(static_cast<size_t>(width) * height, NoDepth);
  double toNdc[16], toWorld[16];
  vtkMatrix4x4::DeepCopy(toNdc, worldToNdc);
  vtkMatrix4x4::Invert(toNdc, toWorld);
  std::vector<std::array<double, 16>> toData(boxes.size());
  for (size_t b = 0; b < boxes.size(); ++b)
  {
    vtkMatrix4x4::Invert(boxes[b].DataToWorld->GetData(), toData[b].data());
  }
  std::vector<std::array<double, 4>> planes; // n . x + d >= 0 is kept
  if (clippingPlanes)
  {
    for (int i = 0; i < clippingPlanes->GetNumberOfItems(); ++i)
    {
      vtkPlane* plane = clippingPlanes->GetItem(i);
      const double* n = plane->GetNormal();
      const double* o = plane->GetOrigin();
      planes.push_back({ n[0], n[1], n[2], -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]) });
    }
  }
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      // The pixel's ray from the near to the far plane, t in [0, 1].
      const double x = 2.0 * (i + 0.5) / width - 1.0;
      const double y = 2.0 * (j + 0.5) / height - 1.0;
      const double nearNdc[4] = { x, y, -1.0, 1.0 };
      const double farNdc[4] = { x, y, 1.0, 1.0 };
      double a[4], b[4];
      Transform(toWorld, nearNdc, a);
      Transform(toWorld, farNdc, b);
      for (int c = 0; c < 3; ++c)
      {
        a[c] /= a[3];
        b[c] /= b[3];
      }
      a[3] = b[3] = 1.0;
      double tPlanesLo = 0.0, tPlanesHi = 1.0;
      for (const auto& p : planes)
      {
        const double fa = p[0] * a[0] + p[1] * a[1] + p[2] * a[2] + p[3];
        const double fb = p[0] * b[0] + p[1] * b[1] + p[2] * b[2] + p[3];
        KeepNonNegative(fa, fb - fa, tPlanesLo, tPlanesHi);
      }
      double entry = 2.0;
      for (size_t v = 0; v < boxes.size(); ++v)
      {
        double da[4], db[4];
        Transform(toData[v].data(), a, da);
        Transform(toData[v].data(), b, db);
        double lo = tPlanesLo, hi = tPlanesHi;
        const std::array<double, 6>& box = boxes[v].Bounds;
        for (int c = 0; c < 3; ++c)
        {
          KeepNonNegative(da[c] - box[2 * c], db[c] - da[c], lo, hi);
          KeepNonNegative(box[2 * c + 1] - da[c], da[c] - db[c], lo, hi);
        }
        if (lo < hi)
        {
          entry = std::min(entry, lo);
        }
      }
      if (entry > 1.0)
      {
        continue;
      }
      const double rayLength = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      double depth[2];
      const double ts[2] = { entry, entry + sampleStep / std::max(rayLength, 1e-300) };
      for (int k = 0; k < 2; ++k)
      {
        const double p[4] = { a[0] + ts[k] * (b[0] - a[0]), a[1] + ts[k] * (b[1] - a[1]),
          a[2] + ts[k] * (b[2] - a[2]), 1.0 };
        double ndc[4];
        Transform(toNdc, p, ndc);
        depth[k] = 0.5 * ndc[2] / ndc[3] + 0.5;
      }
      const size_t pixel = static_cast<size_t>(j) * width + i;
      // As VTK's ray caster, nothing where the box is behind opaque geometry.
      if (depth[0] < sceneDepth[pixel])
      {
        entries[pixel] = static_cast<float>(std::min(1.0, std::max(0.0, depth[1])));
      }
    }
  }
  return entries;
}

void vtkDORenderToImage::MakeColorImage(
  const std::vector<float>& rgba, int width, int height, vtkImageData* image)
{
  const vtkIdType pixels = static_cast<vtkIdType>(width) * height;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("RGBA");
  colors->SetNumberOfComponents(4);
  colors->SetNumberOfTuples(pixels);
  unsigned char* out = colors->GetPointer(0);
  auto byte = [](double v)
  { return static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, v)))); };
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const float* c = &rgba[4 * p];
    const double transmitted = 1.0 - c[3];
    for (int k = 0; k < 3; ++k)
    {
      out[4 * p + k] = byte(c[k] + transmitted);
    }
    out[4 * p + 3] = byte(c[3]);
  }
  Prepare(image, width, height, colors);
}

void vtkDORenderToImage::MakeDepthImage(const std::vector<float>& hits,
  const std::vector<float>& entries, int width, int height, int scalarType, vtkImageData* image)
{
  const vtkIdType pixels = static_cast<vtkIdType>(width) * height;
  vtkSmartPointer<vtkDataArray> depths;
  double scale = 1.0;
  switch (scalarType)
  {
    case VTK_UNSIGNED_CHAR:
      depths = vtkSmartPointer<vtkUnsignedCharArray>::New();
      scale = 255.0;
      break;
    case VTK_UNSIGNED_SHORT:
      depths = vtkSmartPointer<vtkUnsignedShortArray>::New();
      scale = 65535.0;
      break;
    default:
      depths = vtkSmartPointer<vtkFloatArray>::New();
      break;
  }
  depths->SetName("Depth");
  depths->SetNumberOfComponents(1);
  depths->SetNumberOfTuples(pixels);
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    double d = 1.0;
    if (hits[p] <= 1.0f)
    {
      d = std::max(0.0f, hits[p]);
    }
    else if (!entries.empty() && entries[p] <= 1.0f)
    {
      d = entries[p];
    }
    depths->SetComponent(p, 0, scale == 1.0 ? d : std::round(d * scale));
  }
  Prepare(image, width, height, depths);
}
