// Every blend mode of vtkVolumeMapper but composite against vtkOpenGLGPUVolumeRayCastMapper
// on the same scene (the Marschner-Lobb signal, 64^3, 96^2 pixels, the same
// sample distance, jittering off in both), and what each mode must not do:
// - maximum, minimum, average, additive and isosurface images are within an
//   RMSE of VTK's that sampling explains: our samples lie on view-aligned
//   slices, VTK's along each ray from the box's entry, and where the signal
//   changes within a sample distance the two pick different samples; at
//   half the sample distance (both mappers) each RMSE falls (by about half,
//   isosurfaces by a third), so the two converge to one picture; composite
//   is not compared (the model differs: this mapper adds directional
//   occlusion);
// - each mode's picture differs from the composite one and from the others;
// - the projections run no occlusion pass, skip nothing at opacity 0.998
//   (SkippedSlices 0) and do not change with EmptySpaceSkipping,
//   EarlyRayTermination and TightSlicing off (a MIP does not stop early);
// - additive and isosurfaces, which do skip empty space, give the same
//   picture with skipping off;
// - directional occlusion changes none of the projections and the slice;
//   it darkens the isosurfaces (never brightens them) and, off, leaves the
//   plain isosurfaces compared with VTK's;
// - isosurfaces with Shade on are shaded (they differ from the plain ones);
// - the isosurface mode without values draws nothing and warns;
// - a slice without a vtkPlane, several volumes or a 2D transfer function
//   with a blend mode other than composite are refused with one error.
#include "dovrTestScene.h"

#include "vtkContourValues.h"
#include "vtkDirectionalOcclusionMultiVolume.h"
#include "vtkImageData.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPlane.h"

#include <cstdio>
#include <map>

namespace
{
int failures = 0;

void Check(const char* what, bool ok, const std::string& detail)
{
  dovrTest::Check(failures, what, ok, detail);
}

using dovrTest::Number;
using dovrTest::RMSE;

struct Mode
{
  int Blend;
  const char* Name;
  double Bound; // RMSE against VTK's ray caster
};

// At the voxel spacing, measured on llvmpipe (the RMSE printed below): MIP
// 0.0104, MinIP 0.0111, average 0.0059, additive 0.0199, isosurfaces
// 0.0469 (their silhouettes: a crossing a sample away lands on the next
// pixel), slice 0.0085 (bilinear interpolation in 8 bits); at half of it
// 0.0068, 0.0077, 0.0027, 0.0094 and 0.0336. The bounds leave about half as
// much again.
const Mode Modes[] = {
  { vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, "maximum intensity", 0.016 },
  { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, "minimum intensity", 0.017 },
  { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, "average intensity", 0.009 },
  { vtkVolumeMapper::ADDITIVE_BLEND, "additive", 0.03 },
  { vtkVolumeMapper::ISOSURFACE_BLEND, "isosurface", 0.07 },
  { vtkVolumeMapper::SLICE_BLEND, "slice", 0.02 },
};
}

int TestDOBlendModes(int, char*[])
{
  auto signal = dovr::MakeMarschnerLobb(64);
  dovrTest::Scene scene(signal, 96, 96);
  vtkDirectionalOcclusionVolumeMapper* m = scene.Mapper;
  m->UseJitteringOff();

  // Colour ramp; opacity never zero above 0.3, so the minimum shows something,
  // and zero below, so blocks of low values are empty.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 0.9);
  color->AddRGBPoint(0.5, 0.9, 0.8, 0.3);
  color->AddRGBPoint(1.0, 1.0, 0.3, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.3, 0.0);
  opacity->AddPoint(0.31, 0.3);
  opacity->AddPoint(1.0, 0.9);
  scene.Property->SetColor(color);
  scene.Property->SetScalarOpacity(opacity);
  scene.Property->SetScalarOpacityUnitDistance(0.1);
  scene.Property->SetInterpolationTypeToLinear();
  scene.Property->GetIsoSurfaceValues()->SetValue(0, 0.45);
  scene.Property->GetIsoSurfaceValues()->SetValue(1, 0.75);
  vtkNew<vtkPlane> slicePlane;
  slicePlane->SetOrigin(0.1, 0.0, 0.0);
  slicePlane->SetNormal(1.0, 0.3, 0.2);
  scene.Property->SetSliceFunction(slicePlane);

  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.6, -1.0, 0.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.Renderer->ResetCamera();
  scene.Renderer->ResetCameraClippingRange();

  // VTK's ray caster on the same property, at the mapper's sample distance.
  const double spacing = signal->GetSpacing()[0];
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> ray;
  ray->SetInputData(signal);
  ray->AutoAdjustSampleDistancesOff();
  ray->LockSampleDistanceToInputSpacingOff();
  ray->SetSampleDistance(static_cast<float>(spacing));
  ray->UseJitteringOff();

  auto renderRay = [&](int blend, double sampleDistance)
  {
    ray->SetBlendMode(blend);
    ray->SetSampleDistance(static_cast<float>(sampleDistance));
    return scene.With(ray, [&] { return scene.RenderRGB(); });
  };

  m->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
  const std::vector<float> composite = scene.RenderRGB();
  // VTK's isosurfaces have no occlusion: compared without.
  m->DirectionalOcclusionOff();
  m->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  const std::vector<float> isoWithoutOcclusion = scene.RenderRGB();
  m->DirectionalOcclusionOn();
  std::map<int, std::vector<float>> ours;
  for (const Mode& mode : Modes)
  {
    dovrTest::ErrorCatcher errors(m);
    m->SetBlendMode(mode.Blend);
    const bool iso = mode.Blend == vtkVolumeMapper::ISOSURFACE_BLEND;
    // Directional occlusion on (the default): ignored but by isosurfaces.
    const std::vector<float> withOcclusion = scene.RenderRGB();
    const vtkDORenderStatistics occludedStats = m->GetLastRenderStatistics();
    m->DirectionalOcclusionOff();
    const std::vector<float> image = scene.RenderRGB();
    const vtkDORenderStatistics stats = m->GetLastRenderStatistics();
    if (!iso)
    {
      Check(mode.Name,
        dovrTest::MaxDifference(image, withOcclusion) == 0.0 && occludedStats.OcclusionPasses == 0,
        "directional occlusion is ignored: the picture changes by " +
          Number(dovrTest::MaxDifference(image, withOcclusion)) + ", " +
          std::to_string(occludedStats.OcclusionPasses) + " occlusion passes");
    }
    else
    {
      // Occlusion only darkens; off it is the plain isosurfaces.
      double brighter = 0.0;
      for (size_t i = 0; i < image.size(); ++i)
      {
        brighter = std::max(brighter, double(withOcclusion[i] - image[i]));
      }
      Check(mode.Name,
        occludedStats.OcclusionPasses > 0 &&
          dovrTest::Mean(withOcclusion) < dovrTest::Mean(image) - 0.01 && brighter <= 2.0 / 255 &&
          dovrTest::MaxDifference(image, isoWithoutOcclusion) == 0.0,
        "directional occlusion darkens the isosurfaces: mean " +
          Number(dovrTest::Mean(withOcclusion)) + " against " + Number(dovrTest::Mean(image)) +
          " without (" + std::to_string(occludedStats.OcclusionPasses) +
          " occlusion passes), nowhere brighter by more than " + Number(brighter));
    }
    const std::vector<float> vtk = renderRay(mode.Blend, spacing);
    const double rmse = RMSE(image, vtk);
    // Both at half the sample distance: closer.
    m->SetSampleDistance(0.5 * spacing);
    const double finer = RMSE(scene.RenderRGB(), renderRay(mode.Blend, 0.5 * spacing));
    m->SetSampleDistance(0.0);
    // A slice is one sample per ray: the sample distance does not matter.
    if (mode.Blend != vtkVolumeMapper::SLICE_BLEND)
    {
      Check(mode.Name, finer < 0.8 * rmse,
        "at half the sample distance the RMSE falls to " + Number(finer));
    }
    Check(mode.Name, errors.Count == 0 && rmse < mode.Bound,
      "RMSE against vtkOpenGLGPUVolumeRayCastMapper " + Number(rmse) + " (bound " +
        Number(mode.Bound) + "), mean " + Number(dovrTest::Mean(image)) + " vs " +
        Number(dovrTest::Mean(vtk)) + ", " + std::to_string(errors.Count) + " errors");
    Check(mode.Name, RMSE(image, composite) > 0.02 && dovrTest::Mean(image) > 0.02,
      "differs from the composite picture by RMSE " + Number(RMSE(image, composite)));
    Check(mode.Name, stats.OcclusionPasses == 0 && stats.SkippedSlices == 0,
      std::to_string(stats.OcclusionPasses) + " occlusion passes, " +
        std::to_string(stats.SkippedSlices) + " slices skipped");
    ours[mode.Blend] = image;

    // Nothing that skips work changes the picture.
    m->EmptySpaceSkippingOff();
    m->EarlyRayTerminationOff();
    m->TightSlicingOff();
    const std::vector<float> unskipped = scene.RenderRGB();
    m->EmptySpaceSkippingOn();
    m->EarlyRayTerminationOn();
    m->TightSlicingOn();
    m->DirectionalOcclusionOn();
    const double tolerance = mode.Blend == vtkVolumeMapper::ISOSURFACE_BLEND ? 0.002 : 1.5 / 255;
    Check(mode.Name,
      dovrTest::MaxDifference(image, unskipped) <= 1.5 / 255 || RMSE(image, unskipped) < tolerance,
      "skipping off changes it by at most " + Number(dovrTest::MaxDifference(image, unskipped)) +
        ", RMSE " + Number(RMSE(image, unskipped)));
  }
  for (const Mode& a : Modes)
  {
    for (const Mode& b : Modes)
    {
      if (a.Blend < b.Blend)
      {
        const double d = RMSE(ours[a.Blend], ours[b.Blend]);
        Check(
          "modes differ", d > 0.01, std::string(a.Name) + " vs " + b.Name + ": RMSE " + Number(d));
      }
    }
  }

  // Shaded isosurfaces.
  m->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
  scene.Property->ShadeOn();
  const std::vector<float> shaded = scene.RenderRGB();
  scene.Property->ShadeOff();
  Check("shaded isosurfaces", RMSE(shaded, ours[vtkVolumeMapper::ISOSURFACE_BLEND]) > 0.02,
    "differ from the plain ones by RMSE " +
      Number(RMSE(shaded, ours[vtkVolumeMapper::ISOSURFACE_BLEND])));

  // No isosurface values: nothing drawn, one warning, no error.
  {
    vtkNew<vtkVolumeProperty> bare;
    bare->DeepCopy(scene.Property);
    bare->GetIsoSurfaceValues()->SetNumberOfContours(0);
    scene.Volume->SetProperty(bare);
    dovrTest::ErrorCatcher errors(m);
    int warnings = 0;
    vtkNew<vtkCallbackCommand> onWarning;
    onWarning->SetClientData(&warnings);
    onWarning->SetCallback(
      [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
    const unsigned long tag = m->AddObserver(vtkCommand::WarningEvent, onWarning);
    m->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND);
    m->EmptySpaceSkippingOff();
    const std::vector<float> background = [&]
    {
      vtkNew<vtkPiecewiseFunction> none;
      none->AddPoint(0.0, 0.0);
      none->AddPoint(1.0, 0.0);
      bare->SetScalarOpacity(none);
      std::vector<float> image = scene.RenderRGB();
      bare->SetScalarOpacity(opacity);
      return image;
    }();
    m->EmptySpaceSkippingOn();
    m->SetBlendMode(vtkVolumeMapper::ISOSURFACE_BLEND);
    const std::vector<float> image = scene.RenderRGB();
    m->RemoveObserver(tag);
    scene.Volume->SetProperty(scene.Property);
    Check("isosurface without values",
      errors.Count == 0 && warnings == 1 && dovrTest::MaxDifference(image, background) < 1.0 / 255,
      std::to_string(warnings) + " warnings, " + std::to_string(errors.Count) +
        " errors, differs from the background by " +
        Number(dovrTest::MaxDifference(image, background)));
  }

  // Refused: a slice without a plane, a 2D transfer function and several volumes.
  {
    dovrTest::ErrorCatcher errors(m);
    m->SetBlendMode(vtkVolumeMapper::SLICE_BLEND);
    scene.Property->SetSliceFunction(nullptr);
    scene.Window->Render();
    scene.Property->SetSliceFunction(slicePlane);
    Check("slice blend without a plane refused", errors.Count == 1, errors.Last);
  }
  {
    dovrTest::ErrorCatcher errors(m);
    m->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
    scene.Property->SetTransferFunctionModeTo2D();
    scene.Window->Render();
    scene.Property->SetTransferFunctionModeTo1D();
    Check("2D transfer function with MIP refused", errors.Count == 1, errors.Last);
  }
  {
    vtkNew<vtkDirectionalOcclusionMultiVolume> multi;
    vtkNew<vtkVolume> second;
    second->SetProperty(scene.Property);
    multi->SetVolume(scene.Volume, 0);
    multi->SetVolume(second, 1);
    m->SetInputDataObject(1, signal);
    multi->SetMapper(m);
    scene.Renderer->RemoveVolume(scene.Volume);
    scene.Renderer->AddVolume(multi);
    dovrTest::ErrorCatcher errors(m);
    scene.Window->Render();
    Check("several volumes with MIP refused", errors.Count >= 1, errors.Last);
    scene.Renderer->RemoveVolume(multi);
    m->RemoveAllInputConnections(1);
  }
  ray->ReleaseGraphicsResources(scene.Window);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
