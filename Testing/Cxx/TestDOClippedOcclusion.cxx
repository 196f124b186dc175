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
  // Both cuts remove the plate but leave material at the plate's depth
  // elsewhere, so the slices still reach it and only the passes' own clipping
  // and cropping tests keep it out of the occlusion.
  vtkNew<vtkPlane> plane; // keeps z <= 0.1 - y / 2: the plate (|y| < 0.2, z > 0.26) goes
  plane->SetOrigin(0, 0, 0.1);
  plane->SetNormal(0, -0.5, -1);
  if (clip)
  {
    scene.Mapper->AddClippingPlane(plane);
  }
  if (crop)
  {
    scene.Mapper->CroppingOn();
    // Every region but the middle one, which holds the plate.
    scene.Mapper->SetCroppingRegionPlanes(-0.25, 0.25, -0.25, 0.25, 0.2, 0.4);
    scene.Mapper->SetCroppingRegionFlags(0x7ffffff & ~(1 << 13));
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
  // box the same; each cut volume is compared with the same cut without the
  // plate, so the slices (which tight slicing fits to the cut) match too.
  auto withPlate = dovrTest::MakePlateAndBackdrop(48, 0.2, 1.0f);
  auto withoutPlate = dovrTest::MakePlateAndBackdrop(48, 0.2, 1e-6f);
  const std::vector<float> reference = Render(withoutPlate, false, false);
  const std::vector<float> shadowed = Render(withPlate, false, false);
  const std::vector<float> clipped = Render(withPlate, true, false);
  const std::vector<float> cropped = Render(withPlate, false, true);
  const double plateEffect = LargestDifference(shadowed, reference);
  const double clipError = LargestDifference(clipped, Render(withoutPlate, true, false));
  const double cropError = LargestDifference(cropped, Render(withoutPlate, false, true));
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
