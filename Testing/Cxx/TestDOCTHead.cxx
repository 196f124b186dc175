// Directional occlusion on the CT head: skin over bone, front view, perspective.
#include "dovrTestScene.h"

#include "vtkRegressionTestImage.h"

int TestDOCTHead(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.Mapper->SetConeAngle(30.0);
  scene.FrontView();
  scene.Window->Render();
  if (scene.Mapper->GetLastRenderStatistics().NumberOfSlices < 100)
  {
    return dovrTest::Fail("too few slices drawn");
  }
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
