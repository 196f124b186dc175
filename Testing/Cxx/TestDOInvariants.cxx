// Invariants on randomised (seeded) scenes: volume, transfer functions,
// camera, cone, occlusion mode and resolution, shading, jitter.
// 1. Every output value is finite, alpha in [0, 1], colour >= 0 (and <= alpha
//    unshaded: emission <= 1 and V <= 1).
// 2. Occlusion never brightens: each pixel with occlusion on is no brighter
//    than with it off (V = 1), and the opacity is the same (up to the
//    early ray termination's 1 - 0.998 on rays that stop).
// 3. The same frame renders identically, bit for bit.
// 4. More opacity never brightens an occluded pixel: raising the opacity of
//    black (absorbing) material anywhere leaves every pixel as dark or darker.
#include "dovrTestScene.h"

#include <random>

namespace
{
struct Sampler
{
  std::mt19937 Engine;
  explicit Sampler(unsigned seed)
    : Engine(seed)
  {
  }
  double Uniform(double a, double b)
  {
    return std::uniform_real_distribution<>(a, b)(this->Engine);
  }
  int Integer(int a, int b) { return std::uniform_int_distribution<>(a, b)(this->Engine); }
};

vtkSmartPointer<vtkImageData> RandomVolume(Sampler& r)
{
  switch (r.Integer(0, 2))
  {
    case 0:
      return dovrTest::MakeBall(24);
    case 1:
      return dovr::MakeMarschnerLobb(24);
    default:
      return dovrTest::MakePlateAndBackdrop(24, r.Uniform(0.1, 0.4), 1.0f);
  }
}

void RandomView(Sampler& r, dovrTest::Scene& scene)
{
  vtkDirectionalOcclusionVolumeMapper* m = scene.Mapper;
  m->SetOcclusionMode(r.Integer(0, 1));
  m->SetConeAngle(r.Uniform(0.0, 89.0));
  m->SetOcclusionImageSampleDistance(1 << r.Integer(0, 2));
  m->SetSlicesPerOcclusionUpdate(r.Integer(1, 4));
  m->SetKernelSamples(4 * r.Integer(1, 4));
  m->SetUseJittering(r.Integer(0, 1) == 1);
  m->SetSampleDistance(r.Uniform(0.5, 2.0) / 23.0);
  scene.Property->SetScalarOpacityUnitDistance(r.Uniform(0.02, 0.2));
  scene.Property->SetShade(r.Integer(0, 1));
  scene.Property->SetSpecular(0.0);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->Azimuth(r.Uniform(0.0, 360.0));
  camera->Elevation(r.Uniform(-80.0, 80.0));
  camera->OrthogonalizeViewUp();
  camera->SetParallelProjection(r.Integer(0, 1));
  scene.Renderer->ResetCamera();
  camera->Zoom(r.Uniform(0.8, 2.0));
  scene.Renderer->ResetCameraClippingRange();
}

int failures = 0;

void Expect(bool ok, int scene, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "ERROR: scene " << scene << ": " << what << "\n";
    ++failures;
  }
}
}

int TestDOInvariants(int, char*[])
{
  Sampler r(20261213);
  for (int s = 0; s < 12; ++s)
  {
    auto volume = RandomVolume(r);
    dovrTest::Scene scene(volume, 40, 40);
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    const int points = r.Integer(1, 5);
    for (int p = 0; p < points; ++p)
    {
      const double x = r.Uniform(0.0, 1.0);
      color->AddRGBPoint(x, r.Uniform(0.0, 1.0), r.Uniform(0.0, 1.0), r.Uniform(0.0, 1.0));
      opacity->AddPoint(x, r.Uniform(0.0, 0.9));
    }
    scene.Property->SetColor(color);
    scene.Property->SetScalarOpacity(opacity);
    RandomView(r, scene);
    const bool shaded = scene.Property->GetShade() != 0;

    const std::vector<float> on = scene.RenderFloat();
    const std::vector<float> again = scene.RenderFloat();
    scene.Mapper->DirectionalOcclusionOff();
    const std::vector<float> off = scene.RenderFloat();
    scene.Mapper->DirectionalOcclusionOn();

    // A ray stops once its opacity reaches 0.998. The two programs may round
    // differently and stop one sample apart, which moves a stopped pixel by at
    // most what was left, 1 - 0.998; every other pixel must agree closely.
    bool sane = true;
    double brighter = 0.0, alphaChange = 0.0;
    for (size_t i = 0; i < on.size(); i += 4)
    {
      const bool stopped = std::max(on[i + 3], off[i + 3]) >= 0.998f;
      const double slack = stopped ? 2e-3 : 0.0;
      for (int c = 0; c < 4; ++c)
      {
        sane = sane && std::isfinite(on[i + c]) && on[i + c] >= 0.0f;
        if (c < 3)
        {
          brighter = std::max(brighter, double(on[i + c] - off[i + c]) - slack);
          sane = sane && (shaded || on[i + c] <= on[i + 3] + 1e-5f);
        }
      }
      sane = sane && on[i + 3] <= 1.0f + 1e-6f;
      alphaChange = std::max(alphaChange, std::abs(on[i + 3] - off[i + 3]) - slack);
    }
    const bool darker = brighter < 1e-5;
    std::cout << "scene " << s << ": mode " << scene.Mapper->GetOcclusionMode() << ", cone "
              << scene.Mapper->GetConeAngle() << ", f "
              << scene.Mapper->GetOcclusionImageSampleDistance() << ", shade " << shaded
              << ", mean " << dovrTest::Mean(on) << " (off " << dovrTest::Mean(off)
              << "), occlusion brightens by at most " << brighter << ", alpha moves by "
              << alphaChange << "\n";
    Expect(sane, s, "a value is not finite or out of range");
    Expect(darker, s, "occlusion brightened a pixel by " + std::to_string(brighter));
    Expect(alphaChange < 2e-5, s, "occlusion changed the opacity");
    Expect(dovrTest::MaxDifference(on, again) == 0.0, s, "the same frame rendered differently");
  }

  // Absorbers: black below 0.45, white from 0.5; the opacity below 0.4 (black
  // material only) grows by a random factor.
  for (int s = 100; s < 108; ++s)
  {
    auto volume = RandomVolume(r);
    dovrTest::Scene scene(volume, 40, 40);
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
    color->AddRGBPoint(0.45, 0.0, 0.0, 0.0);
    color->AddRGBPoint(0.5, 1.0, 1.0, 1.0);
    color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
    scene.Property->SetColor(color);
    const double a[3] = { r.Uniform(0.0, 0.3), r.Uniform(0.0, 0.3), r.Uniform(0.0, 0.3) };
    const double high[2] = { r.Uniform(0.0, 0.9), r.Uniform(0.0, 0.9) };
    const double factor = r.Uniform(1.2, 3.0);
    auto opacityFor = [&](double k)
    {
      vtkNew<vtkPiecewiseFunction> o;
      o->AddPoint(0.0, k * a[0]);
      o->AddPoint(0.2, k * a[1]);
      o->AddPoint(0.4, a[2]);
      o->AddPoint(0.7, high[0]);
      o->AddPoint(1.0, high[1]);
      return vtkSmartPointer<vtkPiecewiseFunction>(o);
    };
    RandomView(r, scene);
    scene.Property->SetScalarOpacity(opacityFor(1.0));
    const std::vector<float> before = scene.RenderFloat();
    scene.Property->SetScalarOpacity(opacityFor(factor));
    const std::vector<float> after = scene.RenderFloat();
    double brighter = 0.0;
    for (size_t i = 0; i < before.size(); i += 4)
    {
      for (int c = 0; c < 3; ++c)
      {
        brighter = std::max(brighter, double(after[i + c] - before[i + c]));
      }
    }
    std::cout << "absorber scene " << s << ": opacity x" << factor << ", mean "
              << dovrTest::Mean(before) << " -> " << dovrTest::Mean(after)
              << ", brightens by at most " << brighter << "\n";
    Expect(brighter < 1e-5, s, "more absorbing opacity brightened a pixel");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
