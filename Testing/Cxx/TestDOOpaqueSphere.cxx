// An opaque sphere intersects the CT head: the volume stops at the sphere's
// depth, so the sphere shows through the skin where it pokes out in front and
// is hidden where the skull lies in front of it.
#include "dovrTestScene.h"

#include "vtkActor.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkSphereSource.h"

int TestDOOpaqueSphere(int argc, char* argv[])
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
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(c[0] + 75.0, c[1] + 30.0, c[2] + 10.0); // through the side of the skull
  sphere->SetRadius(45.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(sphereMapper);
  actor->GetProperty()->SetColor(0.2, 0.5, 1.0);
  scene.Renderer->AddActor(actor);
  scene.FrontView();
  const std::vector<float> rgb = scene.RenderRGB();

  // Where the sphere is in front of everything its blue must dominate.
  size_t blue = 0;
  for (size_t i = 0; i < rgb.size(); i += 3)
  {
    blue += (rgb[i + 2] > rgb[i] + 0.15) ? 1 : 0;
  }
  const int retVal = vtkRegressionTestImage(scene.Window);
  if (blue < 200)
  {
    return dovrTest::Fail("the opaque sphere does not show through the volume");
  }
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
