// The CT head lit by a key light (a camera light 45 degrees to the right and
// 30 up, as vtkLightKit places its key light) that casts directional
// occlusion toward itself (docs/lights.md), shaded: the right of the face
// lit, the nose's and brow's soft shadows falling to the left and down.
#include "dovrTestScene.h"

#include "vtkLight.h"
#include "vtkRegressionTestImage.h"

int TestDOCTHeadKeyLight(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(0.3);
  scene.Property->SetDiffuse(0.7);
  scene.Property->SetSpecular(0.2);
  scene.FrontView();
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetDirectionAngle(30.0, 45.0);
  scene.Renderer->AddLight(key);
  scene.Mapper->SetShadowingLights(1);
  scene.Mapper->SetLightConeAngle(15.0);
  scene.Window->Render();
  if (scene.Mapper->GetLastRenderStatistics().ShadowingLights != 1 ||
    scene.Mapper->GetLastRenderStatistics().LightLayers < 100)
  {
    return dovrTest::Fail("the key light cast no visibility volume");
  }
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
