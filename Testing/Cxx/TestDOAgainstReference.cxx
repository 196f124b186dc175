// The GPU path against the CPU reference of the model (Accuracy/), on a small
// soft ball under a parallel camera:
// - occlusion off, the slicer matches the reference emission-absorption
//   integral (V = 1) within RMSE 0.01, and halving the slice spacing halves
//   the error at least roughly;
// - the straight-line occlusion mode (full resolution, every slice, 16
//   directions) is within RMSE 0.004 of the reference DO solution at h, h/2
//   and h/4;
// - on a plate in front of a glowing backdrop (where the cone's halo is the
//   whole signal), the straight lines still converge, while Schott's disk blur
//   does not: its spread shrinks like sqrt(ds), so finer slices lose the halo
//   and its error stays (the bias floor); both are printed.
#include "dovrTestScene.h"

#include "dovrImageMetrics.h"
#include "dovrReferenceRenderer.h"

int TestDOAgainstReference(int, char*[])
{
  auto ball = dovrTest::MakeBall(32);
  dovrTest::Scene scene(ball, 48, 48);
  dovrTest::ApplyWhite(scene.Property, 1.0, 0.3);
  scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
  scene.FrontView(1.0);
  scene.Mapper->SetConeAngle(30.0);
  scene.Mapper->UseJitteringOff();
  scene.Window->Render();

  const double h = 1.0 / 31;
  dovr::ReferenceSettings settings;
  settings.ConeAngle = 30.0;
  settings.ViewStep = h / 8;
  settings.ShadowStep = h / 4;
  settings.Directions = 64;
  std::string error;
  const std::string cache = "reference-cache"; // in the test's working directory
  const dovr::ImageRGBA reference =
    dovr::RenderReferenceCached(scene.Renderer, scene.Volume, 48, 48, settings, cache, &error);
  settings.Occlusion = false;
  const dovr::ImageRGBA plain =
    dovr::RenderReferenceCached(scene.Renderer, scene.Volume, 48, 48, settings, cache, &error);
  if (reference.Empty() || plain.Empty())
  {
    return dovrTest::Fail("no reference: " + error);
  }

  auto rmse = [&](double spacing, const dovr::ImageRGBA& against)
  {
    scene.Mapper->SetSampleDistance(spacing);
    scene.Mapper->CaptureFloatImageOn();
    scene.Window->Render();
    return dovr::Compare(dovr::FromVTK(scene.Mapper->GetFloatImage()), against).RMSE;
  };

  scene.Mapper->DirectionalOcclusionOff();
  const double off[2] = { rmse(h, plain), rmse(h / 2, plain) };
  std::cout << "occlusion off vs reference: RMSE " << off[0] << " at h, " << off[1] << " at h/2\n";
  // Converging as slices halve, unless already at float precision.
  if (!(off[1] < 0.01) || !(off[1] < 0.8 * off[0] || off[0] < 1e-4))
  {
    return dovrTest::Fail("plain compositing does not match the reference integral");
  }

  scene.Mapper->DirectionalOcclusionOn();
  scene.Mapper->SetOcclusionModeToStraightLines();
  scene.Mapper->SetKernelSamples(16);
  scene.Mapper->SetOcclusionImageSampleDistance(1);
  scene.Mapper->SetSlicesPerOcclusionUpdate(1);
  const double lines[3] = { rmse(h, reference), rmse(h / 2, reference), rmse(h / 4, reference) };
  std::cout << "straight lines vs reference: RMSE " << lines[0] << ", " << lines[1] << ", "
            << lines[2] << " at h, h/2, h/4\n";

  scene.Mapper->SetOcclusionModeToDiskBlur();
  const double disk[2] = { rmse(h / 2, reference), rmse(h / 4, reference) };
  std::cout << "disk blur (16 taps, full resolution) vs reference: RMSE " << disk[0] << ", "
            << disk[1] << " at h/2, h/4\n";

  // With each slab's own occlusion of its emission (docs/model.md (8a)) the
  // slab error of this smooth ball is gone already at h: what is left
  // (about 2e-3) is 16 directions against the reference's 64 and the
  // bilinear reads of the lines. The halo scene below shows the convergence.
  if (!(std::max({ lines[0], lines[1], lines[2] }) < 0.004))
  {
    return dovrTest::Fail("the straight-line mode is not at the reference");
  }

  // The halo scene.
  auto plate = dovrTest::MakePlateAndBackdrop(48, 0.15, 1.0f);
  dovrTest::Scene halo(plate, 48, 48);
  dovrTest::ApplyWhite(halo.Property, 1.0, 1.0);
  vtkCamera* camera = halo.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 5);
  camera->SetViewUp(0, 1, 0);
  halo.Renderer->ResetCamera();
  halo.Mapper->SetConeAngle(30.0);
  halo.Mapper->UseJitteringOff();
  halo.Mapper->SetOcclusionImageSampleDistance(1);
  halo.Mapper->SetSlicesPerOcclusionUpdate(1);
  halo.Mapper->SetKernelSamples(16);
  halo.Window->Render();
  const double hp = 1.0 / 47;
  settings.Occlusion = true;
  settings.ViewStep = hp / 8;
  settings.ShadowStep = hp / 4;
  const dovr::ImageRGBA haloReference =
    dovr::RenderReferenceCached(halo.Renderer, halo.Volume, 48, 48, settings, cache, &error);
  if (haloReference.Empty())
  {
    return dovrTest::Fail("no reference: " + error);
  }
  auto haloError = [&](int mode, double spacing)
  {
    halo.Mapper->SetOcclusionMode(mode);
    halo.Mapper->SetSampleDistance(spacing);
    halo.Mapper->CaptureFloatImageOn();
    halo.Window->Render();
    return dovr::Compare(dovr::FromVTK(halo.Mapper->GetFloatImage()), haloReference).RMSE;
  };
  const int L = vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES;
  const int D = vtkDirectionalOcclusionVolumeMapper::DISK_BLUR;
  const double haloLines[2] = { haloError(L, hp), haloError(L, hp / 4) };
  const double haloDisk[2] = { haloError(D, hp), haloError(D, hp / 4) };
  std::cout << "halo scene, RMSE at h and h/4: straight lines " << haloLines[0] << ", "
            << haloLines[1] << "; disk blur " << haloDisk[0] << ", " << haloDisk[1] << "\n";
  if (!(haloLines[1] < haloLines[0]) || !(haloLines[1] < haloDisk[1]))
  {
    return dovrTest::Fail("on the halo scene the straight lines do not beat the disk blur");
  }
  // The gap between plate and backdrop is empty: its straight-line updates
  // are skipped and their shifts added to the next one's, which leaves out
  // the blur of one bilinear read per skipped update. That must not take
  // the picture farther from the model.
  halo.Mapper->EmptySpaceSkippingOff();
  const double unskipped = haloError(L, hp / 4);
  halo.Mapper->EmptySpaceSkippingOn();
  const double skipped = haloError(L, hp / 4);
  const int skippedUpdates = halo.Mapper->GetLastRenderStatistics().SkippedOcclusionUpdates;
  std::cout << "halo scene, straight lines at h/4: RMSE " << skipped << " with " << skippedUpdates
            << " updates over the gap skipped, " << unskipped << " without skipping\n";
  if (!(skippedUpdates > 0) || !(skipped <= unskipped + 1e-4))
  {
    return dovrTest::Fail("skipping the empty gap's occlusion updates moves the picture away "
                          "from the reference");
  }
  return EXIT_SUCCESS;
}
