// Slice counts from 1 to thousands on a homogeneous cube seen at a slant, whose
// exact picture is known per pixel: with a chord of length l through the cube
// and sigma = -ln(1 - a) / u, the opacity is A = 1 - exp(-sigma l); with hard
// occlusion (ConeAngle 0, full-resolution occlusion, one slice per update) the
// white emission gives C = (1 - T^2) / 2 with T = 1 - A, whatever the slicing
// (docs/model.md equations (5) and (7)). Checked: every pixel finite and in
// [0, 1]; the opacity, and the occluded colour, are exact for any slice
// count, 1 and 2 included (slabs cut by the box are weighted by what is left
// of them, so a homogeneous block shows no banding, and each slab's emission
// is occluded by its own material in front of it); a very faint medium (a = 1e-6) over 4096 slices keeps its
// relative accuracy (no precision loss in the sums); opacity 1 saturates.
#include "dovrTestScene.h"

#include <limits>

namespace
{
struct Errors
{
  double Alpha = 0.0;    // RMS error of A
  double Color = 0.0;    // RMS error of C (occlusion on)
  double Relative = 0.0; // largest relative error of A
  bool InRange = true;   // finite and within [0, 1], colour <= alpha
  int Slices = 0;
};

class SlantedCube
{
public:
  SlantedCube()
  {
    this->Cube = dovrTest::MakeBall(8);
    float* v = static_cast<float*>(this->Cube->GetScalarPointer());
    std::fill(v, v + 8 * 8 * 8, 3.0f);
    this->Cube->SetSpacing(1.0, 1.0, 1.0);
    this->Cube->SetOrigin(0.0, 0.0, 0.0);
    this->Cube->Modified();
    this->Scene = std::make_unique<dovrTest::Scene>(this->Cube, 40, 40);
    dovrTest::Scene& s = *this->Scene;
    s.Mapper->UseJitteringOff();
    s.Mapper->SetMaximumNumberOfSlices(16384);
    s.Property->SetScalarOpacityUnitDistance(1.0);
    vtkCamera* camera = s.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(3.5, 3.5, 3.5);
    camera->SetPosition(3.5 + 30.0, 3.5 + 18.0, 3.5 + 10.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetParallelScale(7.0);
    s.Renderer->ResetCameraClippingRange();
    s.Window->Render();
    // Chord of each pixel's centre ray through the box [0, 7]^3.
    this->Chords.resize(40 * 40);
    for (int y = 0; y < 40; ++y)
    {
      for (int x = 0; x < 40; ++x)
      {
        double p[2][4];
        for (int e = 0; e < 2; ++e)
        {
          s.Renderer->SetDisplayPoint(x + 0.5, y + 0.5, e);
          s.Renderer->DisplayToWorld();
          s.Renderer->GetWorldPoint(p[e]);
        }
        double t0 = -1e300, t1 = 1e300;
        for (int a = 0; a < 3; ++a)
        {
          const double o = p[0][a] / p[0][3];
          const double d = p[1][a] / p[1][3] - o;
          if (std::abs(d) < 1e-300)
          {
            if (o < 0.0 || o > 7.0)
            {
              t1 = -1.0;
            }
            continue;
          }
          const double ta = (0.0 - o) / d, tb = (7.0 - o) / d;
          t0 = std::max(t0, std::min(ta, tb));
          t1 = std::min(t1, std::max(ta, tb));
        }
        double length = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          const double d = p[1][a] / p[1][3] - p[0][a] / p[0][3];
          length += d * d;
        }
        this->Chords[y * 40 + x] = t1 > t0 ? (t1 - t0) * std::sqrt(length) : 0.0;
      }
    }
  }

  Errors Render(double opacity, int slices, bool occlusion)
  {
    dovrTest::Scene& s = *this->Scene;
    vtkNew<vtkPiecewiseFunction> o;
    o->AddPoint(3.0, opacity);
    vtkNew<vtkColorTransferFunction> c;
    c->AddRGBPoint(3.0, 1.0, 1.0, 1.0);
    s.Property->SetScalarOpacity(o);
    s.Property->SetColor(c);
    s.Mapper->SetDirectionalOcclusion(occlusion);
    s.Mapper->SetConeAngle(0.0);
    s.Mapper->SetOcclusionImageSampleDistance(1);
    s.Mapper->SetSlicesPerOcclusionUpdate(1);
    s.Mapper->SetSampleDistance(12.2 / slices); // the cube's diagonal / slices
    const std::vector<float> f = s.RenderFloat();
    Errors e;
    e.Slices = s.Mapper->GetLastRenderStatistics().NumberOfSlices;
    const double sigma = -std::log1p(-std::min(opacity, 0.999999));
    int counted = 0;
    for (size_t i = 0; i < this->Chords.size(); ++i)
    {
      const float* px = &f[4 * i];
      for (int k = 0; k < 4; ++k)
      {
        e.InRange = e.InRange && std::isfinite(px[k]) && px[k] >= 0.0f && px[k] <= 1.0f + 1e-6f;
      }
      e.InRange = e.InRange && px[0] <= px[3] + 1e-6f;
      if (this->Chords[i] < 0.5)
      {
        continue; // silhouette pixels: a chord shorter than a voxel
      }
      const double alpha = -std::expm1(-sigma * this->Chords[i]);
      const double t = 1.0 - alpha;
      const double color = occlusion ? 0.5 * (1.0 - t * t) : alpha;
      e.Alpha += (px[3] - alpha) * (px[3] - alpha);
      e.Color += (px[0] - color) * (px[0] - color);
      e.Relative = std::max(e.Relative, std::abs(px[3] - alpha) / alpha);
      ++counted;
    }
    e.Alpha = std::sqrt(e.Alpha / std::max(counted, 1));
    e.Color = std::sqrt(e.Color / std::max(counted, 1));
    return e;
  }

private:
  vtkSmartPointer<vtkImageData> Cube;
  std::unique_ptr<dovrTest::Scene> Scene;
  std::vector<double> Chords;
};
}

int TestDOStressSlices(int, char*[])
{
  int failures = 0;
  SlantedCube cube;
  auto report = [](const char* what, int n, const Errors& e)
  {
    std::cout << what << " " << n << " slices (drew " << e.Slices << "): RMSE A " << e.Alpha
              << ", C " << e.Color << ", worst relative A " << e.Relative
              << (e.InRange ? "" : ", OUT OF RANGE") << "\n";
  };

  for (bool occlusion : { false, true })
  {
    const char* what = occlusion ? "hard occlusion," : "no occlusion,";
    std::vector<double> errors;
    for (int n : { 1, 2, 16, 128, 1024, 4096 })
    {
      const Errors e = cube.Render(0.3, n, occlusion);
      report(what, n, e);
      failures += e.InRange ? 0 : 1;
      errors.push_back(std::max(e.Alpha, e.Color));
    }
    // Exact, up to float rounding, whatever the slicing: the opacity of each
    // slab, and with hard occlusion its emission's occlusion by its own
    // material too (docs/model.md (8a): (1 - T^2) / 2 holds slab by slab).
    if (*std::max_element(errors.begin(), errors.end()) > 1e-5)
    {
      std::cerr << "ERROR: " << what
                << " the picture of a homogeneous block depends on the slicing\n";
      ++failures;
    }
  }

  // A faint medium over thousands of slices: each slab's opacity is ~1e-9.
  for (bool occlusion : { false, true })
  {
    const Errors e = cube.Render(1e-6, 4096, occlusion);
    report("opacity 1e-6,", 4096, e);
    if (!e.InRange || e.Relative > 1e-3)
    {
      std::cerr << "ERROR: the faint medium loses precision over 4096 slices\n";
      ++failures;
    }
  }

  // Opacity 1: saturated wherever the chord is longer than a couple of voxels.
  {
    const Errors e = cube.Render(1.0, 128, true);
    report("opacity 1,", 128, e);
    if (!e.InRange || e.Alpha > 0.02)
    {
      std::cerr << "ERROR: opacity 1 does not saturate\n";
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
