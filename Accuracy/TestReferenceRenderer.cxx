// Checks of the CPU reference renderer (dovrReferenceRenderer.h) against closed
// forms, identities of the model and its own convergence; no OpenGL.
#include "dovrReferenceRenderer.h"
#include "dovrSyntheticVolumes.h"
#include "vtkDOInputOnlyVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h> // getpid

namespace
{
int Fail(const std::string& message)
{
  std::fprintf(stderr, "ERROR: %s\n", message.c_str());
  return 1;
}

/// n^3 samples on [-0.5, 0.5]^3, all of value `value`.
vtkSmartPointer<vtkImageData> MakeConstant(int n, float value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(1.0 / (n - 1), 1.0 / (n - 1), 1.0 / (n - 1));
  image->SetOrigin(-0.5, -0.5, -0.5);
  image->AllocateScalars(VTK_FLOAT, 1);
  float* s = static_cast<float*>(image->GetScalarPointer());
  std::fill(s, s + static_cast<size_t>(n) * n * n, value);
  return image;
}

/// A renderer with an explicit camera and one volume; nothing is drawn.
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkCamera> Camera;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkDOInputOnlyVolumeMapper> Mapper;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;

  explicit Scene(vtkImageData* image)
  {
    this->Mapper->SetInputData(image);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetActiveCamera(this->Camera);
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->ShadeOff();
    // Parallel view down -z of [-1, 1]^2.
    this->Camera->ParallelProjectionOn();
    this->Camera->SetPosition(0.0, 0.0, 5.0);
    this->Camera->SetFocalPoint(0.0, 0.0, 0.0);
    this->Camera->SetViewUp(0.0, 1.0, 0.0);
    this->Camera->SetParallelScale(1.0);
    this->Camera->SetClippingRange(1.0, 10.0);
  }

  /// White emission, opacity `opacity` per 0.05 at value 1, 0 at value 0.
  void White(double opacity)
  {
    this->Color->RemoveAllPoints();
    this->Color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
    this->Color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
    this->Opacity->RemoveAllPoints();
    this->Opacity->AddPoint(0.0, 0.0);
    this->Opacity->AddPoint(1.0, opacity);
    this->Property->SetScalarOpacityUnitDistance(0.05);
  }

  dovr::ImageRGBA Render(int size, const dovr::ReferenceSettings& settings, std::string& error)
  {
    return dovr::RenderReference(this->Renderer, this->Volume, size, size, settings, &error);
  }
};

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}


// (a) Occlusion off, a uniform box: A = 1 - exp(-sigma L), C = c A.
int TestClosedForm()
{
  const int n = 8;
  auto image = MakeConstant(n, 1.0f);
  Scene scene(image);
  const double c[3] = { 0.8, 0.5, 0.2 };
  const double a = 0.3;
  scene.Color->AddRGBPoint(0.0, c[0], c[1], c[2]);
  scene.Color->AddRGBPoint(2.0, c[0], c[1], c[2]);
  scene.Opacity->AddPoint(0.0, a);
  scene.Opacity->AddPoint(2.0, a);
  scene.Property->SetScalarOpacityUnitDistance(0.5);
  const double sigma = -std::log(1.0 - a) / 0.5;

  dovr::ReferenceSettings settings;
  settings.Occlusion = false;
  settings.ViewStep = 0.07; // not a divisor of the path: the last step is a partial one
  const int size = 32;
  double worst = 0.0;
  // Along the axis (L = 1), then stretched to L = 2 by the volume's matrix.
  for (double zScale : { 1.0, 2.0 })
  {
    scene.Volume->SetScale(1.0, 1.0, zScale);
    std::string error;
    const dovr::ImageRGBA image2 = scene.Render(size, settings, error);
    if (image2.Empty())
    {
      return Fail("closed form: " + error);
    }
    const double A = 1.0 - std::exp(-sigma * zScale);
    int inside = 0;
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        // Pixel centres at -1 + (i + 1/2) / 16; the box spans |x|, |y| < 0.5.
        const double wx = -1.0 + (x + 0.5) / 16.0, wy = -1.0 + (y + 0.5) / 16.0;
        const bool in = std::abs(wx) < 0.5 && std::abs(wy) < 0.5;
        inside += in;
        const float* p = image2.At(x, y);
        for (int i = 0; i < 4; ++i)
        {
          const double expected = in ? (i < 3 ? c[i] * A : A) : 0.0;
          worst = std::max(worst, std::abs(p[i] - expected));
        }
      }
    }
    std::printf(
      "closed form: L = %g, sigma = %.6f, A = %.6f, %d pixels inside\n", zScale, sigma, A, inside);
  }
  scene.Volume->SetScale(1.0, 1.0, 1.0);
  std::printf("closed form: largest deviation %.3g\n", worst);
  if (!(worst <= 1e-4))
  {
    return Fail("closed form: deviation " + std::to_string(worst) + " above 1e-4");
  }
  return 0;
}

// (b) ConeAngle 0, white emission: C = A - A^2 / 2 at every pixel.
int TestHardOcclusion()
{
  auto image = dovr::MakeBall(24);
  Scene scene(image);
  scene.White(0.3);
  dovr::ReferenceSettings settings;
  settings.ConeAngle = 0.0;
  settings.ViewStep = 1.0 / 128;
  settings.ShadowStep = 1.0 / 128;
  double worst = 0.0, largestA = 0.0;
  for (bool parallel : { true, false })
  {
    scene.Camera->SetParallelProjection(parallel);
    scene.Camera->SetPosition(0.6, 0.8, 2.5);
    scene.Camera->SetViewAngle(35.0);
    std::string error;
    const auto start = std::chrono::steady_clock::now();
    const dovr::ImageRGBA out = scene.Render(32, settings, error);
    if (out.Empty())
    {
      return Fail("hard occlusion: " + error);
    }
    for (int y = 0; y < out.Height; ++y)
    {
      for (int x = 0; x < out.Width; ++x)
      {
        const float* p = out.At(x, y);
        const double A = p[3];
        largestA = std::max(largestA, A);
        for (int i = 0; i < 3; ++i)
        {
          worst = std::max(worst, std::abs(p[i] - (A - 0.5 * A * A)));
        }
      }
    }
    std::printf("hard occlusion (%s): %.2f s, largest |C - (A - A^2/2)| so far %.3g, "
                "largest A %.4f\n",
      parallel ? "parallel" : "perspective", Seconds(start), worst, largestA);
  }
  scene.Camera->SetPosition(0.0, 0.0, 5.0);
  scene.Camera->ParallelProjectionOn();
  if (!(largestA > 0.9))
  {
    return Fail("hard occlusion: the ball is too thin to test anything");
  }
  if (!(worst <= 2e-3))
  {
    return Fail("hard occlusion: deviation " + std::to_string(worst) + " above 2e-3");
  }
  return 0;
}

// (c) Halving the steps and doubling the directions shrinks the change.
int TestSelfConvergence()
{
  auto image = dovr::MakeBall(16);
  Scene scene(image);
  scene.White(0.3);
  dovr::ReferenceSettings settings;
  settings.ConeAngle = 30.0;
  dovr::ImageRGBA previous;
  double previousChange = 1e30;
  int failures = 0;
  for (int level = 0; level < 4; ++level)
  {
    settings.ViewStep = settings.ShadowStep = 1.0 / (8 << level);
    settings.Directions = 4 << level;
    std::string error;
    const auto start = std::chrono::steady_clock::now();
    const dovr::ImageRGBA out = scene.Render(24, settings, error);
    if (out.Empty())
    {
      return Fail("self-convergence: " + error);
    }
    const double seconds = Seconds(start);
    if (previous.Empty())
    {
      std::printf("self-convergence level 0: h 1/%d, K %d, %.2f s\n", 8 << level,
        settings.Directions, seconds);
    }
    else
    {
      double rmse, maxAbs;
      {
        const dovr::ErrorMetrics m = dovr::Compare(out, previous);
        rmse = m.RMSE;
        maxAbs = m.MaxAbs;
      }
      std::printf("self-convergence level %d: h 1/%d, K %d, %.2f s, RMSE %.3g, max %.3g to the "
                  "previous level\n",
        level, 8 << level, settings.Directions, seconds, rmse, maxAbs);
      if (!(rmse < previousChange))
      {
        ++failures;
      }
      previousChange = rmse;
    }
    previous = out;
  }
  if (failures)
  {
    return Fail("self-convergence: the change did not shrink from level to level");
  }
  return 0;
}

// (d) A clipping plane (and the same cut by cropping) removing the x < 0 half of the ball.
int TestClipping()
{
  auto image = dovr::MakeBall(24);
  Scene scene(image);
  scene.White(0.3);
  dovr::ReferenceSettings settings;
  settings.ViewStep = settings.ShadowStep = 1.0 / 64;
  settings.Directions = 16;
  const int size = 32;
  std::string error;
  const dovr::ImageRGBA full = scene.Render(size, settings, error);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetNormal(1.0, 0.0, 0.0);
  scene.Mapper->AddClippingPlane(plane);
  const dovr::ImageRGBA clipped = scene.Render(size, settings, error);
  scene.Mapper->RemoveAllClippingPlanes();
  scene.Mapper->CroppingOn();
  scene.Mapper->SetCroppingRegionPlanes(0.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  scene.Mapper->SetCroppingRegionFlagsToSubVolume();
  const dovr::ImageRGBA cropped = scene.Render(size, settings, error);
  scene.Mapper->CroppingOff();
  if (full.Empty() || clipped.Empty() || cropped.Empty())
  {
    return Fail("clipping: " + error);
  }
  for (const dovr::ImageRGBA* cut : { &clipped, &cropped })
  {
    const char* name = cut == &clipped ? "clipping plane" : "cropping";
    double removed = 0.0, alphaChange = 0.0, darker = 0.0, brighter = 0.0, fullMax = 0.0;
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        const double wx = -1.0 + (x + 0.5) / 16.0;
        const float* p = cut->At(x, y);
        const float* q = full.At(x, y);
        fullMax = std::max(fullMax, static_cast<double>(q[3]));
        if (wx < 0.0)
        {
          for (int i = 0; i < 4; ++i)
          {
            removed = std::max(removed, static_cast<double>(std::abs(p[i])));
          }
        }
        else
        {
          alphaChange = std::max(alphaChange, static_cast<double>(std::abs(p[3] - q[3])));
          // Less material casts less occlusion: the kept half only gets brighter.
          darker = std::max(darker, static_cast<double>(q[0] - p[0]));
          brighter = std::max(brighter, static_cast<double>(p[0] - q[0]));
        }
      }
    }
    std::printf("%s: removed half max %.3g, kept half: alpha change %.3g, brighter by up to "
                "%.4f, darker by up to %.3g\n",
      name, removed, alphaChange, brighter, darker);
    if (!(fullMax > 0.5) || removed != 0.0 || alphaChange > 1e-6 || darker > 1e-6 ||
      !(brighter > 1e-3))
    {
      return Fail(std::string(name) + ": not the expected cut");
    }
  }
  return 0;
}

// Shade: ambient 1 alone equals no shading; a light from +x brightens the +x half.
int TestShade()
{
  auto image = dovr::MakeBall(24);
  Scene scene(image);
  scene.White(0.3);
  dovr::ReferenceSettings settings;
  settings.Occlusion = false;
  settings.ViewStep = 1.0 / 64;
  const int size = 24;
  std::string error;
  const dovr::ImageRGBA plain = scene.Render(size, settings, error);
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(1.0);
  scene.Property->SetDiffuse(0.0);
  scene.Property->SetSpecular(0.0);
  const dovr::ImageRGBA ambient = scene.Render(size, settings, error);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(10.0, 0.0, 0.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  scene.Renderer->AddLight(light);
  scene.Property->SetAmbient(0.0);
  scene.Property->SetDiffuse(1.0);
  const dovr::ImageRGBA lit = scene.Render(size, settings, error);
  if (plain.Empty() || ambient.Empty() || lit.Empty())
  {
    return Fail("shade: " + error);
  }
  const double maxAbs = dovr::Compare(plain, ambient).MaxAbs;
  double left = 0.0, right = 0.0;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      (x < size / 2 ? left : right) += lit.At(x, y)[0];
    }
  }
  std::printf("shade: ambient-only vs unshaded max %.3g; lit from +x: left half %.3f, right "
              "half %.3f\n",
    maxAbs, left, right);
  if (maxAbs > 1e-6 || !(right > 2.0 * left))
  {
    return Fail("shade: ambient term or light direction wrong");
  }
  return 0;
}

// (e) The key follows the inputs; the cache gives back the rendered image.
int TestKeyAndCache()
{
  auto image = dovr::MakeBall(16);
  Scene scene(image);
  scene.White(0.3);
  dovr::ReferenceSettings settings;
  settings.ViewStep = settings.ShadowStep = 1.0 / 32;
  settings.Directions = 8;
  const int size = 16;
  const std::string k0 = dovr::ReferenceKey(scene.Renderer, scene.Volume, size, size, settings);
  const std::string k1 = dovr::ReferenceKey(scene.Renderer, scene.Volume, size, size, settings);
  scene.Opacity->AddPoint(0.5, 0.2); // a new point that moves the ramp
  const std::string k2 = dovr::ReferenceKey(scene.Renderer, scene.Volume, size, size, settings);
  scene.Opacity->RemovePoint(0.5);
  const std::string k3 = dovr::ReferenceKey(scene.Renderer, scene.Volume, size, size, settings);
  dovr::ReferenceSettings other = settings;
  other.Directions = 9;
  const std::string k4 = dovr::ReferenceKey(scene.Renderer, scene.Volume, size, size, other);
  scene.Camera->Azimuth(1.0);
  const std::string k5 = dovr::ReferenceKey(scene.Renderer, scene.Volume, size, size, settings);
  scene.Camera->Azimuth(-1.0);
  std::printf("key: %s, again %s, TF point added %s, removed %s, K changed %s, camera moved %s\n",
    k0.c_str(), k1.c_str(), k2.c_str(), k3.c_str(), k4.c_str(), k5.c_str());
  if (k0.empty() || k0 != k1 || k0 == k2 || k3 != k0 || k4 == k0 || k5 == k0)
  {
    return Fail("key: does not follow the inputs");
  }

  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() /
    ("dovr-reference-test-" + std::to_string(static_cast<long long>(::getpid())));
  std::error_code ec;
  fs::remove_all(dir, ec);
  std::string error;
  auto start = std::chrono::steady_clock::now();
  const dovr::ImageRGBA first = dovr::RenderReferenceCached(
    scene.Renderer, scene.Volume, size, size, settings, dir.string(), &error);
  const double t1 = Seconds(start);
  const bool stored = fs::exists(dir / (k0 + ".exr")) && fs::exists(dir / (k0 + ".png"));
  start = std::chrono::steady_clock::now();
  const dovr::ImageRGBA second = dovr::RenderReferenceCached(
    scene.Renderer, scene.Volume, size, size, settings, dir.string(), &error);
  const double t2 = Seconds(start);
  const dovr::ImageRGBA direct = scene.Render(size, settings, error);
  fs::remove_all(dir, ec);
  std::printf("cache: first %.3f s, second %.3f s, files stored %d\n", t1, t2, stored);
  if (first.Empty() || second.Empty() || direct.Empty())
  {
    return Fail("cache: " + error);
  }
  if (!stored || first.Pixels != second.Pixels || first.Pixels != direct.Pixels)
  {
    return Fail("cache: the second call did not give back the same image");
  }
  // Bad input is an error, not a crash.
  dovr::ReferenceSettings bad = settings;
  bad.ViewStep = 0.0;
  const dovr::ImageRGBA none = scene.Render(size, bad, error);
  if (!none.Empty() || error.empty())
  {
    return Fail("bad settings were not refused");
  }
  std::printf("bad settings refused: %s\n", error.c_str());
  return 0;
}
}

// (g) Occlusion toward lights (docs/lights.md). The headlight casting over
// the eye cone's angle is today's picture exactly, Shade off and on; with a
// light from +x, faint material on the -x side of an opaque block is darker
// than on its +x side (hard shadows, cone 0), and a light from -x swaps them;
// a switched-off light changes nothing.
int TestLightOcclusion()
{
  const int n = 33;
  auto image = MakeConstant(n, 0.15f);
  float* s = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = -0.5 + i / (n - 1.0), y = -0.5 + j / (n - 1.0), z = -0.5 + k / (n - 1.0);
        if (std::abs(x) < 0.1 && std::abs(y) < 0.4 && std::abs(z) < 0.4)
        {
          s[(static_cast<size_t>(k) * n + j) * n + i] = 1.0f;
        }
      }
    }
  }
  Scene scene(image);
  scene.White(0.2);
  scene.Opacity->AddPoint(0.5, 0.9);
  scene.Opacity->AddPoint(1.0, 0.9);
  dovr::ReferenceSettings settings;
  settings.ConeAngle = 20.0;
  settings.Directions = 16;
  settings.ViewStep = 1.0 / 64;
  settings.ShadowStep = 1.0 / 64;
  const int size = 32;
  std::string error;
  int failures = 0;

  // The automatic headlight casting over the eye cone's angle.
  for (bool shade : { false, true })
  {
    scene.Property->SetShade(shade);
    settings.ShadowingLights = 0;
    const dovr::ImageRGBA eye = scene.Render(size, settings, error);
    settings.ShadowingLights = 1;
    settings.LightConeAngle = settings.ConeAngle;
    const dovr::ImageRGBA headlight = scene.Render(size, settings, error);
    if (eye.Empty() || headlight.Empty())
    {
      return Fail("light occlusion: " + error);
    }
    const double d = dovr::Compare(eye, headlight).MaxAbs;
    std::printf("light occlusion: the headlight casting = the eye cone (Shade %d): max %.3g\n",
      shade ? 1 : 0, d);
    if (d > 1e-12)
    {
      ++failures;
      Fail("light occlusion: the casting headlight is not today's picture");
    }
  }
  scene.Property->ShadeOff();

  // Hard shadows from +x and from -x; sides at x in [-0.45, -0.15] and [0.15, 0.45].
  settings.ShadowingLights = 1;
  settings.LightConeAngle = 0.0;
  const auto sides = [&](double fromX, double& left, double& right)
  {
    scene.Renderer->RemoveAllLights();
    vtkNew<vtkLight> off; // switched off: not counted among the shadowing lights
    off->SetSwitch(false);
    off->SetPosition(0.0, 10.0, 0.0);
    scene.Renderer->AddLight(off);
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(fromX, 0.0, 0.0);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    scene.Renderer->AddLight(light);
    const dovr::ImageRGBA lit = scene.Render(size, settings, error);
    if (lit.Empty())
    {
      return false;
    }
    left = right = 0.0;
    // The parallel view shows [-1, 1]^2: pixel x covers world -1 + (x + 0.5) / 16.
    for (int y = 8; y < 24; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        const double wx = -1.0 + (x + 0.5) * 2.0 / size;
        if (wx > -0.45 && wx < -0.15)
        {
          left += lit.At(x, y)[0];
        }
        else if (wx > 0.15 && wx < 0.45)
        {
          right += lit.At(x, y)[0];
        }
      }
    }
    return true;
  };
  double left = 0, right = 0, swappedLeft = 0, swappedRight = 0;
  if (!sides(10.0, left, right) || !sides(-10.0, swappedLeft, swappedRight))
  {
    return Fail("light occlusion: " + error);
  }
  std::printf("light occlusion: from +x left %.4f right %.4f; from -x left %.4f right %.4f\n", left,
    right, swappedLeft, swappedRight);
  if (!(left < 0.8 * right) || !(swappedRight < 0.8 * swappedLeft) ||
    std::abs(left - swappedRight) > 1e-6 * right || std::abs(right - swappedLeft) > 1e-6 * right)
  {
    ++failures;
    Fail("light occlusion: the side away from the light is not the darker one, or not mirrored");
  }
  scene.Renderer->RemoveAllLights();
  return failures;
}

int TestReferenceRenderer()
{
  const auto start = std::chrono::steady_clock::now();
  int failures = 0;
  failures += TestClosedForm();
  failures += TestHardOcclusion();
  failures += TestSelfConvergence();
  failures += TestClipping();
  failures += TestShade();
  failures += TestKeyAndCache();
  failures += TestLightOcclusion();
  std::printf("TestReferenceRenderer: %.1f s, %d failure(s)\n", Seconds(start), failures);
  return failures ? 1 : 0;
}
