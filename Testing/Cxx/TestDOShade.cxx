// Shade on: gradient Phong lighting times the directional occlusion
// (docs/shading.md), with the renderer's headlight.
#include "dovrTestScene.h"

#include "vtkRegressionTestImage.h"

int TestDOShade(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.FrontView();
  const std::vector<float> flat = scene.RenderRGB();
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(0.3);
  scene.Property->SetDiffuse(0.7);
  scene.Property->SetSpecular(0.3);
  scene.Property->SetSpecularPower(20.0);
  const std::vector<float> shaded = scene.RenderRGB();
  if (flat == shaded)
  {
    return dovrTest::Fail("turning Shade on changed nothing");
  }
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
