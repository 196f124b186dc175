// dovr-skip-bench: what each kind of skipping saves. For each scene (the CT
// head with the skin preset, the same with a clipping plane removing half,
// the CT head with an opaque preset, and dense Marschner-Lobb) it renders with
// all skipping on, with each of EmptySpaceSkipping, TightSlicing and
// EarlyRayTermination off in turn, and with all three off; each row gets the
// median ms/frame of --frames frames (glFinish after each), the pixel-slices
// counter, and the RMSE and largest difference of its linear float image
// against the all-off image (skipping must not change the picture). The
// configurations alternate over --rounds rounds.
#include "dovrBenchOptions.h"
#include "dovrImageMetrics.h"
#include "dovrInput.h"
#include "dovrPresets.h"
#include "dovrSyntheticVolumes.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Scene
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  std::function<void(vtkVolumeProperty*)> TransferFunction;
  bool ClipHalf = false;
};

struct Config
{
  const char* Name;
  bool EmptySpace, Tight, Termination;
};

}

int main(int argc, char* argv[])
{
  dovr::BenchOptions options;
  if (!options.Parse(argc, argv))
  {
    return 2;
  }
  const int size = options.Size, frames = options.Frames, rounds = options.Rounds;

  vtkSmartPointer<vtkImageData> ct = options.LoadCTHead("dovr-skip-bench");
  if (!ct)
  {
    return 1;
  }
  const double ctRange[2] = { -1024.0, 3071.0 };
  const double h = dovr::SmallestSpacing(ct);
  auto preset = [&](const char* name)
  {
    return [&, name](vtkVolumeProperty* p)
    { dovr::ApplyTransferFunction(dovr::MakePreset(name, ctRange), h, p); };
  };
  std::vector<Scene> scenes;
  scenes.push_back({ "ct-skin", ct, preset("ct-skin"), false });
  scenes.push_back({ "ct-skin-clipped", ct, preset("ct-skin"), true });
  scenes.push_back({ "ct-opaque", ct,
    [&](vtkVolumeProperty* p)
    {
      dovr::ApplyTransferFunction(dovr::MakePreset("ct-skin", ctRange), h, p);
      vtkNew<vtkPiecewiseFunction> opacity; // skin and everything denser opaque
      opacity->AddPoint(-1024, 0.0);
      opacity->AddPoint(-600, 0.0);
      opacity->AddPoint(-450, 1.0);
      opacity->AddPoint(3071, 1.0);
      p->SetScalarOpacity(opacity);
    },
    false });
  scenes.push_back({ "marschner-lobb", dovr::MakeMarschnerLobb(128),
    [](vtkVolumeProperty* p)
    {
      vtkNew<vtkColorTransferFunction> color;
      color->AddRGBPoint(0.0, 0.9, 0.5, 0.3);
      color->AddRGBPoint(1.0, 1.0, 1.0, 0.9);
      vtkNew<vtkPiecewiseFunction> opacity;
      opacity->AddPoint(0.0, 0.02);
      opacity->AddPoint(0.5, 0.05);
      opacity->AddPoint(1.0, 0.2);
      p->SetColor(color);
      p->SetScalarOpacity(opacity);
      p->SetScalarOpacityUnitDistance(2.0 / 127);
      p->SetInterpolationTypeToLinear();
    },
    false });
  const Config configs[] = { { "all on", true, true, true },
    { "no empty-space skipping", false, true, true }, { "no tight slicing", true, false, true },
    { "no early termination", true, true, false }, { "all off", false, false, false } };

  vtkNew<vtkRenderWindow> window;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  std::cout << "scene,config,ms_per_frame,speedup_vs_all_off,pixel_slices,slices,skipped_slices,"
               "rmse_vs_all_off,max_vs_all_off\n";
  for (const Scene& scene : scenes)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.1, 0.1, 0.15);
    window->AddRenderer(renderer);
    vtkNew<vtkDirectionalOcclusionVolumeMapper> mapper;
    mapper->SetInputData(scene.Image);
    mapper->CaptureFloatImageOn();
    vtkNew<vtkVolumeProperty> property;
    scene.TransferFunction(property);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.0, 1.0, 0.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    camera->Zoom(1.3);
    renderer->ResetCameraClippingRange();
    if (scene.ClipHalf)
    {
      double c[3];
      scene.Image->GetCenter(c);
      vtkNew<vtkPlane> plane; // keeps the left half (x <= centre), seen from the front
      plane->SetOrigin(c);
      plane->SetNormal(-1.0, 0.0, 0.0);
      mapper->AddClippingPlane(plane);
    }
    // Rounds of all five configurations in turn, so that drift in the
    // machine's speed falls on all alike; each time is the median over all
    // frames of all rounds.
    std::vector<std::vector<double>> t(5);
    std::vector<dovr::ImageRGBA> images(5);
    std::vector<double> times(5), pixelSlices(5);
    std::vector<int> slices(5), skipped(5);
    for (int round = 0; round < rounds; ++round)
    {
      for (int c = 4; c >= 0; --c)
      {
        const Config& config = configs[c];
        mapper->SetEmptySpaceSkipping(config.EmptySpace);
        mapper->SetTightSlicing(config.Tight);
        mapper->SetEarlyRayTermination(config.Termination);
        window->Render(); // warm: programs, uploads
        glFinish();
        for (int f = 0; f < frames; ++f)
        {
          const auto start = std::chrono::steady_clock::now();
          window->Render();
          glFinish();
          t[c].push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
        }
        pixelSlices[c] = mapper->GetLastRenderStatistics().PixelSlices;
        slices[c] = mapper->GetLastRenderStatistics().NumberOfSlices;
        skipped[c] = mapper->GetLastRenderStatistics().SkippedSlices;
        images[c] = dovr::FromVTK(mapper->GetFloatImage());
      }
    }
    for (int c = 0; c < 5; ++c)
    {
      std::sort(t[c].begin(), t[c].end());
      times[c] = t[c][t[c].size() / 2];
    }
    for (int c = 0; c < 5; ++c)
    {
      const dovr::ErrorMetrics cmp = dovr::Compare(images[c], images[4]);
      std::cout << scene.Name << "," << configs[c].Name << "," << std::fixed << std::setprecision(2)
                << times[c] << "," << std::setprecision(2) << times[4] / times[c] << ","
                << std::setprecision(0) << pixelSlices[c] << "," << slices[c] << "," << skipped[c]
                << "," << std::scientific << std::setprecision(2) << cmp.RMSE << "," << cmp.MaxAbs
                << std::defaultfloat << "\n";
    }
    window->RemoveRenderer(renderer);
    mapper->ReleaseGraphicsResources(window);
  }
  return 0;
}
