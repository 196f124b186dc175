// The CT head under a parallel projection, seen from the side.
#include "dovrTestScene.h"

#include "vtkRegressionTestImage.h"

int TestDOParallel(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
  scene.FrontView();
  scene.Renderer->GetActiveCamera()->Azimuth(60.0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
