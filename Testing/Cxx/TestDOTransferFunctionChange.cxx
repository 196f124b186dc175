// Between two frames the opacity transfer function changes from skin over
// bone to bone only; the second frame must show the change (MTime-driven
// rebuild of the tables) without re-uploading the volume.
#include "dovrTestScene.h"

#include "vtkRegressionTestImage.h"

int TestDOTransferFunctionChange(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.FrontView();
  const std::vector<float> skin = scene.RenderRGB();
  const std::vector<float> again = scene.RenderRGB();
  if (scene.Mapper->GetLastRenderStatistics().TotalVolumeUploads != 1 ||
    scene.Mapper->GetLastRenderStatistics().TotalTableBuilds != 1)
  {
    return dovrTest::Fail("an unchanged frame re-uploaded the volume or rebuilt the tables");
  }

  // Edit the existing opacity function in place: only its MTime tells.
  vtkPiecewiseFunction* opacity = scene.Property->GetScalarOpacity();
  opacity->RemoveAllPoints();
  opacity->AddPoint(-1024, 0.0);
  opacity->AddPoint(200, 0.0);
  opacity->AddPoint(500, 0.7);
  opacity->AddPoint(3000, 0.95);
  const std::vector<float> bone = scene.RenderRGB();
  if (scene.Mapper->GetLastRenderStatistics().TotalTableBuilds != 2)
  {
    return dovrTest::Fail("the opacity change did not rebuild the tables");
  }
  if (scene.Mapper->GetLastRenderStatistics().TotalVolumeUploads != 1)
  {
    return dovrTest::Fail("a transfer-function change re-uploaded the volume");
  }
  double change = 0.0;
  for (size_t i = 0; i < skin.size(); ++i)
  {
    change += std::abs(skin[i] - bone[i]);
  }
  change /= skin.size();
  if (skin != again || change < 0.01)
  {
    return dovrTest::Fail("the transfer-function change did not show up in the next frame");
  }
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
