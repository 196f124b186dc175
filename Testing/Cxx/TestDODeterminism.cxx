// The same frame rendered twice is identical, in the window and in the float
// image; so is a frame rendered again after ReleaseGraphicsResources.
#include "dovrTestScene.h"

int TestDODeterminism(int, char*[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head, 128, 128);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.FrontView();
  const std::vector<float> first = scene.RenderFloat();
  const std::vector<float> second = scene.RenderFloat();
  const std::vector<float> window1 = scene.RenderRGB();
  const std::vector<float> window2 = scene.RenderRGB();
  if (first != second || window1 != window2)
  {
    return dovrTest::Fail("two renders of the same frame differ");
  }
  scene.Mapper->ReleaseGraphicsResources(scene.Window);
  const std::vector<float> third = scene.RenderFloat();
  if (first != third || scene.Mapper->GetLastRenderStatistics().TotalVolumeUploads != 2)
  {
    return dovrTest::Fail("rendering after ReleaseGraphicsResources differs or did not re-upload");
  }
  if (dovrTest::Mean(first) <= 0.0)
  {
    return dovrTest::Fail("nothing was rendered");
  }
  return EXIT_SUCCESS;
}
