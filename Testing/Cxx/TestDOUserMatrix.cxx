// Spacing, origin and the vtkVolume's matrix compose: a volume of spacing 2
// renders like the same voxels with spacing 1 scaled by 2 through the
// volume's user matrix, and moving it with the matrix moves the picture.
#include "dovrTestScene.h"

#include "vtkTransform.h"

int TestDOUserMatrix(int, char*[])
{
  auto a = dovrTest::MakeBall(32);
  a->SetSpacing(2.0 / 31, 2.0 / 31, 2.0 / 31);
  a->SetOrigin(-1, -1, -1);
  auto b = dovrTest::MakeBall(32);
  b->SetSpacing(1.0 / 31, 1.0 / 31, 1.0 / 31);
  b->SetOrigin(-0.5, -0.5, -0.5);

  auto render = [](vtkImageData* image, vtkTransform* transform)
  {
    dovrTest::Scene scene(image, 80, 80);
    dovrTest::ApplyWhite(scene.Property, 1.0, 0.3);
    scene.Property->SetScalarOpacityUnitDistance(0.1);
    scene.Mapper->SetSampleDistance(2.0 / 31);
    if (transform)
    {
      scene.Volume->SetUserTransform(transform);
    }
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(0, -6, 2);
    camera->SetViewUp(0, 0, 1);
    scene.Renderer->ResetCameraClippingRange();
    return scene.RenderFloat();
  };
  const std::vector<float> spaced = render(a, nullptr);
  vtkNew<vtkTransform> scale;
  scale->Scale(2, 2, 2);
  const std::vector<float> scaled = render(b, scale);
  double worst = 0.0;
  for (size_t i = 0; i < spaced.size(); ++i)
  {
    worst = std::max(worst, double(std::abs(spaced[i] - scaled[i])));
  }
  std::cout << "spacing 2 vs matrix scale 2: largest difference " << worst << "\n";
  if (dovrTest::Mean(spaced) <= 0.0 || worst > 2e-3)
  {
    return dovrTest::Fail("spacing and the volume matrix do not compose");
  }
  vtkNew<vtkTransform> moved;
  moved->Translate(0.5, 0, 0);
  moved->Scale(2, 2, 2);
  const std::vector<float> shifted = render(b, moved);
  if (shifted == scaled)
  {
    return dovrTest::Fail("translating the volume did not move the picture");
  }
  return EXIT_SUCCESS;
}
