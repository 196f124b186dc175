// A clipping plane cuts the front half of the CT head away; the cut face shows
// the inside, shaded by what occludes it from the (now removed) front. The
// plane is added between two frames, and the second frame must show it.
#include "dovrTestScene.h"

#include "vtkPlane.h"
#include "vtkRegressionTestImage.h"

int TestDOClipPlane(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.FrontView();
  const std::vector<float> whole = scene.RenderRGB();

  double centre[3];
  head->GetCenter(centre);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(centre);
  plane->SetNormal(0.0, -1.0, 0.3); // keeps the back of the head
  scene.Mapper->AddClippingPlane(plane);
  const std::vector<float> clipped = scene.RenderRGB();

  double change = 0.0;
  for (size_t i = 0; i < whole.size(); ++i)
  {
    change += std::abs(whole[i] - clipped[i]);
  }
  change /= whole.size();
  if (change < 0.02)
  {
    return dovrTest::Fail("the clipping plane added between two frames changed the image by only " +
      std::to_string(change));
  }
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
