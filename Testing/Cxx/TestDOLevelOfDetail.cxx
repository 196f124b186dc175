// Interactive level of detail: while the render window asks for a frame rate
// the mapper cannot reach, the slices spread (up to MaximumLODFactor) and the
// disk uses half its taps; at VTK's still update rate, and with
// AutoAdjustSampleDistances off, every frame is at full quality.
#include "dovrTestScene.h"

int TestDOLevelOfDetail(int, char*[])
{
  int failures = 0;
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head, 128, 128);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.FrontView();
  vtkDirectionalOcclusionVolumeMapper* m = scene.Mapper;

  scene.Window->SetDesiredUpdateRate(0.0001); // VTK's still update rate
  scene.Window->Render();
  const double full = m->GetLastRenderStatistics().SampleDistance;
  const int fullSlices = m->GetLastRenderStatistics().NumberOfSlices;

  // 10000 frames per second: no frame is fast enough.
  scene.Window->SetDesiredUpdateRate(10000.0);
  for (int i = 0; i < 4; ++i)
  {
    scene.Window->Render();
  }
  const double interactive = m->GetLastRenderStatistics().SampleDistance;
  const double factor = m->GetLastRenderStatistics().LODFactor;
  const int interactiveSlices = m->GetLastRenderStatistics().NumberOfSlices;
  std::cout << "still: sample distance " << full << ", " << fullSlices
            << " slices; interactive: " << interactive << " (x" << factor << "), "
            << interactiveSlices << " slices\n";
  if (!(factor > 1.0) || !(factor <= m->GetMaximumLODFactor()) ||
    std::abs(interactive - factor * full) > 1e-9 * full || !(interactiveSlices < fullSlices))
  {
    std::cerr << "ERROR: the slices did not spread while interactive\n";
    ++failures;
  }

  m->AutoAdjustSampleDistancesOff();
  scene.Window->Render();
  if (m->GetLastRenderStatistics().SampleDistance != full ||
    m->GetLastRenderStatistics().LODFactor != 1.0)
  {
    std::cerr << "ERROR: AutoAdjustSampleDistances off still changed the slices\n";
    ++failures;
  }
  m->AutoAdjustSampleDistancesOn();
  scene.Window->Render();
  scene.Window->SetDesiredUpdateRate(0.0001);
  scene.Window->Render();
  std::cout << "back at rest: sample distance " << m->GetLastRenderStatistics().SampleDistance
            << "\n";
  if (m->GetLastRenderStatistics().SampleDistance != full ||
    m->GetLastRenderStatistics().NumberOfSlices != fullSlices)
  {
    std::cerr << "ERROR: full quality did not come back at rest\n";
    ++failures;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
