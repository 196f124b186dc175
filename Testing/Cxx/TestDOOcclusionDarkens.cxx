// Directional occlusion only takes light away: with it on, every pixel is at
// most as bright as with plain compositing (linear float images from the
// mapper), opacity is unchanged, and where material lies in front the image is
// clearly darker.
#include "dovrTestScene.h"

int TestDOOcclusionDarkens(int, char*[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head, 160, 160);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.FrontView();
  scene.Mapper->DirectionalOcclusionOff();
  const std::vector<float> off = scene.RenderFloat();
  scene.Mapper->DirectionalOcclusionOn();
  scene.Mapper->SetConeAngle(30.0);
  const std::vector<float> on = scene.RenderFloat();

  double sumOn = 0.0, sumOff = 0.0, worst = 0.0, alphaChange = 0.0;
  for (size_t i = 0; i < on.size(); i += 4)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, double(on[i + c]) - off[i + c]);
      sumOn += on[i + c];
      sumOff += off[i + c];
    }
    alphaChange = std::max(alphaChange, std::abs(double(on[i + 3]) - off[i + 3]));
  }
  std::cout << "mean brightness off " << sumOff / on.size() << ", on " << sumOn / on.size()
            << "; largest brightening " << worst << "; largest alpha change " << alphaChange
            << "\n";
  if (worst > 1e-4)
  {
    return dovrTest::Fail("directional occlusion made a pixel brighter");
  }
  // With occlusion on the eye pass runs in groups of slices, so sample
  // positions are summed from other starting points; float rounding at steep
  // opacity edges leaves alpha differences of about 1e-3.
  if (alphaChange > 5e-3)
  {
    return dovrTest::Fail("directional occlusion changed the opacity");
  }
  if (sumOff <= 0.0 || sumOn > 0.9 * sumOff)
  {
    return dovrTest::Fail("directional occlusion darkened the head by less than 10%");
  }
  return EXIT_SUCCESS;
}
