// DirectionalOcclusion off: plain emission-absorption compositing of the CT head.
#include "dovrTestScene.h"

#include "vtkRegressionTestImage.h"

int TestDOOff(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.Mapper->DirectionalOcclusionOff();
  scene.FrontView();
  scene.Window->Render();
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
