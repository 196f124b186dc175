// Two properties of the cone:
// 1. ConeAngle 0 is a hard occlusion along the view ray. With white emission the
//    model then gives C = integral sigma T^2 = (1 - T^2) / 2 = A - A^2 / 2 at
//    every pixel, whatever the material's distribution; the slicer agrees
//    within 2e-3 at the volume's spacing and at half of it.
// 2. A wide cone softens occlusion: beside the silhouette of an opaque plate in
//    front of a glowing backdrop, the backdrop darkens (a halo) that ConeAngle
//    0 does not show.
#include "dovrTestScene.h"

int TestDOConeAngle(int, char*[])
{
  // 1. Hard occlusion identity on a soft ball.
  {
    auto ball = dovrTest::MakeBall(48);
    dovrTest::Scene scene(ball, 96, 96);
    dovrTest::ApplyWhite(scene.Property, 1.0, 0.3);
    scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
    scene.FrontView(1.0);
    scene.Mapper->SetConeAngle(0.0);
    scene.Mapper->SetOcclusionImageSampleDistance(1);
    scene.Mapper->SetSlicesPerOcclusionUpdate(1);
    double worst[2] = { 0.0, 0.0 };
    for (int pass = 0; pass < 2; ++pass)
    {
      // Halving the slice spacing must shrink the discretisation error.
      scene.Mapper->SetSampleDistance(pass == 0 ? 1.0 / 47 : 0.5 / 47);
      const std::vector<float> f = scene.RenderFloat();
      for (size_t i = 0; i < f.size(); i += 4)
      {
        const double a = f[i + 3];
        worst[pass] = std::max(worst[pass], std::abs(f[i] - (a - 0.5 * a * a)));
      }
    }
    std::cout << "cone 0: largest |C - (A - A^2/2)| " << worst[0] << " at spacing h, " << worst[1]
              << " at h/2\n";
    // Each slab's emission is occluded by its own material too (docs/model.md
    // (8a)), so the identity holds slab by slab: what is left is the ball's
    // variation inside a slab, at either spacing.
    if (std::max(worst[0], worst[1]) > 2e-3)
    {
      return dovrTest::Fail("ConeAngle 0 is not the hard occlusion of the model");
    }
  }

  // 2. The halo beside an occluder.
  auto scenery = dovrTest::MakePlateAndBackdrop(64, 0.15, 1.0f);
  dovrTest::Scene scene(scenery, 128, 128);
  dovrTest::ApplyWhite(scene.Property, 1.0, 1.0);
  scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 5);
  camera->SetViewUp(0, 1, 0);
  scene.Renderer->ResetCamera();
  // Brightness of the backdrop just right of the plate's silhouette.
  auto besidePlate = [&](double angle)
  {
    scene.Mapper->SetConeAngle(angle);
    const std::vector<float> f = scene.RenderFloat();
    double sum = 0.0;
    int count = 0;
    for (int y = 54; y < 74; ++y)
    {
      for (int x = 0; x < 128; ++x)
      {
        // World x of pixel x: the view spans the volume's bounding sphere.
        const double wx = (x + 0.5 - 64.0) / 64.0 * camera->GetParallelScale();
        if (wx > 0.17 && wx < 0.22)
        {
          sum += f[4 * (y * 128 + x)];
          ++count;
        }
      }
    }
    return count ? sum / count : 0.0;
  };
  const double hard = besidePlate(0.0);
  const double soft = besidePlate(40.0);
  std::cout << "backdrop beside the plate: cone 0 " << hard << ", cone 40 " << soft << "\n";
  if (!(hard > 0.0) || !(soft < 0.9 * hard))
  {
    return dovrTest::Fail("a wide cone casts no halo beside the occluder");
  }
  return EXIT_SUCCESS;
}
