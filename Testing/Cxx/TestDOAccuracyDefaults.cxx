// The mapper's defaults against the CPU reference of the model (Accuracy/),
// on the real data at a small size: the CT head with a skin-over-bone
// function and the brain MRI, front views, cone 30 degrees, 64x64. A user
// sets nothing; also the same with the occlusion at 1/4 resolution (what the
// automatic resolution picks in larger windows) and the automatic near
// field. Each
// must stay within a bound that the defaults before
// issue 12 (disk blur, occlusion at 1/4 resolution, no near field, slabs
// classified at their middle) exceed, which that setting is checked to do
// in the same run: the test fails if the defaults regress to the old error.
#include "dovrTestScene.h"

#include "dovrImageMetrics.h"
#include "dovrReferenceRenderer.h"


namespace
{
int failures = 0;

struct Case
{
  const char* Name;
  double Bound;       // RMSE the defaults must stay under
  double CoarseBound; // the same with occlusion at 1/4 resolution (the near field's case)
};

// Soft tissue faint, the brightest tissue denser (the mri preset's shape).
void ApplyMRI(vtkVolumeProperty* property, const double range[2])
{
  const double lo = range[0];
  const double span = range[1] > range[0] ? range[1] - range[0] : 1.0;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.0, 0.0, 0.0);
  color->AddRGBPoint(lo + 0.15 * span, 0.55, 0.35, 0.30);
  color->AddRGBPoint(lo + 0.4 * span, 0.90, 0.75, 0.65);
  color->AddRGBPoint(lo + span, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.1 * span, 0.0);
  opacity->AddPoint(lo + 0.3 * span, 0.05);
  opacity->AddPoint(lo + 0.6 * span, 0.3);
  opacity->AddPoint(lo + span, 0.6);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
}

void Measure(vtkImageData* image, const Case& c, const std::function<void(vtkVolumeProperty*)>& tf)
{
  constexpr int size = 64;
  dovrTest::Scene scene(image, size, size);
  tf(scene.Property);
  scene.FrontView();
  scene.Mapper->SetConeAngle(30.0);
  scene.Window->Render();

  double spacing[3];
  image->GetSpacing(spacing);
  const double h = std::min({ spacing[0], spacing[1], spacing[2] });
  dovr::ReferenceSettings settings;
  settings.ConeAngle = 30.0;
  settings.ViewStep = h / 4;
  settings.ShadowStep = h / 2;
  settings.Directions = 64;
  std::string error;
  const dovr::ImageRGBA reference = dovr::RenderReferenceCached(
    scene.Renderer, scene.Volume, size, size, settings, "reference-cache", &error);
  if (reference.Empty())
  {
    dovrTest::Check(failures, c.Name, false, "no reference: " + error);
    return;
  }
  auto compare = [&]()
  {
    scene.Mapper->CaptureFloatImageOn();
    scene.Window->Render();
    return dovr::Compare(dovr::FromVTK(scene.Mapper->GetFloatImage()), reference);
  };
  const dovr::ErrorMetrics defaults = compare();
  const vtkDORenderStatistics used = scene.Mapper->GetLastRenderStatistics();
  // At this size the automatic occlusion resolution is full: the coarse
  // path (a larger window's) with the automatic near field, forced.
  scene.Mapper->SetOcclusionImageSampleDistance(4);
  scene.Mapper->SetNearFieldSlices(-1);
  const dovr::ErrorMetrics coarse = compare();
  const int near = scene.Mapper->GetLastRenderStatistics().NearFieldSlices;

  // The defaults before issue 12.
  scene.Mapper->SetOcclusionModeToDiskBlur();
  scene.Mapper->SetOcclusionImageSampleDistance(4);
  scene.Mapper->SetNearFieldSlices(0);
  scene.Mapper->PreIntegrationOff();
  const dovr::ErrorMetrics old = compare();

  dovrTest::Check(failures, c.Name,
    defaults.RMSE < c.Bound && coarse.RMSE < c.CoarseBound && near > 0 &&
      old.RMSE > std::max(c.Bound, c.CoarseBound),
    "defaults RMSE " + std::to_string(defaults.RMSE) + " SSIM " + std::to_string(defaults.SSIM) +
      " (occlusion texel " + std::to_string(used.OcclusionImageSampleDistance) +
      " px, near field " + std::to_string(used.NearFieldSlices) + " slabs, pre-integrated " +
      std::to_string(used.PreIntegrated) + "); bound " + std::to_string(c.Bound) +
      "; at 1/4 occlusion resolution " + std::to_string(coarse.RMSE) + " with " +
      std::to_string(near) + " near-field slabs, bound " + std::to_string(c.CoarseBound) +
      "; the old defaults " + std::to_string(old.RMSE));
}
}

int TestDOAccuracyDefaults(int, char*[])
{
  auto head = dovrTest::LoadCTHead();
  auto brain = dovrTest::LoadMetaImage("brainsmall.mhd", "brain MRI"); // 128x128x84
  if (!head || !brain)
  {
    return EXIT_FAILURE;
  }
  Measure(head, { "CT head, skin over bone", 0.02, 0.03 },
    [](vtkVolumeProperty* p) { dovrTest::ApplyCTSkin(p); });
  double range[2];
  brain->GetScalarRange(range);
  Measure(brain, { "brain MRI", 0.008, 0.012 }, [&](vtkVolumeProperty* p) { ApplyMRI(p, range); });
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
