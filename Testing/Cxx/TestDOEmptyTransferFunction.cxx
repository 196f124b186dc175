// A transparent transfer function leaves what the renderer drew (here a
// gradient background) untouched, pixel for pixel: both one that is zero
// everywhere (the empty-space grid then skips the volume) and one so faint
// that the full sweep runs and adds nothing an 8-bit pixel can show.
#include "dovrTestScene.h"

int TestDOEmptyTransferFunction(int, char*[])
{
  auto ball = dovrTest::MakeBall(32);
  dovrTest::Scene scene(ball, 120, 100);
  scene.Renderer->GradientBackgroundOn();
  scene.Renderer->SetBackground(0.1, 0.2, 0.3);
  scene.Renderer->SetBackground2(0.9, 0.7, 0.5);
  scene.FrontView(1.5);
  scene.Volume->VisibilityOff();
  const std::vector<float> without = scene.RenderRGB();
  scene.Volume->VisibilityOn();

  dovrTest::ApplyWhite(scene.Property, 1.0, 0.0);
  if (scene.RenderRGB() != without)
  {
    return dovrTest::Fail("a volume with zero opacity changed the background");
  }

  dovrTest::ApplyWhite(scene.Property, 1.0, 1e-7);
  if (scene.RenderRGB() != without)
  {
    return dovrTest::Fail("a nearly transparent volume changed the background");
  }
  if (scene.Mapper->GetLastRenderStatistics().NumberOfSlices == 0)
  {
    return dovrTest::Fail("the nearly transparent volume was not swept");
  }
  return EXIT_SUCCESS;
}
