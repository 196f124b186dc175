// Clipped or cropped material casts no occlusion: an opaque plate in front of
// a glowing backdrop darkens the backdrop around its silhouette (a wide cone),
// but once a clipping plane or the cropping region removes the plate, the
// backdrop looks exactly as in a volume that never had the plate.
#include "dovrTestScene.h"

#include "vtkPlane.h"

namespace
{
std::vector<float> Render(vtkImageData* image, bool clip, bool crop)
{
  dovrTest::Scene scene(image, 96, 96);
  dovrTest::ApplyWhite(scene.Property, 1.0, 1.0);
  scene.Mapper->SetConeAngle(40.0);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 5);
  camera->SetViewUp(0, 1, 0);
  scene.Renderer->ResetCamera();
  vtkNew<vtkPlane> plane; // keeps z < 0.1: the backdrop, not the plate
  plane->SetOrigin(0, 0, 0.1);
  plane->SetNormal(0, 0, -1);
  if (clip)
  {
    scene.Mapper->AddClippingPlane(plane);
  }
  if (crop)
  {
    scene.Mapper->CroppingOn();
    scene.Mapper->SetCroppingRegionPlanes(-0.5, 0.5, -0.5, 0.5, -0.5, 0.1);
    scene.Mapper->SetCroppingRegionFlagsToSubVolume();
  }
  return scene.RenderFloat();
}

double LargestDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    worst = std::max(worst, double(std::abs(a[i] - b[i])));
  }
  return worst;
}
}

int TestDOClippedOcclusion(int, char*[])
{
  // Without the plate, a trace that occludes nothing but keeps the occupied
  // box, hence the slices, the same.
  auto withPlate = dovrTest::MakePlateAndBackdrop(48, 0.2, 1.0f);
  auto withoutPlate = dovrTest::MakePlateAndBackdrop(48, 0.2, 1e-6f);
  const std::vector<float> reference = Render(withoutPlate, false, false);
  const std::vector<float> shadowed = Render(withPlate, false, false);
  const std::vector<float> clipped = Render(withPlate, true, false);
  const std::vector<float> cropped = Render(withPlate, false, true);
  const double plateEffect = LargestDifference(shadowed, reference);
  const double clipError = LargestDifference(clipped, reference);
  const double cropError = LargestDifference(cropped, reference);
  std::cout << "plate present: " << plateEffect << "; clipped away: " << clipError
            << "; cropped away: " << cropError << "\n";
  if (plateEffect < 0.1)
  {
    return dovrTest::Fail("the plate does not change the picture; the test shows nothing");
  }
  if (clipError > 1e-3 || cropError > 1e-3)
  {
    return dovrTest::Fail("removed material still occludes");
  }
  return EXIT_SUCCESS;
}
