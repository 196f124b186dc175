// Odd but legal input renders sensibly: NaN and infinite scalars (NaN voxels
// are empty, infinities clamp to the finite range, the rest still renders),
// constant scalars (a zero range), transfer functions with no point or one
// point, a 1x1 window and resizing between frames, negative spacing. Every
// float pixel stays finite and within [0, 1].
#include "dovrTestScene.h"

#include <limits>

namespace
{
// Largest value, or -1 if any pixel is not finite or leaves [0, 1].
double Check(const std::vector<float>& f)
{
  double largest = 0.0;
  for (float v : f)
  {
    if (!std::isfinite(v) || v < -1e-6f || v > 1.0f + 1e-5f)
    {
      return -1.0;
    }
    largest = std::max(largest, double(v));
  }
  return largest;
}
}

int TestDOOddInput(int, char*[])
{
  int failures = 0;
  auto expect = [&](const char* what, double largest, bool drawn)
  {
    std::cout << what << ": largest value " << largest << "\n";
    if (largest < 0.0)
    {
      std::cerr << "ERROR: " << what << ": a pixel is not finite or outside [0, 1]\n";
      ++failures;
    }
    else if (drawn != (largest > 0.05))
    {
      std::cerr << "ERROR: " << what << (drawn ? ": nothing drawn" : ": drew something") << "\n";
      ++failures;
    }
  };

  auto ball = dovrTest::MakeBall(16);
  float* s = static_cast<float*>(ball->GetScalarPointer());
  s[100] = std::numeric_limits<float>::quiet_NaN();
  s[8 * 256 + 8 * 16 + 8] = std::numeric_limits<float>::quiet_NaN(); // the centre
  s[2000] = std::numeric_limits<float>::infinity();
  s[3000] = -std::numeric_limits<float>::infinity();
  ball->Modified();
  {
    dovrTest::Scene scene(ball, 48, 48);
    dovrTest::ApplyWhite(scene.Property);
    scene.FrontView(1.0);
    expect("NaN and infinite scalars", Check(scene.RenderFloat()), true);
    scene.Property->ShadeOn();
    expect("NaN and infinite scalars, shaded", Check(scene.RenderFloat()), true);
  }

  auto constant = dovrTest::MakeBall(16);
  float* c = static_cast<float*>(constant->GetScalarPointer());
  std::fill(c, c + 16 * 16 * 16, 3.0f);
  constant->Modified();
  {
    dovrTest::Scene scene(constant, 48, 48);
    dovrTest::ApplyWhite(scene.Property, 5.0, 0.5);
    scene.FrontView(1.0);
    expect("constant scalars", Check(scene.RenderFloat()), true);
  }

  auto normal = dovrTest::MakeBall(16);
  dovrTest::Scene scene(normal, 1, 1);
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> color;
  scene.Property->SetScalarOpacity(opacity);
  scene.Property->SetColor(color);
  scene.Property->SetScalarOpacityUnitDistance(0.05);
  scene.FrontView(1.0);
  scene.Window->SetSize(48, 48);
  expect("transfer functions without points", Check(scene.RenderFloat()), false);
  opacity->AddPoint(0.5, 0.7);
  color->AddRGBPoint(0.5, 1.0, 0.2, 0.2);
  expect("transfer functions with one point", Check(scene.RenderFloat()), true);
  scene.Window->SetSize(1, 1);
  expect("1x1 window", Check(scene.RenderFloat()), true);
  scene.Window->SetSize(90, 30);
  expect("resized to 90x30", Check(scene.RenderFloat()), true);

  normal->SetSpacing(-1.0 / 15, 1.0 / 15, 1.0 / 15);
  scene.FrontView(1.0);
  expect("negative spacing", Check(scene.RenderFloat()), true);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
