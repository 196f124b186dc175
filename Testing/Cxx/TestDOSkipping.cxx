// What a frame skips, asserted through the mapper's counters, and that
// skipping does not change the picture:
// - a fully transparent transfer function draws no slices (every block empty);
// - empty-space skipping finds empty blocks and leaves the picture alone;
// - a clipping plane removing half the volume about halves the pixel-slices
//   (tight slicing), and does not with TightSlicing off;
// - an opaque volume stops early: slices are skipped once every ray has
//   reached the termination opacity, and the picture changes by less than
//   what was left (1 - 0.998);
// - ConeAngle 0 and DirectionalOcclusion off run no occlusion passes;
// - between a plate and a backdrop (the cone's halo is the whole signal),
//   straight-line occlusion updates over the empty gap are skipped, and so
//   are eye passes of empty groups; the picture differs from the unskipped
//   one by RMSE < 2e-3 (1% of its mean), the numerical blur of one bilinear
//   read per skipped update, which TestDOAgainstReference shows takes it
//   closer to the model; the eye passes' skipping changes nothing; the disk
//   blur skips no update.
#include "dovrTestScene.h"

#include "vtkPlane.h"

namespace
{
int failures = 0;

void Check(const char* what, bool ok, const std::string& detail)
{
  dovrTest::Check(failures, what, ok, detail);
}
}

int TestDOSkipping(int, char*[])
{
  auto ball = dovrTest::MakeBall(48);
  dovrTest::Scene scene(ball, 64, 64);
  dovrTest::ApplyWhite(scene.Property, 1.0, 0.3);
  scene.Mapper->UseJitteringOff();
  scene.FrontView(1.0);
  vtkDirectionalOcclusionVolumeMapper* m = scene.Mapper;

  // Transparent everywhere.
  {
    vtkNew<vtkPiecewiseFunction> none;
    none->AddPoint(0.0, 0.0);
    none->AddPoint(1.0, 0.0);
    vtkSmartPointer<vtkPiecewiseFunction> kept = scene.Property->GetScalarOpacity();
    scene.Property->SetScalarOpacity(none);
    scene.Window->Render();
    Check("transparent transfer function",
      m->GetLastRenderStatistics().NumberOfSlices == 0 &&
        m->GetLastRenderStatistics().EmptyBlocks == m->GetLastRenderStatistics().Blocks &&
        m->GetLastRenderStatistics().Blocks > 0,
      std::to_string(m->GetLastRenderStatistics().NumberOfSlices) + " slices, " +
        std::to_string(m->GetLastRenderStatistics().EmptyBlocks) + " of " +
        std::to_string(m->GetLastRenderStatistics().Blocks) + " blocks empty");
    scene.Property->SetScalarOpacity(kept);
  }

  // Empty-space skipping: a ball in one octant. Same picture with and
  // without; empty blocks found, slices and rectangle cut to the octant.
  {
    auto octant = dovrTest::MakeBall(48);
    float* v = static_cast<float*>(octant->GetScalarPointer());
    for (int k = 0; k < 48; ++k)
    {
      for (int j = 0; j < 48; ++j)
      {
        for (int i = 0; i < 48; ++i)
        {
          if (i < 28 || j < 28 || k < 28)
          {
            v[(k * 48 + j) * 48 + i] = 0.0f;
          }
        }
      }
    }
    octant->Modified();
    m->SetInputData(octant);
    const std::vector<float> skipping = scene.RenderFloat();
    const double skippedPixelSlices = m->GetLastRenderStatistics().PixelSlices;
    const int emptyBlocks = m->GetLastRenderStatistics().EmptyBlocks;
    m->EmptySpaceSkippingOff();
    const std::vector<float> full = scene.RenderFloat();
    const double fullPixelSlices = m->GetLastRenderStatistics().PixelSlices;
    m->EmptySpaceSkippingOn();
    m->SetInputData(ball);
    const double difference = dovrTest::MaxDifference(skipping, full);
    Check("empty-space skipping",
      emptyBlocks > 0 && difference < 1e-5 && skippedPixelSlices < 0.5 * fullPixelSlices,
      std::to_string(emptyBlocks) + " of " + std::to_string(m->GetLastRenderStatistics().Blocks) +
        " blocks empty; pixel-slices " + std::to_string(skippedPixelSlices) + " against " +
        std::to_string(fullPixelSlices) + " without; largest difference " +
        std::to_string(difference));
  }

  // A clipping plane through the middle, facing the camera: the back half of
  // the slices and, seen from the front, the same rectangle.
  {
    scene.Window->Render();
    const double whole = m->GetLastRenderStatistics().PixelSlices;
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.0, 0.0, 0.0);
    plane->SetNormal(0.0, 1.0, 0.0); // keeps the half toward the camera (+y)
    m->AddClippingPlane(plane);
    const std::vector<float> tight = scene.RenderFloat();
    const double halved = m->GetLastRenderStatistics().PixelSlices;
    m->TightSlicingOff();
    const std::vector<float> loose = scene.RenderFloat();
    const double unchanged = m->GetLastRenderStatistics().PixelSlices;
    m->TightSlicingOn();
    m->RemoveAllClippingPlanes();
    const double ratio = halved / whole;
    const double difference = dovrTest::MaxDifference(tight, loose);
    Check("clipping plane removing half",
      ratio > 0.35 && ratio < 0.65 && unchanged >= 0.95 * whole && difference < 2e-2,
      "pixel-slices x" + std::to_string(ratio) + " (TightSlicing off: x" +
        std::to_string(unchanged / whole) + "), tight against loose picture " +
        std::to_string(difference));
  }

  // An opaque block seen face on fills its screen rectangle: every ray stops
  // within a few slices. Groups of 16 slices, so the sweep can stop early.
  {
    auto block = dovrTest::MakeBall(16);
    float* v = static_cast<float*>(block->GetScalarPointer());
    std::fill(v, v + 16 * 16 * 16, 1.0f);
    block->Modified();
    dovrTest::Scene opaque(block, 48, 48);
    dovrTest::ApplyWhite(opaque.Property, 1.0, 0.9);
    opaque.Mapper->UseJitteringOff();
    opaque.Mapper->SetSlicesPerPass(16);
    opaque.Mapper->SetSampleDistance(1.0 / 60);
    vtkCamera* camera = opaque.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetPosition(0.0, 0.0, 5.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    opaque.Renderer->ResetCamera();
    const std::vector<float> stopped = opaque.RenderFloat();
    const int skipped = opaque.Mapper->GetLastRenderStatistics().SkippedSlices;
    const int drawn = opaque.Mapper->GetLastRenderStatistics().NumberOfSlices;
    opaque.Mapper->EarlyRayTerminationOff();
    const std::vector<float> all = opaque.RenderFloat();
    const int allSlices = opaque.Mapper->GetLastRenderStatistics().NumberOfSlices;
    const double difference = dovrTest::MaxDifference(stopped, all);
    Check("opaque volume terminates early",
      skipped > 0 && drawn + skipped == allSlices && difference < 2.1e-3,
      std::to_string(drawn) + " slices drawn, " + std::to_string(skipped) + " skipped of " +
        std::to_string(allSlices) + "; largest difference " + std::to_string(difference));
  }

  // Occlusion passes only where a cone needs them.
  scene.Window->Render();
  const int wide = m->GetLastRenderStatistics().OcclusionPasses;
  m->SetConeAngle(0.0);
  scene.Window->Render();
  const int cone0 = m->GetLastRenderStatistics().OcclusionPasses;
  m->SetConeAngle(30.0);
  m->DirectionalOcclusionOff();
  scene.Window->Render();
  const int off = m->GetLastRenderStatistics().OcclusionPasses;
  m->DirectionalOcclusionOn();
  Check("occlusion passes", wide > 0 && cone0 == 0 && off == 0,
    std::to_string(wide) + " at 30 degrees, " + std::to_string(cone0) + " at 0, " +
      std::to_string(off) + " with occlusion off");

  // The empty gap between a plate and its backdrop, in perspective.
  {
    auto plate = dovrTest::MakePlateAndBackdrop(48, 0.2, 1.0f);
    dovrTest::Scene halo(plate, 64, 64);
    dovrTest::ApplyWhite(halo.Property, 1.0, 1.0);
    vtkCamera* camera = halo.Renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(0.0, 0.0, 3.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    halo.Renderer->ResetCamera();
    halo.Mapper->SetSlicesPerPass(8);
    halo.Mapper->SetSampleDistance(1.0 / 94);
    vtkDirectionalOcclusionVolumeMapper* hm = halo.Mapper;
    const std::vector<float> skipping = halo.RenderFloat();
    const vtkDORenderStatistics on = hm->GetLastRenderStatistics();
    hm->EmptySpaceSkippingOff();
    const std::vector<float> full = halo.RenderFloat();
    const vtkDORenderStatistics offStats = hm->GetLastRenderStatistics();
    hm->EmptySpaceSkippingOn();
    double sum = 0.0;
    for (size_t i = 0; i < full.size(); ++i)
    {
      sum += (skipping[i] - full[i]) * (skipping[i] - full[i]);
    }
    const double rmse = std::sqrt(sum / std::max<size_t>(1, full.size()));
    double mean = 0.0;
    for (size_t i = 0; i < full.size(); i += 4)
    {
      mean += full[i];
    }
    mean /= std::max<size_t>(1, full.size() / 4);
    hm->SetOcclusionModeToDiskBlur();
    halo.Window->Render();
    const int diskSkipped = hm->GetLastRenderStatistics().SkippedOcclusionUpdates;
    Check("occlusion updates over the empty gap",
      on.SkippedOcclusionUpdates > 1 && on.SkippedEyePasses > 0 &&
        offStats.SkippedOcclusionUpdates == 0 && offStats.SkippedEyePasses == 0 &&
        on.OcclusionPasses + on.SkippedOcclusionUpdates == offStats.OcclusionPasses &&
        rmse < 2e-3 && mean > 0.05 && diskSkipped == 0,
      std::to_string(on.SkippedOcclusionUpdates) + " of " +
        std::to_string(offStats.OcclusionPasses) + " updates and " +
        std::to_string(on.SkippedEyePasses) + " eye passes skipped (" +
        std::to_string(diskSkipped) + " updates with the disk blur); RMSE " + std::to_string(rmse) +
        " against no skipping (mean red " + std::to_string(mean) + ")");
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
