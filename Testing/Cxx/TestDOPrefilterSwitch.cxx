// PrefilterOcclusionExtinction: with coarse occlusion (f = 4) and slabs
// classified at their middle (PreIntegration off), turning the 2^3-voxel
// extinction average off must change the picture (the occlusion passes then
// point-sample); at full resolution (f = 1, where no prefilter runs), and
// with pre-integrated slabs (which take precedence), it must change nothing.
#include "dovrTestScene.h"

#include "vtkFloatArray.h"
#include "vtkPointData.h"

namespace
{
std::vector<float> Capture(dovrTest::Scene& scene)
{
  scene.Window->Render();
  vtkFloatArray* pixels =
    vtkFloatArray::SafeDownCast(scene.Mapper->GetFloatImage()->GetPointData()->GetScalars());
  return std::vector<float>(pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetSize());
}
}

int TestDOPrefilterSwitch(int, char*[])
{
  int failures = 0;
  // A ball whose shell is about a voxel thick: where the average and point
  // samples differ most.
  auto ball = dovrTest::MakeBall(40);
  dovrTest::Scene scene(ball, 96, 96);
  vtkNew<vtkPiecewiseFunction> shell;
  shell->AddPoint(0.0, 0.0);
  shell->AddPoint(0.45, 0.0);
  shell->AddPoint(0.5, 1.0);
  shell->AddPoint(0.55, 0.0);
  shell->AddPoint(1.0, 0.0);
  dovrTest::ApplyWhite(scene.Property);
  scene.Property->SetScalarOpacity(shell);
  scene.Mapper->CaptureFloatImageOn();
  scene.Mapper->SetConeAngle(45.0);
  scene.Renderer->ResetCamera();
  dovrTest::ErrorCatcher catcher(scene.Mapper);

  // Pre-integrated slabs (the default for one component and a 1D function)
  // take precedence: the occlusion passes then pre-integrate as the eye
  // pass does, and the prefilter is not used.
  scene.Mapper->SetOcclusionImageSampleDistance(4);
  const std::vector<float> preintegratedOn = Capture(scene);
  scene.Mapper->PrefilterOcclusionExtinctionOff();
  const std::vector<float> preintegratedOff = Capture(scene);
  scene.Mapper->PrefilterOcclusionExtinctionOn();
  const double preintegrated = dovrTest::MaxDifference(preintegratedOn, preintegratedOff);
  dovrTest::Check(failures, "f=4, pre-integrated: the switch changes nothing",
    preintegrated == 0.0 && scene.Mapper->GetLastRenderStatistics().PreIntegrated,
    "largest difference " + std::to_string(preintegrated));

  scene.Mapper->PreIntegrationOff();
  const std::vector<float> coarseOn = Capture(scene);
  scene.Mapper->PrefilterOcclusionExtinctionOff();
  const std::vector<float> coarseOff = Capture(scene);
  const double coarse = dovrTest::MaxDifference(coarseOn, coarseOff);
  dovrTest::Check(failures, "f=4: the switch changes the occlusion", coarse > 1e-3,
    "largest difference " + std::to_string(coarse));

  scene.Mapper->SetOcclusionImageSampleDistance(1);
  const std::vector<float> fineOff = Capture(scene);
  scene.Mapper->PrefilterOcclusionExtinctionOn();
  const std::vector<float> fineOn = Capture(scene);
  const double fine = dovrTest::MaxDifference(fineOn, fineOff);
  dovrTest::Check(failures, "f=1: the switch changes nothing", fine == 0.0,
    "largest difference " + std::to_string(fine));
  dovrTest::Check(failures, "something was drawn",
    scene.Mapper->GetLastRenderStatistics().NumberOfSlices > 0,
    std::to_string(scene.Mapper->GetLastRenderStatistics().NumberOfSlices) + " slices");
  dovrTest::Check(failures, "no VTK error", catcher.Count == 0, catcher.Last);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
