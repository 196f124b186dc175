// Cropping: the sub-volume flags keep the middle region of the 27, here one
// octant of the CT head (vtkVolumeMapper cropping planes, data coordinates).
#include "dovrTestScene.h"

#include "vtkRegressionTestImage.h"

int TestDOCropping(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  double b[6];
  head->GetBounds(b);
  scene.Mapper->CroppingOn();
  scene.Mapper->SetCroppingRegionPlanes(
    b[0], 0.5 * (b[0] + b[1]), b[2], 0.5 * (b[2] + b[3]), b[4], 0.5 * (b[4] + b[5]));
  scene.Mapper->SetCroppingRegionFlagsToSubVolume();
  scene.FrontView();
  scene.Renderer->GetActiveCamera()->Azimuth(-30.0);
  scene.Renderer->GetActiveCamera()->Elevation(20.0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
