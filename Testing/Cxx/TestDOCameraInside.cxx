// The camera sits inside the CT volume, in the skull, looking toward the face:
// slices start at the near plane and the image must still be whole.
#include "dovrTestScene.h"

#include "vtkRegressionTestImage.h"

int TestDOCameraInside(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  double c[3];
  head->GetCenter(c);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(c[0], c[1] - 20.0, c[2] + 10.0);
  camera->SetFocalPoint(c[0], c[1] + 100.0, c[2] + 10.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(70.0);
  scene.Renderer->ResetCameraClippingRange();
  const std::vector<float> rgb = scene.RenderRGB();
  if (scene.Mapper->GetLastRenderStatistics().NumberOfSlices == 0)
  {
    return dovrTest::Fail("no slices drawn with the camera inside the volume");
  }
  // Most of the view is covered by bone and skin in front of the camera.
  size_t covered = 0;
  for (size_t i = 0; i < rgb.size(); i += 3)
  {
    covered += (rgb[i] + rgb[i + 1] + rgb[i + 2]) > 0.5 ? 1 : 0;
  }
  if (covered < rgb.size() / 3 / 4)
  {
    return dovrTest::Fail("the view from inside the skull is mostly empty");
  }
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
