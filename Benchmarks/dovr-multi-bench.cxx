// dovr-multi-bench: what more volumes and more components cost. On the CT
// head seen from the front, every configuration covers the same screen
// footprint (each volume is the head on the same grid and placement):
//   - 1 volume, plain vtkVolume (empty-space skipping on, as by default);
//   - 1 volume without empty-space skipping (what a multi-volume runs with);
//   - 1, 2 and 3 volumes in one vtkDirectionalOcclusionMultiVolume (the skin,
//     bone and again skin presets, each at 1/n of its extinction so the
//     pictures stay alike), on the first one's grid (rays jump over blocks
//     empty in all of them) and with the later ones turned by half a degree
//     about the centre (grids not aligned: no jumps);
//   - 1 component against 4 components, independent (each its own functions
//     at a quarter of the extinction) and dependent (RGB given, opacity from
//     the fourth).
// Each row is the median ms/frame over --frames frames of each of --rounds
// rounds (glFinish after each frame); the configurations alternate per round.
#include "dovrBenchOptions.h"
#include "dovrInput.h"
#include "dovrPresets.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDirectionalOcclusionMultiVolume.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{

// One configuration: a renderer with its props, and the mapper to read back.
struct Config
{
  std::string Name;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkDirectionalOcclusionVolumeMapper> Mapper;
  std::vector<double> Times;
};

// The CT head copied into `components` interleaved components (RGB ramps
// and the CT last when `rgb`).
vtkSmartPointer<vtkImageData> Components(vtkImageData* ct, int components, bool rgb)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(ct);
  out->AllocateScalars(rgb ? VTK_UNSIGNED_CHAR : VTK_SHORT, components);
  vtkDataArray* in = ct->GetPointData()->GetScalars();
  vtkDataArray* target = out->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const double hu = std::min(3071.0, std::max(-1024.0, in->GetComponent(i, 0)));
    for (int c = 0; c < components; ++c)
    {
      const bool last = c == components - 1;
      target->SetComponent(
        i, c, rgb ? (last ? std::round((hu + 1024.0) * 255.0 / 4095.0) : 200.0) : hu);
    }
  }
  return out;
}
}

int main(int argc, char* argv[])
{
  dovr::BenchOptions options;
  if (!options.Parse(argc, argv))
  {
    return 2;
  }
  const int size = options.Size, frames = options.Frames, rounds = options.Rounds;

  vtkSmartPointer<vtkImageData> ct = options.LoadCTHead("dovr-multi-bench");
  if (!ct)
  {
    return 1;
  }
  const double ctRange[2] = { -1024.0, 3071.0 };
  const double h = dovr::SmallestSpacing(ct);
  // A preset at 1/share of its extinction (unit distance times share).
  auto property = [&](const std::string& preset, double share)
  {
    auto p = vtkSmartPointer<vtkVolumeProperty>::New();
    dovr::ApplyTransferFunction(dovr::MakePreset(preset, ctRange), h, p);
    p->SetScalarOpacityUnitDistance(p->GetScalarOpacityUnitDistance() * share);
    return p;
  };
  const std::vector<std::string> presets = { "ct-skin", "ct-bone", "ct-skin" };

  std::vector<Config> configs;
  auto add =
    [&](const std::string& name, vtkDirectionalOcclusionVolumeMapper* mapper, vtkVolume* prop)
  {
    Config c;
    c.Name = name;
    c.Renderer = vtkSmartPointer<vtkRenderer>::New();
    c.Renderer->SetBackground(0.1, 0.1, 0.15);
    c.Renderer->AddVolume(prop);
    c.Mapper = mapper;
    vtkCamera* camera = c.Renderer->GetActiveCamera();
    camera->SetPosition(0.0, 1.0, 0.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    c.Renderer->ResetCamera();
    camera->Zoom(1.3);
    c.Renderer->ResetCameraClippingRange();
    configs.push_back(c);
  };
  std::vector<vtkSmartPointer<vtkObject>> keep;
  auto single =
    [&](const std::string& name, vtkImageData* image, vtkVolumeProperty* p, bool emptySpace)
  {
    auto mapper = vtkSmartPointer<vtkDirectionalOcclusionVolumeMapper>::New();
    mapper->SetInputData(image);
    mapper->SetEmptySpaceSkipping(emptySpace);
    auto volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetMapper(mapper);
    volume->SetProperty(p);
    keep.push_back(volume);
    add(name, mapper, volume);
  };
  single("1 volume", ct, property("ct-skin", 1.0), true);
  single("1 volume, no empty-space skipping", ct, property("ct-skin", 1.0), false);
  // The later volumes on the first one's grid, or turned by half a degree
  // about the head's centre (the same footprint, grids no longer aligned).
  double centre[3];
  ct->GetCenter(centre);
  auto multiVolume = [&](int n, bool turned)
  {
    auto mapper = vtkSmartPointer<vtkDirectionalOcclusionVolumeMapper>::New();
    auto multi = vtkSmartPointer<vtkDirectionalOcclusionMultiVolume>::New();
    multi->SetMapper(mapper);
    for (int v = 0; v < n; ++v)
    {
      mapper->SetInputDataObject(v, ct);
      auto member = vtkSmartPointer<vtkVolume>::New();
      member->SetProperty(property(presets[v], n));
      if (turned && v > 0)
      {
        member->SetOrigin(centre);
        member->RotateZ(0.5 * v);
      }
      multi->SetVolume(member, v);
    }
    keep.push_back(multi);
    add(std::to_string(n) + (n == 1 ? " volume" : " volumes") + " in a multi-volume" +
        (turned ? ", later ones turned 0.5 deg" : ""),
      mapper, multi);
  };
  for (int n = 1; n <= 3; ++n)
  {
    multiVolume(n, false);
  }
  multiVolume(2, true);
  multiVolume(3, true);
  auto four = Components(ct, 4, false);
  auto independent = vtkSmartPointer<vtkVolumeProperty>::New();
  for (int c = 0; c < 4; ++c)
  {
    auto p = property(presets[c % 3], 4.0);
    independent->SetColor(c, p->GetRGBTransferFunction());
    independent->SetScalarOpacity(c, p->GetScalarOpacity());
    independent->SetScalarOpacityUnitDistance(c, p->GetScalarOpacityUnitDistance());
  }
  independent->SetInterpolationTypeToLinear();
  single("4 independent components", four, independent, true);
  auto rgba = Components(ct, 4, true);
  auto dependent = property("ct-skin", 1.0);
  {
    // The skin preset's opacity, moved to the 0..255 scale of the fourth component.
    vtkPiecewiseFunction* hu = dependent->GetScalarOpacity();
    vtkNew<vtkPiecewiseFunction> scaled;
    for (int i = 0; i < hu->GetSize(); ++i)
    {
      double node[4];
      hu->GetNodeValue(i, node);
      scaled->AddPoint((node[0] + 1024.0) * 255.0 / 4095.0, node[1]);
    }
    dependent->SetScalarOpacity(scaled);
    dependent->IndependentComponentsOff();
  }
  single("4 dependent components (RGBA)", rgba, dependent, true);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  for (int round = 0; round < rounds; ++round)
  {
    for (Config& c : configs)
    {
      window->AddRenderer(c.Renderer);
      window->Render(); // warm: programs, uploads
      glFinish();
      for (int f = 0; f < frames; ++f)
      {
        const auto start = std::chrono::steady_clock::now();
        window->Render();
        glFinish();
        c.Times.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
      }
      window->RemoveRenderer(c.Renderer);
    }
  }
  std::cout << "config,ms_per_frame,ratio_vs_1_volume,slices\n";
  double one = 0.0;
  for (Config& c : configs)
  {
    std::sort(c.Times.begin(), c.Times.end());
    const double median = c.Times[c.Times.size() / 2];
    one = one > 0.0 ? one : median;
    std::cout << c.Name << "," << std::fixed << std::setprecision(2) << median << ","
              << median / one << "," << c.Mapper->GetLastRenderStatistics().NumberOfSlices << "\n";
  }
  for (Config& c : configs)
  {
    c.Mapper->ReleaseGraphicsResources(window);
  }
  return 0;
}
