// The gradient opacity function and the interpolation type reach the image:
// with gradient opacity that hides flat regions, the flat middle of a soft
// ball turns transparent while its shell stays; nearest interpolation of a
// coarse volume differs from linear.
#include "dovrTestScene.h"

int TestDOGradientOpacityAndInterpolation(int, char*[])
{
  auto ball = dovrTest::MakeBall(32);
  dovrTest::Scene scene(ball, 64, 64);
  dovrTest::ApplyWhite(scene.Property, 1.0, 0.5);
  scene.Mapper->DirectionalOcclusionOff();
  scene.FrontView(1.0);
  const std::vector<float> plain = scene.RenderFloat();

  vtkNew<vtkPiecewiseFunction> gradient; // scalar units per world unit
  gradient->AddPoint(0.0, 0.0);
  gradient->AddPoint(5.0, 0.0);
  gradient->AddPoint(6.0, 1.0);
  gradient->AddPoint(100.0, 1.0);
  scene.Property->SetGradientOpacity(gradient);
  const std::vector<float> edges = scene.RenderFloat();
  const size_t centre = 4 * (32 * 64 + 32);
  std::cout << "centre alpha without / with gradient opacity: " << plain[centre + 3] << " / "
            << edges[centre + 3] << "\n";
  // The ball's shell (value falls over ~0.05 world units) has gradients of
  // about 15 per unit; its inside and outside are flat.
  // The centre ray still crosses the shell twice, so some opacity remains.
  if (!(edges[centre + 3] < 0.8 * plain[centre + 3]) || !(edges[centre + 3] > 0.1))
  {
    return dovrTest::Fail("gradient opacity did not hide the flat middle of the ball");
  }
  scene.Property->DisableGradientOpacityOn();
  if (scene.RenderFloat() != plain)
  {
    return dovrTest::Fail("disabling gradient opacity did not restore the plain image");
  }

  auto coarse = dovrTest::MakeBall(8);
  scene.Mapper->SetInputData(coarse);
  scene.Property->SetInterpolationTypeToLinear();
  const std::vector<float> linear = scene.RenderFloat();
  scene.Property->SetInterpolationTypeToNearest();
  const std::vector<float> nearest = scene.RenderFloat();
  double change = 0.0;
  for (size_t i = 0; i < linear.size(); ++i)
  {
    change = std::max(change, double(std::abs(linear[i] - nearest[i])));
  }
  std::cout << "linear vs nearest: largest difference " << change << "\n";
  if (change < 0.05)
  {
    return dovrTest::Fail("nearest interpolation renders like linear");
  }
  return EXIT_SUCCESS;
}
