// CPU reference solution of the directional-occlusion model; see
// dovrReferenceRenderer.h for what it computes and docs/shading.md for the
// conventions it shares with the GPU path.
//
// Everything runs in double precision in the volume's index space (voxel
// centres at integer coordinates 0 .. n-1, relative to the extent's first
// index), with ray parameters in world units.
//
// Quadrature (Scene::March): the midpoint rule, with every step cut at the
// faces of the voxel cells (and at the cropping planes). Inside a cell the
// trilinear field is smooth, across a face it has a kink (nearest: a jump at
// the half-integer planes), so a step that straddles a face makes an error
// that depends on where the face falls in the step, and with a fixed grid of
// steps the error does not fall smoothly with h (measured on the soft ball,
// nearest interpolation, occlusion off: halving the view step from 1/64 to
// 1/128 changed the image more than halving it from 1/32 to 1/64). Each piece
// between faces gets equal steps of at most ViewStep (ShadowStep); with linear
// interpolation the change then falls like h^2 (view step 1/32 .. 1/256 on the
// ball: RMSE 1e-4, 2e-5, 1e-5, 4e-6 from level to level).
//
// Exact empty-space skipping: the volume is cut into blocks of 4^3 cells; a
// block whose scalar range reaches no table entry of non-zero opacity is passed
// over (all its samples would be 0), so the result is the one of a loop over
// every step.
//
// Threads take interleaved rows; each writes only its own pixels.

#include "dovrReferenceRenderer.h"

#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <unistd.h> // getpid

namespace dovr
{
namespace
{
// Bump when the algorithm changes what it computes: old cache entries then miss.
const char* const AlgorithmVersion = "dovrReferenceRenderer 2";
// Hashed only with Shade on: unshaded references stay valid. 2: Phong (r.v)
// specular, positional and spot lights, one-sided lighting, the one headlight
// a point at the camera.
const char* const ShadingVersion = "shading 2";

constexpr int TableSize = 65536;                  // entries of the scalar and gradient tables
constexpr int BlockSize = 4;                      // cells per empty-space block along each axis
constexpr int MaximumLights = 6;                  // as the GPU path
constexpr double OpacityGradientThreshold = 1e-4; // as the GPU path (opacity per voxel)
constexpr double OpacityMax = 0.999999;           // as the GPU path's slabOpacity()
constexpr double StopTransmittance = 1e-7;
constexpr double StopShadowDepth = 30.0;

using Vec3 = std::array<double, 3>;

inline Vec3 Add(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 Scale(const Vec3& a, double s)
{
  return { a[0] * s, a[1] * s, a[2] * s };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double Length(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
inline Vec3 Normalized(const Vec3& a)
{
  const double l = Length(a);
  return l > 0.0 ? Scale(a, 1.0 / l) : a;
}

/// Affine map y = L x + t, L row-major.
struct Affine
{
  double L[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  Vec3 T = { 0, 0, 0 };

  Vec3 Point(const Vec3& x) const
  {
    return { L[0][0] * x[0] + L[0][1] * x[1] + L[0][2] * x[2] + T[0],
      L[1][0] * x[0] + L[1][1] * x[1] + L[1][2] * x[2] + T[1],
      L[2][0] * x[0] + L[2][1] * x[1] + L[2][2] * x[2] + T[2] };
  }
  Vec3 Vector(const Vec3& x) const
  {
    return { L[0][0] * x[0] + L[0][1] * x[1] + L[0][2] * x[2],
      L[1][0] * x[0] + L[1][1] * x[1] + L[1][2] * x[2],
      L[2][0] * x[0] + L[2][1] * x[1] + L[2][2] * x[2] };
  }
};

Affine FromMatrix(const vtkMatrix4x4* m)
{
  Affine a;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      a.L[r][c] = m->GetElement(r, c);
    }
    a.T[r] = m->GetElement(r, 3);
  }
  return a;
}

/// Half-space kept where dot(N, p) + D >= 0 (index space).
struct HalfSpace
{
  Vec3 N;
  double D;
};

/// Narrows [lo, hi] to the t where f0 + t df >= 0.
inline void KeepNonNegative(double f0, double df, double& lo, double& hi)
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
    hi = -std::numeric_limits<double>::infinity();
  }
}

/// Directions of equal solid angle on a cone around an axis: cos/sin of the
/// polar angle and of the azimuth (golden-angle spiral), one entry for a
/// half-angle of 0.
struct ConeTable
{
  std::vector<double> CosA, SinA, CosP, SinP;

  void Build(double halfAngleDegrees, int directions)
  {
    const int k = halfAngleDegrees > 0.0 ? directions : 1;
    const double cosTheta = std::cos(vtkMath::RadiansFromDegrees(halfAngleDegrees));
    const double golden = vtkMath::Pi() * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < k; ++i)
    {
      const double ca = halfAngleDegrees > 0.0 ? 1.0 - (1.0 - cosTheta) * (i + 0.5) / k : 1.0;
      const double phi = i * golden;
      this->CosA.push_back(ca);
      this->SinA.push_back(std::sqrt(std::max(0.0, 1.0 - ca * ca)));
      this->CosP.push_back(std::cos(phi));
      this->SinP.push_back(std::sin(phi));
    }
  }
};

struct LightDir
{
  Vec3 Direction; // world, unit, toward the light (a directional light's)
  Vec3 Color;     // diffuse colour times intensity
  Vec3 Specular;  // specular colour times intensity
  bool Positional = false;
  Vec3 Position;        // world (positional)
  Vec3 Attenuation;     // constant, linear, quadratic (positional)
  double CosCone = -2;  // spot cone's cosine; -2: no cone (ConeAngle > 90)
  double Exponent = 1;  // spot exponent
  bool Shadows = false; // casts occlusion (ReferenceSettings::ShadowingLights)
  bool AtEye = false;   // a headlight: its occlusion is the eye cone's
  Vec3 ShadowDirection; // toward the light for its occlusion (positional: from the volume's centre)
};

/// Everything a render reads, gathered once; read-only while rendering.
struct Scene
{
  // Volume
  int Dims[3] = { 0, 0, 0 };
  // Scalars, x fastest: as floats when every value is one (half the memory
  // traffic), else as doubles.
  std::vector<float> ScalarsF;
  std::vector<double> ScalarsD;
  double Range[2] = { 0, 1 }; // data range (table span; upper end +1 if constant)
  bool Nearest = false;
  Affine IndexToWorld;
  Affine WorldToIndex;
  double GradientToWorld[3][3];      // inverse transpose of IndexToWorld.L
  std::vector<HalfSpace> ClipPlanes; // index space
  bool Cropping = false;
  double CropPlanes[6] = { 0, 0, 0, 0, 0, 0 }; // index space
  int CropFlags = 0;

  // Tables over Range (scalar) and the gradient TF's range.
  double TableScale = 0.0;     // table coordinate = (s - Range[0]) * TableScale
  std::vector<double> Opacity; // scalar opacity TF, clamped to [0, 1]
  std::vector<double> Sigma;   // -ln(1 - min(a, OpacityMax)) / d0, per world unit
  std::vector<double> Color;   // RGB
  double UnitDistance = 1.0;   // d0
  bool GradientOpacity = false;
  double GradientRange[2] = { 0, 1 };
  double GradientScale = 0.0;
  std::vector<double> GradientTable;

  // Empty-space blocks
  int Blocks[3] = { 0, 0, 0 };
  std::vector<uint8_t> Occupied;

  // Shading
  bool Shade = false;
  double Ambient = 0, Diffuse = 0, Specular = 0, SpecularPower = 1;
  double GradientThreshold = 0;
  bool TwoSidedLighting = true;
  bool NormalFromOpacity = false; // vtkVolumeMapper::ComputeNormalFromOpacity
  std::vector<LightDir> Lights;

  // Camera
  double ViewProjectionInverse[16];
  bool Parallel = false;
  Vec3 CameraPosition = { 0, 0, 0 };
  Vec3 TowardViewer = { 0, 0, 1 };     // parallel only: -direction of projection
  HalfSpace Near = { { 0, 0, 0 }, 0 }; // index space: depth >= near
  HalfSpace Far = { { 0, 0, 0 }, 0 };  // index space: depth <= far

  int Width = 0, Height = 0;
  ReferenceSettings Settings;
  ConeTable EyeCone;         // around the direction toward the viewer
  ConeTable LightCone;       // around the direction toward a shadowing light
  bool LightsShadow = false; // some light casts occlusion

  template<typename T>
  double SampleT(const T* data, const Vec3& p) const;
  double Sample(const Vec3& p) const
  {
    return this->ScalarsF.empty() ? this->SampleT(this->ScalarsD.data(), p)
                                  : this->SampleT(this->ScalarsF.data(), p);
  }
  double Voxel(size_t i) const
  {
    return this->ScalarsF.empty() ? this->ScalarsD[i] : static_cast<double>(this->ScalarsF[i]);
  }
  bool InsideCropping(const Vec3& p) const;
  int BlockIndex(const Vec3& p) const;
  double BlockExit(const Vec3& p, const Vec3& dp) const;
  template<typename F>
  void March(const Vec3& p0, const Vec3& dp, double lo, double hi, double h, F&& sample) const;
  Vec3 IndexGradient(const Vec3& p) const;
  Vec3 OpacityGradient(const Vec3& p) const;
  double ScalarOpacity(double s) const;
  double Extinction(const Vec3& p, double* rgb, Vec3* gradient) const;
  void Interval(const Vec3& p0, const Vec3& dp, bool shadow, double& lo, double& hi) const;
  double Transmittance(const Vec3& p0, const Vec3& direction) const;
  double ConeMean(const Vec3& p, const Vec3& axis, const ConeTable& cone) const;
  double Visibility(const Vec3& p, const Vec3& world) const;
  Vec3 TowardLight(const LightDir& l, const Vec3& x) const;
  void Emission(const double c[3], const Vec3& g, const Vec3& p, const Vec3& x, double E[3]) const;
  void ShadeSample(const double c[3], const Vec3& g, const Vec3& x, const double* lightV,
    double ambientV, double E[3]) const;
  void RenderPixel(int x, int y, float* out) const;
};

template<typename T>
double Scene::SampleT(const T* data, const Vec3& p) const
{
  const int nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
  if (this->Nearest)
  {
    const int i = std::clamp(static_cast<int>(std::floor(p[0] + 0.5)), 0, nx - 1);
    const int j = std::clamp(static_cast<int>(std::floor(p[1] + 0.5)), 0, ny - 1);
    const int k = std::clamp(static_cast<int>(std::floor(p[2] + 0.5)), 0, nz - 1);
    return data[(static_cast<size_t>(k) * ny + j) * nx + i];
  }
  // Clamp to the box first: what the GPU's clamp-to-edge texture gives.
  const double x = std::clamp(p[0], 0.0, nx - 1.0);
  const double y = std::clamp(p[1], 0.0, ny - 1.0);
  const double z = std::clamp(p[2], 0.0, nz - 1.0);
  const int i = std::min(static_cast<int>(x), nx - 2);
  const int j = std::min(static_cast<int>(y), ny - 2);
  const int k = std::min(static_cast<int>(z), nz - 2);
  const double fx = x - i, fy = y - j, fz = z - k;
  const size_t sx = 1, sy = nx, sz = static_cast<size_t>(nx) * ny;
  const T* v = data + (static_cast<size_t>(k) * ny + j) * nx + i;
  const double v000 = v[0], v100 = v[sx], v010 = v[sy], v110 = v[sy + sx];
  const double v001 = v[sz], v101 = v[sz + sx], v011 = v[sz + sy], v111 = v[sz + sy + sx];
  const double c00 = v000 + fx * (v100 - v000);
  const double c10 = v010 + fx * (v110 - v010);
  const double c01 = v001 + fx * (v101 - v001);
  const double c11 = v011 + fx * (v111 - v011);
  const double c0 = c00 + fy * (c10 - c00);
  const double c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

// Box and clipping planes are convex: callers keep their ray parameters inside
// them (Interval), so only cropping, which is not, is tested per sample.
bool Scene::InsideCropping(const Vec3& p) const
{
  int region = 0;
  int stride = 1;
  for (int a = 0; a < 3; ++a)
  {
    const int band =
      p[a] < this->CropPlanes[2 * a] ? 0 : (p[a] > this->CropPlanes[2 * a + 1] ? 2 : 1);
    region += band * stride;
    stride *= 3;
  }
  return ((this->CropFlags >> region) & 1) != 0;
}

inline int BlockOf(double p, int blocks)
{
  // p >= 0 but for rounding: truncation is the floor there.
  return std::clamp(static_cast<int>(p * (1.0 / BlockSize)), 0, blocks - 1);
}

int Scene::BlockIndex(const Vec3& p) const
{
  const int bi = BlockOf(p[0], this->Blocks[0]);
  const int bj = BlockOf(p[1], this->Blocks[1]);
  const int bk = BlockOf(p[2], this->Blocks[2]);
  return (bk * this->Blocks[1] + bj) * this->Blocks[0] + bi;
}

/// Ray parameter (from p, along dp per unit) at which the ray leaves p's block.
double Scene::BlockExit(const Vec3& p, const Vec3& dp) const
{
  double t = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    const int b = BlockOf(p[a], this->Blocks[a]);
    if (dp[a] > 0.0)
    {
      t = std::min(t, ((b + 1.0) * BlockSize - p[a]) / dp[a]);
    }
    else if (dp[a] < 0.0)
    {
      t = std::min(t, (b * static_cast<double>(BlockSize) - p[a]) / dp[a]);
    }
  }
  return std::max(t, 0.0);
}

/**
 * The first t after `t` where p0 + t dp crosses a plane of constant
 * coordinate `axis` at offset + integer, or infinity.
 */
inline double NextCrossing(const Vec3& p0, const Vec3& dp, int axis, double offset, double t)
{
  if (dp[axis] == 0.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double inv = 1.0 / dp[axis];
  // Crossings closer than 1e-9 voxel count as the current position.
  const double minimum = t + 1e-9 * std::abs(inv);
  const double c = p0[axis] + t * dp[axis] - offset;
  double k = dp[axis] > 0.0 ? std::floor(c) + 1.0 : std::ceil(c) - 1.0;
  double tb = (k + offset - p0[axis]) * inv;
  if (tb <= minimum)
  {
    k += dp[axis] > 0.0 ? 1.0 : -1.0;
    tb = (k + offset - p0[axis]) * inv;
  }
  return tb;
}

/**
 * Midpoint rule over [lo, hi] along p0 + t dp (t in world units). The
 * interval is cut where the sampled field has a kink or a jump: the faces of
 * the voxel cells (integer coordinates; half-integers with nearest
 * interpolation) and the cropping planes; each piece is split into equal
 * steps of at most h, and sample(q, t, length) is called at each step's
 * midpoint (index position q) until it returns false. Pieces inside empty
 * blocks are passed over: their samples would all be 0.
 */
template<typename F>
void Scene::March(const Vec3& p0, const Vec3& dp, double lo, double hi, double h, F&& sample) const
{
  const double offset = this->Nearest ? 0.5 : 0.0;
  double cell[3];   // next cell-face crossing per axis
  double stride[3]; // distance between successive crossings per axis
  auto restart = [&](double t)
  {
    for (int a = 0; a < 3; ++a)
    {
      cell[a] = NextCrossing(p0, dp, a, offset, t);
      stride[a] = dp[a] != 0.0 ? std::abs(1.0 / dp[a]) : 0.0;
    }
  };
  // Cropping-plane crossings inside (lo, hi), in order.
  double crops[6];
  int cropCount = 0, cropNext = 0;
  if (this->Cropping)
  {
    for (int a = 0; a < 3; ++a)
    {
      for (int side = 0; side < 2 && dp[a] != 0.0; ++side)
      {
        const double tc = (this->CropPlanes[2 * a + side] - p0[a]) / dp[a];
        if (tc > lo && tc < hi)
        {
          int i = cropCount++; // insertion, in order
          for (; i > 0 && crops[i - 1] > tc; --i)
          {
            crops[i] = crops[i - 1];
          }
          crops[i] = tc;
        }
      }
    }
  }
  restart(lo);
  int lastBlock = -1;
  bool lastEmpty = false;
  double t = lo;
  while (t < hi)
  {
    double end = std::min({ hi, cell[0], cell[1], cell[2] });
    if (cropNext < cropCount)
    {
      end = std::min(end, crops[cropNext]);
    }
    const double middle = 0.5 * (t + end);
    const Vec3 q = Add(p0, Scale(dp, middle));
    const int block = this->BlockIndex(q);
    if (block != lastBlock)
    {
      lastBlock = block;
      lastEmpty = !this->Occupied[block];
    }
    bool jumped = false;
    if (lastEmpty)
    {
      const double exit = middle + this->BlockExit(q, dp);
      if (exit > end)
      {
        end = exit;
        jumped = true;
      }
    }
    else
    {
      const double span = end - t;
      const long long n = std::max(1LL, static_cast<long long>(std::ceil(span / h - 1e-9)));
      const double length = span / static_cast<double>(n);
      for (long long i = 0; i < n; ++i)
      {
        const double mid = t + (i + 0.5) * length;
        if (!sample(Add(p0, Scale(dp, mid)), mid, length))
        {
          return;
        }
      }
    }
    t = end;
    if (jumped)
    {
      restart(t);
    }
    else
    {
      for (int a = 0; a < 3; ++a)
      {
        while (cell[a] <= t + 1e-9 * stride[a])
        {
          cell[a] += stride[a];
        }
      }
    }
    while (cropNext < cropCount && crops[cropNext] <= t)
    {
      ++cropNext;
    }
  }
}

/// Central differences of f over one voxel along each index axis at p.
template<typename F>
Vec3 CentralDifferences(const Vec3& p, F f)
{
  Vec3 g;
  for (int a = 0; a < 3; ++a)
  {
    Vec3 q0 = p, q1 = p;
    q0[a] -= 1.0;
    q1[a] += 1.0;
    g[a] = 0.5 * (f(q1) - f(q0));
  }
  return g;
}

Vec3 Scene::IndexGradient(const Vec3& p) const
{
  return CentralDifferences(p, [this](const Vec3& q) { return this->Sample(q); });
}

double Scene::ScalarOpacity(double s) const
{
  const double u = std::clamp((s - this->Range[0]) * this->TableScale, 0.0, TableSize - 1.0);
  const int i = std::min(static_cast<int>(u), TableSize - 2);
  return this->Opacity[i] + (u - i) * (this->Opacity[i + 1] - this->Opacity[i]);
}

Vec3 Scene::OpacityGradient(const Vec3& p) const
{
  return CentralDifferences(
    p, [this](const Vec3& q) { return this->ScalarOpacity(this->Sample(q)); });
}

inline Vec3 ApplyRows(const double m[3][3], const Vec3& v)
{
  return { m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
    m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
    m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2] };
}

/**
 * Extinction (per world unit) at index position p (inside the box and the
 * clipping planes); 0 where cropped away. With `rgb`, also the colour; with `gradient`, the index-space
 * gradient (computed only where the scalar opacity is above 0).
 */
double Scene::Extinction(const Vec3& p, double* rgb, Vec3* gradient) const
{
  if (this->Cropping && !this->InsideCropping(p))
  {
    return 0.0;
  }
  const double s = this->Sample(p);
  const double u = std::clamp((s - this->Range[0]) * this->TableScale, 0.0, TableSize - 1.0);
  const int i = std::min(static_cast<int>(u), TableSize - 2);
  const double f = u - i;
  double sigma = this->Sigma[i] + f * (this->Sigma[i + 1] - this->Sigma[i]);
  if (!(sigma > 0.0))
  {
    return 0.0;
  }
  if (this->GradientOpacity || gradient)
  {
    const Vec3 g = this->IndexGradient(p);
    if (gradient)
    {
      *gradient = g;
    }
    if (this->GradientOpacity)
    {
      // a = ScalarOpacityTF(s) * GradientOpacityTF(|grad s|), then to extinction.
      const double m = Length(ApplyRows(this->GradientToWorld, g));
      const double v =
        std::clamp((m - this->GradientRange[0]) * this->GradientScale, 0.0, TableSize - 1.0);
      const int gi = std::min(static_cast<int>(v), TableSize - 2);
      const double gf = v - gi;
      const double go =
        this->GradientTable[gi] + gf * (this->GradientTable[gi + 1] - this->GradientTable[gi]);
      const double a = (this->Opacity[i] + f * (this->Opacity[i + 1] - this->Opacity[i])) * go;
      sigma = -std::log1p(-std::min(a, OpacityMax)) / this->UnitDistance;
      if (!(sigma > 0.0))
      {
        return 0.0;
      }
    }
  }
  if (rgb)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = this->Color[3 * i + c] + f * (this->Color[3 * (i + 1) + c] - this->Color[3 * i + c]);
    }
  }
  return sigma;
}

/// Narrows [lo, hi] (ray parameter, world units) to the box, the clipping planes and, for
/// shadow rays, the camera's clipping range.
void Scene::Interval(const Vec3& p0, const Vec3& dp, bool shadow, double& lo, double& hi) const
{
  for (int a = 0; a < 3; ++a)
  {
    KeepNonNegative(p0[a], dp[a], lo, hi);
    KeepNonNegative(this->Dims[a] - 1.0 - p0[a], -dp[a], lo, hi);
  }
  for (const HalfSpace& h : this->ClipPlanes)
  {
    KeepNonNegative(Dot(h.N, p0) + h.D, Dot(h.N, dp), lo, hi);
  }
  if (shadow)
  {
    KeepNonNegative(Dot(this->Near.N, p0) + this->Near.D, Dot(this->Near.N, dp), lo, hi);
    KeepNonNegative(Dot(this->Far.N, p0) + this->Far.D, Dot(this->Far.N, dp), lo, hi);
  }
}

/// exp(-optical depth) from index position p0 along the world direction until the ray
/// leaves the box, a clipping plane or the clipping range; steps of at most ShadowStep.
double Scene::Transmittance(const Vec3& p0, const Vec3& direction) const
{
  const Vec3 dp = this->WorldToIndex.Vector(direction);
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  this->Interval(p0, dp, true, lo, hi);
  if (!(hi > lo))
  {
    return 1.0;
  }
  double tau = 0.0;
  this->March(p0, dp, lo, hi, this->Settings.ShadowStep,
    [this, &tau](const Vec3& q, double, double length)
    {
      tau += this->Extinction(q, nullptr, nullptr) * length;
      return tau <= StopShadowDepth;
    });
  return std::exp(-tau);
}

/// Mean transmittance from index position p over the cone's directions around axis (world).
double Scene::ConeMean(const Vec3& p, const Vec3& axis, const ConeTable& cone) const
{
  const size_t k = cone.CosA.size();
  if (k == 1 && cone.SinA[0] == 0.0)
  {
    return this->Transmittance(p, axis);
  }
  // Orthonormal frame around the axis (Duff et al. 2017).
  const double sign = std::copysign(1.0, axis[2]);
  const double a = -1.0 / (sign + axis[2]);
  const double b = axis[0] * axis[1] * a;
  const Vec3 b1 = { 1.0 + sign * axis[0] * axis[0] * a, sign * b, -sign * axis[0] };
  const Vec3 b2 = { b, sign + axis[1] * axis[1] * a, -axis[1] };
  double sum = 0.0;
  for (size_t i = 0; i < k; ++i)
  {
    const Vec3 w = Add(Scale(axis, cone.CosA[i]),
      Add(Scale(b1, cone.SinA[i] * cone.CosP[i]), Scale(b2, cone.SinA[i] * cone.SinP[i])));
    sum += this->Transmittance(p, w);
  }
  return sum / static_cast<double>(k);
}

/// V at index position p (world x): the eye cone's mean transmittance.
double Scene::Visibility(const Vec3& p, const Vec3& x) const
{
  const Vec3 axis = this->Parallel ? this->TowardViewer : Normalized(Sub(this->CameraPosition, x));
  return this->ConeMean(p, axis, this->EyeCone);
}

/// Unit direction toward light l from world position x, for its occlusion:
/// the eye cone's axis for a headlight, else the light's shadow direction (a
/// positional light's seen from the volume's centre, docs/lights.md).
Vec3 Scene::TowardLight(const LightDir& l, const Vec3& x) const
{
  if (l.AtEye)
  {
    return this->Parallel ? this->TowardViewer : Normalized(Sub(this->CameraPosition, x));
  }
  return l.ShadowDirection;
}

/// Emission with Shade on (docs/shading.md, docs/lights.md): ambient times
/// ambientV, plus each light's diffuse and Phong specular where the normal
/// (-gradient, turned toward the viewer with two-sided lighting) faces it,
/// times lightV of that light; positional lights attenuated and cut to their
/// spot cone.
void Scene::ShadeSample(const double c[3], const Vec3& g, const Vec3& x, const double* lightV,
  double ambientV, double E[3]) const
{
  for (int i = 0; i < 3; ++i)
  {
    E[i] = ambientV * this->Ambient * c[i];
  }
  // The threshold is in the gradient's units: scalars', or opacity's.
  if (Length(g) > (this->NormalFromOpacity ? OpacityGradientThreshold : this->GradientThreshold))
  {
    Vec3 n = Scale(Normalized(ApplyRows(this->GradientToWorld, g)), -1.0);
    const Vec3 v = this->Parallel ? this->TowardViewer : Normalized(Sub(this->CameraPosition, x));
    if (this->TwoSidedLighting && Dot(n, v) < 0.0)
    {
      n = Scale(n, -1.0);
    }
    for (size_t li = 0; li < this->Lights.size(); ++li)
    {
      const LightDir& l = this->Lights[li];
      Vec3 toLight = l.Direction;
      double attenuation = lightV[li];
      if (l.Positional)
      {
        const Vec3 d = Sub(l.Position, x);
        const double distance = Length(d);
        toLight = distance > 0.0 ? Scale(d, 1.0 / distance) : l.Direction;
        attenuation *= 1.0 /
          std::max(
            l.Attenuation[0] + distance * (l.Attenuation[1] + distance * l.Attenuation[2]), 1e-30);
        if (l.CosCone > -1.5)
        {
          const double coneDot = Dot(toLight, l.Direction); // both toward the light
          attenuation =
            coneDot >= l.CosCone ? attenuation * std::pow(std::max(coneDot, 0.0), l.Exponent) : 0.0;
        }
      }
      const double nDotL = Dot(n, toLight);
      if (nDotL > 0.0 && attenuation > 0.0)
      {
        const Vec3 r = Sub(Scale(n, 2.0 * nDotL), toLight);
        const double spec =
          this->Specular * std::pow(std::max(Dot(r, v), 0.0), this->SpecularPower);
        for (int i = 0; i < 3; ++i)
        {
          E[i] += attenuation * (l.Color[i] * this->Diffuse * nDotL * c[i] + l.Specular[i] * spec);
        }
      }
    }
  }
}

/// The occluded emission E of a sample (index p, world x) of colour c and
/// gradient g (docs/lights.md): with no shadowing light, V_eye times the
/// unoccluded emission (docs/model.md (17)); with shadowing lights, the eye
/// cone's V stays on the ambient term (and on the lights that cast none),
/// each shadowing light's V on its own terms, and without Shade
/// E = c * sum over the shadowing lights of colour * intensity * V.
void Scene::Emission(
  const double c[3], const Vec3& g, const Vec3& p, const Vec3& x, double E[3]) const
{
  const bool occlusion = this->Settings.Occlusion;
  const double eyeV = occlusion ? this->Visibility(p, x) : 1.0;
  double lightV[MaximumLights];
  for (size_t li = 0; li < this->Lights.size(); ++li)
  {
    const LightDir& l = this->Lights[li];
    // A headlight's light is at the eye: its occlusion is the eye cone's.
    lightV[li] = occlusion && l.Shadows && !l.AtEye
      ? this->ConeMean(p, this->TowardLight(l, x), this->LightCone)
      : eyeV;
  }
  if (this->Shade)
  {
    this->ShadeSample(
      c, this->NormalFromOpacity ? this->OpacityGradient(p) : g, x, lightV, eyeV, E);
    return;
  }
  if (!this->LightsShadow)
  {
    for (int i = 0; i < 3; ++i)
    {
      E[i] = eyeV * c[i];
    }
    return;
  }
  E[0] = E[1] = E[2] = 0.0;
  for (size_t li = 0; li < this->Lights.size(); ++li)
  {
    if (this->Lights[li].Shadows)
    {
      for (int i = 0; i < 3; ++i)
      {
        E[i] += this->Lights[li].Color[i] * lightV[li] * c[i];
      }
    }
  }
}

void Scene::RenderPixel(int px, int py, float* out) const
{
  out[0] = out[1] = out[2] = out[3] = 0.0f;
  const double ndc[2] = { 2.0 * (px + 0.5) / this->Width - 1.0,
    2.0 * (py + 0.5) / this->Height - 1.0 };
  Vec3 ends[2];
  for (int e = 0; e < 2; ++e)
  {
    const double in[4] = { ndc[0], ndc[1], e == 0 ? -1.0 : 1.0, 1.0 };
    double o[4];
    vtkMatrix4x4::MultiplyPoint(this->ViewProjectionInverse, in, o);
    ends[e] = { o[0] / o[3], o[1] / o[3], o[2] / o[3] };
  }
  // The segment from the near to the far plane: the camera's clipping range.
  const Vec3 d = Sub(ends[1], ends[0]);
  const double length = Length(d);
  if (!(length > 0.0))
  {
    return;
  }
  const Vec3 w = Scale(d, 1.0 / length);
  const Vec3 p0 = this->WorldToIndex.Point(ends[0]);
  const Vec3 dp = this->WorldToIndex.Vector(w);
  double lo = 0.0, hi = length;
  this->Interval(p0, dp, false, lo, hi);
  if (!(hi > lo))
  {
    return;
  }

  double T = 1.0;
  double C[3] = { 0.0, 0.0, 0.0 };
  this->March(p0, dp, lo, hi, this->Settings.ViewStep,
    [&](const Vec3& q, double mid, double len)
    {
      double c[3];
      Vec3 g;
      const double sigma = this->Extinction(q, c, this->Shade ? &g : nullptr);
      if (!(sigma > 0.0))
      {
        return true;
      }
      const double alpha = -std::expm1(-sigma * len);
      const Vec3 x = Add(ends[0], Scale(w, mid));
      double E[3];
      this->Emission(c, g, q, x, E);
      const double weight = T * alpha;
      for (int i = 0; i < 3; ++i)
      {
        C[i] += weight * E[i];
      }
      T *= 1.0 - alpha;
      return T >= StopTransmittance;
    });
  for (int i = 0; i < 3; ++i)
  {
    out[i] = static_cast<float>(C[i]);
  }
  out[3] = static_cast<float>(1.0 - T);
}

//------------------------------------------------------------------------------
// Gathering the inputs

/// FNV-1a, 64 bits.
struct Hasher
{
  uint64_t State = 1469598103934665603ull;

  void Bytes(const void* data, size_t n)
  {
    const unsigned char* b = static_cast<const unsigned char*>(data);
    uint64_t h = this->State;
    for (size_t i = 0; i < n; ++i)
    {
      h ^= b[i];
      h *= 1099511628211ull;
    }
    this->State = h;
  }
  void Double(double v)
  {
    if (v == 0.0)
    {
      v = 0.0; // -0 and +0 hash alike
    }
    this->Bytes(&v, sizeof v);
  }
  void Doubles(const double* v, size_t n)
  {
    for (size_t i = 0; i < n; ++i)
    {
      this->Double(v[i]);
    }
  }
  void Int(long long v) { this->Bytes(&v, sizeof v); }
  void String(const std::string& s)
  {
    this->Int(static_cast<long long>(s.size()));
    this->Bytes(s.data(), s.size());
  }
  std::string Hex() const
  {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(this->State));
    return text;
  }
};

bool Fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}

bool Invert3(const double m[3][3], double out[3][3])
{
  double a[3][3];
  std::memcpy(a, m, sizeof a);
  const double det = vtkMath::Determinant3x3(a);
  if (!(std::abs(det) > 0.0) || !std::isfinite(det))
  {
    return false;
  }
  vtkMath::Invert3x3(a, out);
  return true;
}

/**
 * Reads every input of a render into `scene` and, with `hasher`, hashes
 * them (the raw inputs and the tables built from them).
 */
bool Prepare(vtkRenderer* renderer, vtkVolume* volume, int width, int height,
  const ReferenceSettings& settings, Scene& scene, Hasher* hasher, std::string* error)
{
  if (!renderer || !volume)
  {
    return Fail(error, "no renderer or no volume");
  }
  if (width <= 0 || height <= 0)
  {
    return Fail(error, "image size must be positive");
  }
  if (!(settings.ViewStep > 0.0) || !std::isfinite(settings.ViewStep))
  {
    return Fail(error, "ViewStep must be positive");
  }
  if (settings.Occlusion)
  {
    if (!(settings.ShadowStep > 0.0) || !std::isfinite(settings.ShadowStep))
    {
      return Fail(error, "ShadowStep must be positive");
    }
    if (settings.Directions < 1)
    {
      return Fail(error, "Directions must be at least 1");
    }
    if (!(settings.ConeAngle >= 0.0 && settings.ConeAngle < 90.0))
    {
      return Fail(error, "ConeAngle must be in [0, 90) degrees");
    }
  }
  vtkVolumeMapper* mapper = vtkVolumeMapper::SafeDownCast(volume->GetMapper());
  if (!mapper)
  {
    return Fail(error, "the volume has no vtkVolumeMapper");
  }
  if (vtkAlgorithm* producer = mapper->GetInputAlgorithm())
  {
    producer->Update();
  }
  vtkImageData* image = vtkImageData::SafeDownCast(mapper->GetInput());
  if (!image)
  {
    return Fail(error, "the mapper's input is not a vtkImageData");
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    return Fail(error, "the image has no point scalars");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    return Fail(error, "the point scalars must have one component");
  }
  vtkVolumeProperty* property = volume->GetProperty();
  if (!property)
  {
    return Fail(error, "the volume has no property");
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  if (!camera)
  {
    return Fail(error, "the renderer has no camera");
  }

  scene.Settings = settings;
  scene.Width = width;
  scene.Height = height;

  // Volume and its placement.
  int extent[6];
  image->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    scene.Dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    if (scene.Dims[a] < 2)
    {
      return Fail(error, "the image needs at least 2 samples along every axis");
    }
  }
  const vtkIdType count = static_cast<vtkIdType>(scene.Dims[0]) * scene.Dims[1] * scene.Dims[2];
  if (scalars->GetNumberOfTuples() != count)
  {
    return Fail(error, "the scalars do not match the image's extent");
  }
  {
    std::vector<double> values(static_cast<size_t>(count));
    bool floats = true;
    for (vtkIdType i = 0; i < count; ++i)
    {
      values[i] = scalars->GetComponent(i, 0);
      floats = floats && static_cast<double>(static_cast<float>(values[i])) == values[i];
    }
    if (floats)
    {
      scene.ScalarsF.assign(values.begin(), values.end());
    }
    else
    {
      scene.ScalarsD = std::move(values);
    }
  }
  scalars->GetRange(scene.Range, 0);
  if (!std::isfinite(scene.Range[0]) || !std::isfinite(scene.Range[1]))
  {
    return Fail(error, "the scalars are not finite");
  }
  const double dataRange[2] = { scene.Range[0], scene.Range[1] };
  if (!(scene.Range[1] > scene.Range[0]))
  {
    scene.Range[1] = scene.Range[0] + 1.0;
  }

  vtkNew<vtkMatrix4x4> localToPhysical;
  {
    vtkNew<vtkMatrix4x4> shift;
    for (int a = 0; a < 3; ++a)
    {
      shift->SetElement(a, 3, extent[2 * a]);
    }
    vtkMatrix4x4::Multiply4x4(image->GetIndexToPhysicalMatrix(), shift, localToPhysical);
  }
  vtkNew<vtkMatrix4x4> volumeMatrix;
  volumeMatrix->DeepCopy(volume->GetMatrix());
  vtkNew<vtkMatrix4x4> indexToWorld;
  vtkMatrix4x4::Multiply4x4(volumeMatrix, localToPhysical, indexToWorld);
  scene.IndexToWorld = FromMatrix(indexToWorld);
  {
    double inv[3][3];
    if (!Invert3(scene.IndexToWorld.L, inv))
    {
      return Fail(error, "the index-to-world transform is singular");
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        scene.WorldToIndex.L[r][c] = inv[r][c];
        scene.GradientToWorld[r][c] = inv[c][r]; // inverse transpose
      }
    }
    const Vec3 t = scene.WorldToIndex.Vector(scene.IndexToWorld.T);
    scene.WorldToIndex.T = { -t[0], -t[1], -t[2] };
  }

  // Transfer functions, as tables over the data's range.
  const double r0 = scene.Range[0], r1 = scene.Range[1];
  scene.TableScale = (TableSize - 1.0) / (r1 - r0);
  scene.Color.assign(3 * static_cast<size_t>(TableSize), 0.0);
  const int channels = property->GetColorChannels(0);
  if (channels == 1)
  {
    vtkPiecewiseFunction* gray = property->GetGrayTransferFunction(0);
    std::vector<double> g(TableSize);
    gray->GetTable(r0, r1, TableSize, g.data());
    for (int i = 0; i < TableSize; ++i)
    {
      scene.Color[3 * i] = scene.Color[3 * i + 1] = scene.Color[3 * i + 2] = g[i];
    }
  }
  else
  {
    property->GetRGBTransferFunction(0)->GetTable(r0, r1, TableSize, scene.Color.data());
  }
  vtkPiecewiseFunction* scalarOpacity = property->GetScalarOpacity(0);
  scene.Opacity.resize(TableSize);
  scalarOpacity->GetTable(r0, r1, TableSize, scene.Opacity.data());
  scene.UnitDistance = property->GetScalarOpacityUnitDistance(0);
  if (!(scene.UnitDistance > 0.0))
  {
    return Fail(error, "ScalarOpacityUnitDistance must be positive");
  }
  scene.Sigma.resize(TableSize);
  for (int i = 0; i < TableSize; ++i)
  {
    const double a = std::clamp(scene.Opacity[i], 0.0, 1.0);
    scene.Opacity[i] = a;
    scene.Sigma[i] = -std::log1p(-std::min(a, OpacityMax)) / scene.UnitDistance;
  }
  scene.GradientOpacity = property->GetTransferFunctionMode() == vtkVolumeProperty::TF_1D &&
    property->HasGradientOpacity(0) && !property->GetDisableGradientOpacity(0);
  if (scene.GradientOpacity)
  {
    vtkPiecewiseFunction* gtf = property->GetGradientOpacity(0);
    gtf->GetRange(scene.GradientRange);
    if (!(scene.GradientRange[1] > scene.GradientRange[0]))
    {
      scene.GradientRange[1] = scene.GradientRange[0] + 1.0;
    }
    scene.GradientScale = (TableSize - 1.0) / (scene.GradientRange[1] - scene.GradientRange[0]);
    scene.GradientTable.resize(TableSize);
    gtf->GetTable(
      scene.GradientRange[0], scene.GradientRange[1], TableSize, scene.GradientTable.data());
    for (double& v : scene.GradientTable)
    {
      v = std::clamp(v, 0.0, 1.0);
    }
  }
  scene.Nearest = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;

  // Empty-space blocks: a block is occupied when any table entry its scalar
  // range can reach has opacity > 0.
  {
    std::vector<int> nextNonZero(TableSize + 1, TableSize);
    for (int i = TableSize - 1; i >= 0; --i)
    {
      nextNonZero[i] = scene.Sigma[i] > 0.0 ? i : nextNonZero[i + 1];
    }
    for (int a = 0; a < 3; ++a)
    {
      scene.Blocks[a] = std::max(1, (scene.Dims[a] - 1 + BlockSize - 1) / BlockSize);
    }
    const int nx = scene.Dims[0], ny = scene.Dims[1], nz = scene.Dims[2];
    scene.Occupied.assign(
      static_cast<size_t>(scene.Blocks[0]) * scene.Blocks[1] * scene.Blocks[2], 0);
    size_t b = 0;
    for (int bk = 0; bk < scene.Blocks[2]; ++bk)
    {
      for (int bj = 0; bj < scene.Blocks[1]; ++bj)
      {
        for (int bi = 0; bi < scene.Blocks[0]; ++bi, ++b)
        {
          double lo = std::numeric_limits<double>::max(), hi = -lo;
          for (int k = bk * BlockSize; k <= std::min((bk + 1) * BlockSize, nz - 1); ++k)
          {
            for (int j = bj * BlockSize; j <= std::min((bj + 1) * BlockSize, ny - 1); ++j)
            {
              const size_t row = (static_cast<size_t>(k) * ny + j) * nx;
              for (int i = bi * BlockSize; i <= std::min((bi + 1) * BlockSize, nx - 1); ++i)
              {
                const double v = scene.Voxel(row + i);
                lo = std::min(lo, v);
                hi = std::max(hi, v);
              }
            }
          }
          // One entry of margin on each side against rounding in the interpolation.
          const double u0 = std::clamp((lo - r0) * scene.TableScale, 0.0, TableSize - 1.0);
          const double u1 = std::clamp((hi - r0) * scene.TableScale, 0.0, TableSize - 1.0);
          const int i0 = std::max(0, static_cast<int>(u0) - 1);
          const int i1 = std::min(TableSize - 1, static_cast<int>(u1) + 2);
          scene.Occupied[b] = nextNonZero[i0] <= i1 ? 1 : 0;
        }
      }
    }
  }

  // Clipping planes (world) and cropping (physical, along the image axes).
  vtkNew<vtkMatrix4x4> worldPlaneToIndex; // transpose of index-to-world
  vtkMatrix4x4::Transpose(indexToWorld, worldPlaneToIndex);
  std::vector<double> planeKey;
  if (vtkPlaneCollection* planes = mapper->GetClippingPlanes())
  {
    vtkCollectionSimpleIterator it;
    planes->InitTraversal(it);
    while (vtkPlane* plane = planes->GetNextPlane(it))
    {
      double n[3], o[3];
      plane->GetNormal(n);
      plane->GetOrigin(o);
      const double world[4] = { n[0], n[1], n[2], -vtkMath::Dot(n, o) };
      double index[4];
      worldPlaneToIndex->MultiplyPoint(world, index);
      scene.ClipPlanes.push_back({ { index[0], index[1], index[2] }, index[3] });
      planeKey.insert(planeKey.end(), world, world + 4);
    }
  }
  scene.Cropping = mapper->GetCropping() != 0;
  double cropKey[7] = { 0, 0, 0, 0, 0, 0, 0 };
  if (scene.Cropping)
  {
    const double* planes = mapper->GetCroppingRegionPlanes();
    vtkNew<vtkMatrix4x4> physicalToLocal;
    vtkMatrix4x4::Invert(localToPhysical, physicalToLocal);
    for (int a = 0; a < 3; ++a)
    {
      for (int side = 0; side < 2; ++side)
      {
        double p[4] = { 0.0, 0.0, 0.0, 1.0 };
        p[a] = planes[2 * a + side];
        double q[4];
        physicalToLocal->MultiplyPoint(p, q);
        scene.CropPlanes[2 * a + side] = q[a];
        cropKey[2 * a + side] = planes[2 * a + side];
      }
    }
    scene.CropFlags = mapper->GetCroppingRegionFlags();
    cropKey[6] = scene.CropFlags;
  }

  // Camera.
  const double aspect = static_cast<double>(width) / height;
  vtkNew<vtkMatrix4x4> modelView, projection, viewProjection, inverse;
  modelView->DeepCopy(camera->GetModelViewTransformMatrix());
  projection->DeepCopy(camera->GetProjectionTransformMatrix(aspect, -1, 1));
  vtkMatrix4x4::Multiply4x4(projection, modelView, viewProjection);
  vtkMatrix4x4::Invert(viewProjection, inverse);
  std::copy(inverse->GetData(), inverse->GetData() + 16, scene.ViewProjectionInverse);
  scene.Parallel = camera->GetParallelProjection() != 0;
  vtkNew<vtkMatrix4x4> eyeToWorld;
  vtkMatrix4x4::Invert(modelView, eyeToWorld);
  {
    const double origin[4] = { 0.0, 0.0, 0.0, 1.0 };
    const double back[4] = { 0.0, 0.0, 1.0, 0.0 };
    double o[4], b[4];
    eyeToWorld->MultiplyPoint(origin, o);
    eyeToWorld->MultiplyPoint(back, b);
    scene.CameraPosition = { o[0] / o[3], o[1] / o[3], o[2] / o[3] };
    scene.TowardViewer = Normalized({ b[0], b[1], b[2] });
  }
  double clipping[2];
  camera->GetClippingRange(clipping);
  {
    // Eye depth as an affine function of the index position: -(row 2 of MV) . x.
    Vec3 r;
    for (int c = 0; c < 3; ++c)
    {
      r[c] = -(modelView->GetElement(2, 0) * scene.IndexToWorld.L[0][c] +
        modelView->GetElement(2, 1) * scene.IndexToWorld.L[1][c] +
        modelView->GetElement(2, 2) * scene.IndexToWorld.L[2][c]);
    }
    const double r0d = -(modelView->GetElement(2, 0) * scene.IndexToWorld.T[0] +
      modelView->GetElement(2, 1) * scene.IndexToWorld.T[1] +
      modelView->GetElement(2, 2) * scene.IndexToWorld.T[2] + modelView->GetElement(2, 3));
    scene.Near = { r, r0d - clipping[0] };
    scene.Far = { Scale(r, -1.0), clipping[1] - r0d };
  }

  // Shading and lights.
  scene.Shade = property->GetShade(0) != 0;
  scene.Ambient = property->GetAmbient(0);
  scene.Diffuse = property->GetDiffuse(0);
  scene.Specular = property->GetSpecular(0);
  scene.SpecularPower = property->GetSpecularPower(0);
  scene.GradientThreshold = 1e-4 * (dataRange[1] - dataRange[0]);
  scene.TwoSidedLighting = renderer->GetTwoSidedLighting() != 0;
  scene.NormalFromOpacity = mapper->GetComputeNormalFromOpacity();
  // The lights shade (Shade on) and may cast occlusion (either way).
  if (scene.Shade || (settings.Occlusion && settings.ShadowingLights != 0))
  {
    vtkLightCollection* lights = renderer->GetLights();
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    int on = 0;
    bool headlightOnly = false; // of the last switched-on light
    while (vtkLight* light = lights->GetNextLight(it))
    {
      if (!light->GetSwitch())
      {
        continue;
      }
      ++on;
      headlightOnly = light->LightTypeIsHeadlight() && light->GetIntensity() == 1.0;
      if (static_cast<int>(scene.Lights.size()) == MaximumLights)
      {
        continue;
      }
      double p[3], f[3];
      if (renderer->GetLightFollowCamera() && light->LightTypeIsHeadlight())
      {
        // What vtkRenderer sets before drawing.
        camera->GetPosition(p);
        camera->GetFocalPoint(f);
      }
      else if (renderer->GetLightFollowCamera() && light->LightTypeIsCameraLight())
      {
        vtkMatrix4x4* m = camera->GetCameraLightTransformMatrix();
        const double* lp = light->GetPosition();
        const double* lf = light->GetFocalPoint();
        const double hp[4] = { lp[0], lp[1], lp[2], 1.0 };
        const double hf[4] = { lf[0], lf[1], lf[2], 1.0 };
        double tp[4], tf[4];
        m->MultiplyPoint(hp, tp);
        m->MultiplyPoint(hf, tf);
        for (int c = 0; c < 3; ++c)
        {
          p[c] = tp[c] / tp[3];
          f[c] = tf[c] / tf[3];
        }
      }
      else
      {
        light->GetTransformedPosition(p);
        light->GetTransformedFocalPoint(f);
      }
      const Vec3 dir = { p[0] - f[0], p[1] - f[1], p[2] - f[2] };
      if (!(Length(dir) > 0.0))
      {
        continue;
      }
      const double* color = light->GetDiffuseColor();
      const double* specular = light->GetSpecularColor();
      const double intensity = light->GetIntensity();
      LightDir l;
      l.Direction = Normalized(dir);
      l.Color = { color[0] * intensity, color[1] * intensity, color[2] * intensity };
      l.Specular = { specular[0] * intensity, specular[1] * intensity, specular[2] * intensity };
      if (light->GetPositional())
      {
        l.Positional = true;
        l.Position = { p[0], p[1], p[2] };
        const double* a = light->GetAttenuationValues();
        l.Attenuation = { a[0], a[1], a[2] };
        l.CosCone = light->GetConeAngle() <= 90.0
          ? std::cos(vtkMath::RadiansFromDegrees(light->GetConeAngle()))
          : -2.0;
        l.Exponent = light->GetExponent();
      }
      l.AtEye = renderer->GetLightFollowCamera() && light->LightTypeIsHeadlight();
      scene.Lights.push_back(l);
    }
    if (on == 0 && renderer->GetAutomaticLightCreation())
    {
      // vtkRenderer adds a white headlight of intensity 1 before drawing.
      vtkNew<vtkLight> headlight;
      const double* color = headlight->GetDiffuseColor();
      const double intensity = headlight->GetIntensity();
      double p[3], f[3];
      camera->GetPosition(p);
      camera->GetFocalPoint(f);
      const Vec3 dir = { p[0] - f[0], p[1] - f[1], p[2] - f[2] };
      if (Length(dir) > 0.0)
      {
        const double* specular = headlight->GetSpecularColor();
        LightDir l;
        l.Direction = Normalized(dir);
        l.Color = { color[0] * intensity, color[1] * intensity, color[2] * intensity };
        l.Specular = { specular[0] * intensity, specular[1] * intensity, specular[2] * intensity };
        l.AtEye = true;
        scene.Lights.push_back(l);
      }
      on = 1;
      headlightOnly = true;
    }
    // The first ShadowingLights lights cast occlusion (docs/lights.md).
    const size_t shadowing = settings.ShadowingLights < 0
      ? scene.Lights.size()
      : std::min(scene.Lights.size(), static_cast<size_t>(settings.ShadowingLights));
    const Vec3 centre = scene.IndexToWorld.Point(
      { 0.5 * (scene.Dims[0] - 1), 0.5 * (scene.Dims[1] - 1), 0.5 * (scene.Dims[2] - 1) });
    for (size_t li = 0; li < scene.Lights.size(); ++li)
    {
      LightDir& l = scene.Lights[li];
      l.Shadows = li < shadowing;
      scene.LightsShadow = scene.LightsShadow || l.Shadows;
      const Vec3 d = l.Positional ? Sub(l.Position, centre) : l.Direction;
      l.ShadowDirection = Length(d) > 0.0 ? Normalized(d) : l.Direction;
    }
    // VTK's ray caster (and the GPU path) light with one headlight of
    // intensity 1 from the camera's position: a point light, no attenuation.
    if (on == 1 && headlightOnly && scene.Lights.size() == 1)
    {
      LightDir& l = scene.Lights.front();
      double p[3];
      camera->GetPosition(p);
      l.Positional = true;
      l.Position = { p[0], p[1], p[2] };
      l.Attenuation = { 1.0, 0.0, 0.0 };
      l.CosCone = -2.0;
    }
  }

  // Cone directions: equal solid angle each, azimuths on the golden-angle spiral.
  if (settings.Occlusion)
  {
    scene.EyeCone.Build(settings.ConeAngle, settings.Directions);
    scene.LightCone.Build(settings.LightConeAngle, settings.Directions);
  }


  if (hasher)
  {
    Hasher& h = *hasher;
    h.String(AlgorithmVersion);
    h.Int(width);
    h.Int(height);
    for (int e : extent)
    {
      h.Int(e);
    }
    h.Doubles(image->GetSpacing(), 3);
    h.Doubles(image->GetOrigin(), 3);
    h.Doubles(image->GetDirectionMatrix()->GetData(), 9);
    for (size_t i = 0; i < static_cast<size_t>(count); ++i)
    {
      h.Double(scene.Voxel(i)); // as doubles, whatever the storage
    }
    h.Int(channels);
    h.Doubles(scene.Color.data(), scene.Color.size());
    h.Doubles(scene.Opacity.data(), scene.Opacity.size());
    h.Int(scene.GradientOpacity);
    if (scene.GradientOpacity)
    {
      h.Doubles(scene.GradientRange, 2);
      h.Doubles(scene.GradientTable.data(), scene.GradientTable.size());
    }
    h.Double(scene.UnitDistance);
    h.Int(scene.Nearest);
    h.Int(scene.Shade);
    if (scene.Shade)
    {
      h.String(ShadingVersion);
    }
    const double shading[4] = { scene.Ambient, scene.Diffuse, scene.Specular, scene.SpecularPower };
    h.Doubles(shading, 4);
    h.Doubles(volumeMatrix->GetData(), 16);
    h.Doubles(modelView->GetData(), 16);
    h.Doubles(projection->GetData(), 16);
    h.Doubles(clipping, 2);
    h.Int(static_cast<long long>(scene.Lights.size()));
    for (const LightDir& l : scene.Lights)
    {
      h.Doubles(l.Direction.data(), 3);
      h.Doubles(l.Color.data(), 3);
      h.Doubles(l.Specular.data(), 3);
      h.Int(l.Positional);
      if (l.Positional)
      {
        h.Doubles(l.Position.data(), 3);
        h.Doubles(l.Attenuation.data(), 3);
        h.Double(l.CosCone);
        h.Double(l.Exponent);
      }
    }
    if (scene.Shade) // they change nothing unshaded: unshaded keys stay as they were
    {
      h.Int(scene.TwoSidedLighting);
      h.Int(scene.NormalFromOpacity);
    }
    // Lights that cast occlusion (docs/lights.md): in the key only when some do.
    if (scene.LightsShadow)
    {
      h.String("light occlusion 2"); // headlights: the eye cone; points: from the centre
      for (const LightDir& l : scene.Lights)
      {
        h.Int(l.Shadows);
        h.Int(l.AtEye);
      }
      h.Double(settings.LightConeAngle);
    }
    h.Int(static_cast<long long>(planeKey.size()));
    h.Doubles(planeKey.data(), planeKey.size());
    h.Int(scene.Cropping);
    h.Doubles(cropKey, 7);
    const double knobs[4] = { settings.ConeAngle, settings.ViewStep, settings.ShadowStep,
      static_cast<double>(settings.Directions) };
    h.Doubles(knobs, 4);
    h.Int(settings.Occlusion);
    // Threads do not change the result: not part of the key.
  }
  return true;
}

ImageRGBA Render(const Scene& scene)
{
  ImageRGBA image;
  image.Width = scene.Width;
  image.Height = scene.Height;
  image.Pixels.assign(4 * static_cast<size_t>(scene.Width) * scene.Height, 0.0f);
  int threads = scene.Settings.Threads > 0 ? scene.Settings.Threads
                                           : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, scene.Height);
  // Rows are handed out one at a time from an atomic counter (the threads
  // balance themselves), in an order that strides through the image: row i
  // is (i * stride) mod height, stride coprime to the height. The rows done
  // so far are then a fair sample of the image's cost, which keeps the
  // progress' time estimate close from the start. Each pixel is computed
  // alone, so the order changes nothing in the image.
  const int height = scene.Height;
  int stride = std::max(1, static_cast<int>(std::lround(0.6180339887 * height)));
  while (std::gcd(stride, height) != 1)
  {
    ++stride;
  }
  std::atomic<int> nextRow{ 0 };
  std::atomic<int> rowsDone{ 0 };
  auto work = [&scene, &image, &nextRow, &rowsDone, stride, height]()
  {
    for (int i = nextRow++; i < height; i = nextRow++)
    {
      const int y = static_cast<int>(static_cast<long long>(i) * stride % height);
      for (int x = 0; x < scene.Width; ++x)
      {
        scene.RenderPixel(x, y, image.At(x, y));
      }
      const int done = ++rowsDone;
      if (scene.Settings.OnRowsDone)
      {
        scene.Settings.OnRowsDone(done, height);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back(work);
  }
  work();
  for (std::thread& t : pool)
  {
    t.join();
  }
  return image;
}

std::string CacheDirectory(const std::string& given)
{
  if (!given.empty())
  {
    return given;
  }
  if (const char* env = std::getenv("DOVR_REFERENCE_CACHE"); env && *env)
  {
    return env;
  }
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.cache/dovr/reference";
}
} // namespace

ImageRGBA RenderReference(vtkRenderer* renderer, vtkVolume* volume, int width, int height,
  const ReferenceSettings& settings, std::string* error)
{
  auto scene = std::make_unique<Scene>();
  if (!Prepare(renderer, volume, width, height, settings, *scene, nullptr, error))
  {
    return ImageRGBA();
  }
  return Render(*scene);
}

std::string ReferenceKey(vtkRenderer* renderer, vtkVolume* volume, int width, int height,
  const ReferenceSettings& settings)
{
  auto scene = std::make_unique<Scene>();
  Hasher hasher;
  if (!Prepare(renderer, volume, width, height, settings, *scene, &hasher, nullptr))
  {
    return std::string();
  }
  return hasher.Hex();
}

ImageRGBA RenderReferenceCached(vtkRenderer* renderer, vtkVolume* volume, int width, int height,
  const ReferenceSettings& settings, const std::string& cacheDir, std::string* error)
{
  namespace fs = std::filesystem;
  auto scene = std::make_unique<Scene>();
  Hasher hasher;
  if (!Prepare(renderer, volume, width, height, settings, *scene, &hasher, error))
  {
    return ImageRGBA();
  }
  const std::string key = hasher.Hex();
  const fs::path dir = CacheDirectory(cacheDir);
  const fs::path exr = dir / (key + ".exr");
  std::error_code ec;
  if (fs::exists(exr, ec))
  {
    ImageRGBA cached;
    if (ReadEXR(exr.string(), cached) && cached.Width == width && cached.Height == height &&
      cached.Pixels.size() == 4 * static_cast<size_t>(width) * height)
    {
      return cached;
    }
  }
  ImageRGBA image = Render(*scene);
  fs::create_directories(dir, ec);
  // Written under a temporary name and renamed: readers never see half a file.
  const std::string tag = ".tmp" + std::to_string(static_cast<long long>(::getpid()));
  const fs::path exrTemp = dir / (key + tag + ".exr");
  const fs::path png = dir / (key + ".png");
  const fs::path pngTemp = dir / (key + tag + ".png");
  if (WriteEXR(image, exrTemp.string()))
  {
    fs::rename(exrTemp, exr, ec);
    if (ec)
    {
      std::fprintf(stderr, "dovr: warning: could not store %s: %s\n", exr.string().c_str(),
        ec.message().c_str());
      fs::remove(exrTemp, ec);
    }
  }
  else
  {
    std::fprintf(stderr, "dovr: warning: could not write %s\n", exrTemp.string().c_str());
    fs::remove(exrTemp, ec);
  }
  double background[3];
  renderer->GetBackground(background);
  if (WritePNG(image, pngTemp.string(), background))
  {
    fs::rename(pngTemp, png, ec);
  }
  else
  {
    fs::remove(pngTemp, ec);
  }
  return image;
}
} // namespace dovr
