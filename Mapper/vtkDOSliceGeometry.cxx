#include "vtkDOSliceGeometry.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkDOSliceGeometry);

namespace
{
// VTK matrices are row-major with column vectors; glm is column-major.
glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 out(1.0);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c][r] = m->GetElement(r, c);
    }
  }
  return out;
}

// Plane kept where dot(p.xyz, x) + p.w >= 0, mapped through x = inverse(M) y.
glm::dvec4 TransformPlane(const glm::dvec4& plane, const glm::dmat4& inverseOfM)
{
  return glm::transpose(inverseOfM) * plane;
}
}

glm::dmat4 vtkDOSliceGeometry::TextureToWorld(vtkImageData* image, vtkMatrix4x4* volumeMatrix)
{
  int extent[6];
  image->GetExtent(extent);
  glm::dmat4 textureToIndex(1.0);
  for (int a = 0; a < 3; ++a)
  {
    textureToIndex[a][a] = extent[2 * a + 1] - extent[2 * a] + 1;
    textureToIndex[3][a] = -0.5 + extent[2 * a];
  }
  return (volumeMatrix ? ToGlm(volumeMatrix) : glm::dmat4(1.0)) *
    ToGlm(image->GetIndexToPhysicalMatrix()) * textureToIndex;
}

void vtkDOSliceGeometry::SetFrameBox(const double box[6])
{
  std::copy(box, box + 6, this->FrameBox.begin());
  this->UseFrameBox = true;
}

void vtkDOSliceGeometry::ClampToCroppingRegions(Vec3& reachMin, Vec3& reachMax) const
{
  // The bounds of the visible cropping regions.
  const std::array<double, 6> crop = this->CroppingPlanesToTexture(this->CroppingPlanes.data());
  Vec3 regionMin(std::numeric_limits<double>::max());
  Vec3 regionMax(-std::numeric_limits<double>::max());
  for (int r = 0; r < 27; ++r)
  {
    if (!((this->CroppingFlags >> r) & 1))
    {
      continue;
    }
    for (int a = 0, band = r; a < 3; ++a, band /= 3)
    {
      const double c0 = std::min(crop[2 * a], crop[2 * a + 1]);
      const double c1 = std::max(crop[2 * a], crop[2 * a + 1]);
      const int b = band % 3;
      regionMin[a] = std::min(regionMin[a], b == 0 ? this->BoxMin[a] : (b == 1 ? c0 : c1));
      regionMax[a] = std::max(regionMax[a], b == 0 ? c0 : (b == 1 ? c1 : this->BoxMax[a]));
    }
  }
  reachMin = glm::max(reachMin, regionMin);
  reachMax = glm::min(reachMax, regionMax);
}

bool vtkDOSliceGeometry::Update(vtkImageData* image, vtkMatrix4x4* volumeMatrix, vtkCamera* camera,
  double aspect, const int viewportSize[2], double sampleDistance, int maximumNumberOfSlices,
  int rectAlignment, const double* contentBox, int sliceAlignment)
{
  this->NumberOfSlices = 0;
  this->ViewportSize = { viewportSize[0], viewportSize[1] };
  if (!image || !camera || viewportSize[0] <= 0 || viewportSize[1] <= 0 || !(sampleDistance > 0))
  {
    return false;
  }

  int extent[6];
  image->GetExtent(extent);
  const glm::dvec3 dims(
    extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1);

  // texture -> index (voxel centres at (i + 1/2) / n) -> physical -> world -> eye
  const glm::dmat4 textureToPhysical = TextureToWorld(image, nullptr);
  const glm::dmat4 textureToWorld = TextureToWorld(image, volumeMatrix);
  const glm::dmat4 worldToEye = ToGlm(camera->GetModelViewTransformMatrix());
  const glm::dmat4 textureToEye = worldToEye * textureToWorld;
  this->PhysicalToTexture = glm::inverse(textureToPhysical);
  this->WorldToTexture = glm::inverse(textureToWorld);
  this->EyeToTexture = glm::inverse(textureToEye);
  this->Projection = ToGlm(camera->GetProjectionTransformMatrix(aspect, -1, 1));
  this->Parallel = camera->GetParallelProjection() != 0;
  this->DepthCoefficients = Vec4(
    this->Projection[2][2], this->Projection[3][2], this->Projection[2][3], this->Projection[3][3]);

  // Gradients are covectors: index -> space through the inverse transpose.
  glm::dmat3 indexToTexture(1.0);
  for (int a = 0; a < 3; ++a)
  {
    indexToTexture[a][a] = 1.0 / dims[a];
  }
  this->GradientToEye = glm::transpose(glm::inverse(glm::dmat3(textureToEye) * indexToTexture));
  this->GradientToWorld = glm::transpose(glm::inverse(glm::dmat3(textureToWorld) * indexToTexture));

  for (int a = 0; a < 3; ++a)
  {
    this->BoxMin[a] = this->UseFrameBox ? this->FrameBox[a] : 0.5 / dims[a];
    this->BoxMax[a] = this->UseFrameBox ? this->FrameBox[a + 3] : 1.0 - 0.5 / dims[a];
  }
  this->UseFrameBox = false;

  // Depth range and screen footprint of the box.
  // Where slices must reach: the volume box, cut down to the content box, to
  // the bounds of the visible cropping regions and by the clipping planes.
  Vec3 reachMin = this->BoxMin;
  Vec3 reachMax = this->BoxMax;
  if (contentBox)
  {
    for (int a = 0; a < 3; ++a)
    {
      reachMin[a] = std::max(reachMin[a], contentBox[a]);
      reachMax[a] = std::min(reachMax[a], contentBox[a + 3]);
    }
  }
  if (this->Cropping)
  {
    this->ClampToCroppingRegions(reachMin, reachMax);
  }
  for (int a = 0; a < 3; ++a)
  {
    if (reachMin[a] > reachMax[a])
    {
      return false;
    }
  }
  const std::vector<Vec3> corners = this->CutCorners(reachMin, reachMax);
  this->ClippingPlanes = nullptr;
  if (corners.empty())
  {
    return false;
  }

  double clipping[2];
  camera->GetClippingRange(clipping);
  double dMin = std::numeric_limits<double>::max();
  double dMax = -dMin;
  double px[2] = { dMin, -dMin };
  double py[2] = { dMin, -dMin };
  bool crossesNear = false;
  for (const Vec3& c : corners)
  {
    const glm::dvec4 eye = textureToEye * glm::dvec4(c, 1.0);
    const double d = -eye.z;
    dMin = std::min(dMin, d);
    dMax = std::max(dMax, d);
    const glm::dvec4 clip = this->Projection * eye;
    if (d <= clipping[0] || clip.w <= 0.0)
    {
      crossesNear = true;
      continue;
    }
    const double sx = (clip.x / clip.w + 1.0) * 0.5 * viewportSize[0];
    const double sy = (clip.y / clip.w + 1.0) * 0.5 * viewportSize[1];
    px[0] = std::min(px[0], sx);
    px[1] = std::max(px[1], sx);
    py[0] = std::min(py[0], sy);
    py[1] = std::max(py[1], sy);
  }
  const double start = std::max(dMin, clipping[0]);
  const double end = std::min(dMax, clipping[1]);
  if (!(end > start))
  {
    return false;
  }

  int rect[4] = { 0, 0, viewportSize[0], viewportSize[1] };
  if (!crossesNear)
  {
    const int a = std::max(1, rectAlignment);
    const int x0 = std::max(0, (static_cast<int>(std::floor(px[0])) - 1) / a * a);
    const int x1 = std::min(viewportSize[0], static_cast<int>(std::ceil(px[1])) + 1);
    const int y0 = std::max(0, (static_cast<int>(std::floor(py[0])) - 1) / a * a);
    const int y1 = std::min(viewportSize[1], static_cast<int>(std::ceil(py[1])) + 1);
    if (x1 <= x0 || y1 <= y0)
    {
      return false;
    }
    rect[0] = x0;
    rect[1] = y0;
    rect[2] = x1 - x0;
    rect[3] = y1 - y0;
  }
  this->ScreenRect = { rect[0], rect[1], rect[2], rect[3] };

  // Slab edges sit at whole multiples of the spacing from the eye, so what
  // cuts the range (empty space, clipping, cropping, the near plane) drops
  // slabs without moving the others: skipping leaves the picture alone.
  const double span = end - start;
  double spacing = sampleDistance;
  if (std::ceil(span / spacing) + 1 > maximumNumberOfSlices)
  {
    spacing = span / std::max(1, maximumNumberOfSlices - 1);
  }
  const double step = spacing * std::max(1, sliceAlignment);
  double firstEdge = std::floor(start / step) * step;
  double count = std::ceil((end - firstEdge) / spacing);
  if (count > maximumNumberOfSlices)
  {
    firstEdge = start;
    count = std::ceil(span / spacing);
  }
  this->NumberOfSlices = std::max(1, static_cast<int>(count));
  this->SliceSpacing = spacing;
  this->FirstDepth = firstEdge;
  this->NearDepth = clipping[0];
  return true;
}

void vtkDOSliceGeometry::SetCuts(
  vtkPlaneCollection* clippingPlanes, const double* croppingPlanes, int croppingFlags)
{
  this->ClippingPlanes = clippingPlanes;
  this->Cropping = croppingPlanes != nullptr;
  if (croppingPlanes)
  {
    std::copy(croppingPlanes, croppingPlanes + 6, this->CroppingPlanes.begin());
  }
  this->CroppingFlags = croppingFlags;
}

std::vector<vtkDOSliceGeometry::Vec3> vtkDOSliceGeometry::CutCorners(
  const Vec3& lo, const Vec3& hi) const
{
  std::vector<Vec3> corners;
  const std::vector<Vec4> cuts = this->PlanesToTexture(this->ClippingPlanes);
  if (cuts.empty())
  {
    for (int c = 0; c < 8; ++c)
    {
      corners.emplace_back((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
    }
    return corners;
  }
  // The cut box is convex: its corners are the points where three of its
  // planes meet and that every plane keeps.
  std::vector<Vec4> planes = cuts;
  for (int a = 0; a < 3; ++a)
  {
    Vec4 p(0.0);
    p[a] = 1.0;
    p.w = -lo[a];
    planes.push_back(p);
    p[a] = -1.0;
    p.w = hi[a];
    planes.push_back(p);
  }
  const double tolerance = 1e-9 * (1.0 + glm::length(hi - lo));
  const size_t n = planes.size();
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = i + 1; j < n; ++j)
    {
      for (size_t k = j + 1; k < n; ++k)
      {
        const glm::dmat3 m =
          glm::transpose(glm::dmat3(Vec3(planes[i]), Vec3(planes[j]), Vec3(planes[k])));
        const double det = glm::determinant(m);
        if (std::abs(det) < 1e-12)
        {
          continue;
        }
        const Vec3 x = glm::inverse(m) * Vec3(-planes[i].w, -planes[j].w, -planes[k].w);
        bool kept = true;
        for (const Vec4& p : planes)
        {
          const double scale = glm::length(Vec3(p));
          kept = kept && glm::dot(Vec3(p), x) + p.w >= -tolerance * scale;
        }
        if (kept)
        {
          corners.push_back(x);
        }
      }
    }
  }
  return corners;
}

vtkDOSliceGeometry::Vec3 vtkDOSliceGeometry::EyePointAt(double ndcX, double ndcY, double d) const
{
  // Solve P * (x, y, -d, 1) = w * (ndcX, ndcY, ., 1) for x and y.
  const glm::dmat4& p = this->Projection;
  const double z = -d;
  const double a00 = p[0][0] - ndcX * p[0][3];
  const double a01 = p[1][0] - ndcX * p[1][3];
  const double a10 = p[0][1] - ndcY * p[0][3];
  const double a11 = p[1][1] - ndcY * p[1][3];
  const double b0 = ndcX * (p[2][3] * z + p[3][3]) - (p[2][0] * z + p[3][0]);
  const double b1 = ndcY * (p[2][3] * z + p[3][3]) - (p[2][1] * z + p[3][1]);
  const double det = a00 * a11 - a01 * a10;
  return Vec3((b0 * a11 - a01 * b1) / det, (a00 * b1 - b0 * a10) / det, z);
}

vtkDOSliceGeometry::AffinePatch vtkDOSliceGeometry::GetEyePatch(
  int i, const std::array<double, 4>& pixels) const
{
  const double d = this->GetSliceDepth(i);
  const double x0 = 2.0 * pixels[0] / this->ViewportSize[0] - 1.0;
  const double x1 = 2.0 * pixels[2] / this->ViewportSize[0] - 1.0;
  const double y0 = 2.0 * pixels[1] / this->ViewportSize[1] - 1.0;
  const double y1 = 2.0 * pixels[3] / this->ViewportSize[1] - 1.0;
  const Vec3 c00 = this->EyePointAt(x0, y0, d);
  const Vec3 c10 = this->EyePointAt(x1, y0, d);
  const Vec3 c01 = this->EyePointAt(x0, y1, d);
  return { c00, c10 - c00, c01 - c00 };
}

vtkDOSliceGeometry::AffinePatch vtkDOSliceGeometry::GetTexturePatch(
  int i, const std::array<double, 4>& pixels) const
{
  const AffinePatch eye = this->GetEyePatch(i, pixels);
  const Vec3 o = Vec3(this->EyeToTexture * glm::dvec4(eye.Origin, 1.0));
  const Vec3 u = glm::dmat3(this->EyeToTexture) * eye.U;
  const Vec3 v = glm::dmat3(this->EyeToTexture) * eye.V;
  return { o, u, v };
}

std::vector<unsigned char> vtkDOSliceGeometry::SlicesReached(
  const std::vector<std::array<double, 6>>& boxes) const
{
  std::vector<unsigned char> reached(std::max(0, this->NumberOfSlices), 0);
  const glm::dmat4 textureToEye = glm::inverse(this->EyeToTexture);
  for (const std::array<double, 6>& box : boxes)
  {
    double nearest = VTK_DOUBLE_MAX;
    double farthest = -VTK_DOUBLE_MAX;
    for (int corner = 0; corner < 8; ++corner)
    {
      glm::dvec4 p(1.0);
      for (int a = 0; a < 3; ++a)
      {
        p[a] = box[a + (((corner >> a) & 1) ? 3 : 0)];
      }
      const double depth = -(textureToEye * p).z;
      nearest = std::min(nearest, depth);
      farthest = std::max(farthest, depth);
    }
    // Slab i spans depths [FirstDepth + i ds, FirstDepth + (i + 1) ds].
    const double first = std::floor((nearest - this->FirstDepth) / this->SliceSpacing);
    const double last = std::floor((farthest - this->FirstDepth) / this->SliceSpacing);
    const int i0 = static_cast<int>(std::max(0.0, first));
    const int i1 = static_cast<int>(std::min(static_cast<double>(this->NumberOfSlices) - 1, last));
    for (int i = i0; i <= i1; ++i)
    {
      reached[i] = 1;
    }
  }
  return reached;
}

double vtkDOSliceGeometry::PixelsPerWorldUnit(double depth) const
{
  const glm::dmat4& p = this->Projection;
  const double w = p[2][3] * -depth + p[3][3];
  if (!(w > 0.0))
  {
    return 0.0;
  }
  return p[1][1] / w * 0.5 * this->ViewportSize[1];
}

std::vector<vtkDOSliceGeometry::Vec4> vtkDOSliceGeometry::PlanesToTexture(
  vtkPlaneCollection* planes) const
{
  std::vector<Vec4> out;
  if (!planes)
  {
    return out;
  }
  const glm::dmat4 textureToWorld = glm::inverse(this->WorldToTexture);
  vtkCollectionSimpleIterator it;
  planes->InitTraversal(it);
  while (vtkPlane* plane = planes->GetNextPlane(it))
  {
    double n[3], o[3];
    plane->GetNormal(n);
    plane->GetOrigin(o);
    const Vec4 world(n[0], n[1], n[2], -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]));
    out.push_back(TransformPlane(world, textureToWorld));
  }
  return out;
}

std::array<double, 6> vtkDOSliceGeometry::CroppingPlanesToTexture(const double planes[6]) const
{
  // Cropping planes are axis-aligned in physical coordinates; with the default
  // direction matrix each one is axis-aligned in texture space too.
  std::array<double, 6> out{};
  for (int a = 0; a < 3; ++a)
  {
    for (int side = 0; side < 2; ++side)
    {
      glm::dvec4 p(0.0);
      p[a] = planes[2 * a + side];
      p.w = 1.0;
      out[2 * a + side] = (this->PhysicalToTexture * p)[a];
    }
  }
  return out;
}

void vtkDOSliceGeometry::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSlices: " << this->NumberOfSlices << "\n";
  os << indent << "SliceSpacing: " << this->SliceSpacing << "\n";
  os << indent << "FirstDepth: " << this->FirstDepth << "\n";
  os << indent << "ScreenRect: " << this->ScreenRect[0] << " " << this->ScreenRect[1] << " "
     << this->ScreenRect[2] << " " << this->ScreenRect[3] << "\n";
  os << indent << "ParallelProjection: " << this->Parallel << "\n";
}
