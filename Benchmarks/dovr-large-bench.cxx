// dovr-large-bench: time and memory of large volumes. Builds an unsigned short
// volume of --dims voxels in memory (a soft ball with a dense shell, like
// tissue under bone, empty outside), renders it with the directional
// occlusion mapper at --size, and reports: the first frame (volume upload
// into bricks, empty-space grid, extinction volume, tables), the median of
// --frames later frames (glFinish after each), the brick grid, and the peak
// resident memory (VmHWM) before and after rendering. One volume per run, so
// the peak belongs to it: scripts/bench-large.sh runs 512^3 and
// 1024x1024x512. Progress on stderr: the upload (the mapper's ProgressEvent)
// and the later frames.
#include "dovrProgress.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// A /proc/self/status field in MiB (VmHWM: peak resident, VmRSS: resident).
double StatusMiB(const char* field)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind(field, 0) == 0)
    {
      return std::atof(line.c_str() + std::strlen(field) + 1) / 1024.0;
    }
  }
  return -1.0;
}

int Usage(const char* program)
{
  std::cerr << "Usage: " << program
            << " [--dims X Y Z] [--size W H] [--frames N] [--brick-limit MiB]\n"
               "  defaults: --dims 512 512 512 --size 512 512 --frames 5 --brick-limit 512\n";
  return 2;
}
}

int main(int argc, char* argv[])
{
  int dims[3] = { 512, 512, 512 };
  int size[2] = { 512, 512 };
  int frames = 5;
  int brickLimit = 512;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto number = [&](int& out, int lo, int hi)
    {
      if (i + 1 >= argc)
      {
        return false;
      }
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (*end || v < lo || v > hi)
      {
        return false;
      }
      out = static_cast<int>(v);
      return true;
    };
    bool ok = true;
    if (arg == "--dims")
    {
      ok = number(dims[0], 2, 16384) && number(dims[1], 2, 16384) && number(dims[2], 2, 16384);
    }
    else if (arg == "--size")
    {
      ok = number(size[0], 1, 8192) && number(size[1], 1, 8192);
    }
    else if (arg == "--frames")
    {
      ok = number(frames, 1, 1000);
    }
    else if (arg == "--brick-limit")
    {
      ok = number(brickLimit, 1, 1048576);
    }
    else
    {
      ok = false;
    }
    if (!ok)
    {
      std::cerr << "dovr-large-bench: bad or incomplete argument '" << arg << "'\n";
      return Usage(argv[0]);
    }
  }

  auto start = std::chrono::steady_clock::now();
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  const int longest = std::max({ dims[0], dims[1], dims[2] });
  image->SetSpacing(1.0, 1.0, 1.0);
  image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  auto* v = static_cast<unsigned short*>(image->GetScalarPointer());
  // Squared distance to the centre, in units of half the longest side.
  std::vector<float> d2[3];
  for (int a = 0; a < 3; ++a)
  {
    d2[a].resize(dims[a]);
    for (int i = 0; i < dims[a]; ++i)
    {
      const float x = (i - 0.5f * (dims[a] - 1)) / (0.5f * longest);
      d2[a][i] = x * x;
    }
  }
  size_t id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      const float yz = d2[1][j] + d2[2][k];
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        const float r2 = d2[0][i] + yz;
        v[id] = r2 > 0.81f ? 0 : (r2 > 0.64f ? 3000 : 1000 + static_cast<unsigned short>(800 * r2));
      }
    }
  }
  const double generation = Seconds(start);
  const double dataMiB = double(dims[0]) * dims[1] * dims[2] * 2.0 / (1024.0 * 1024.0);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(size[0], size[1]);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkDirectionalOcclusionVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetBrickMemoryLimit(brickLimit);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(1000, 0.85, 0.55, 0.45);
  color->AddRGBPoint(3000, 1.0, 0.98, 0.9);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(900, 0.0);
  opacity->AddPoint(1000, 0.01);
  opacity->AddPoint(1800, 0.02);
  opacity->AddPoint(2500, 0.0);
  opacity->AddPoint(3000, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(1.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.3, 1.0, 0.4);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  const double peakBefore = StatusMiB("VmHWM:");

  const std::string volumeName =
    std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
  double first = 0.0;
  {
    dovr::ProgressObserver upload(mapper, "dovr-large-bench: uploading " + volumeName, 1.0, true);
    start = std::chrono::steady_clock::now();
    window->Render();
    glFinish();
    first = Seconds(start);
  }
  if (mapper->GetLastRenderStatistics().NumberOfSlices == 0)
  {
    std::cerr << "dovr-large-bench: nothing was drawn (see the errors above)\n";
    return 1;
  }
  std::vector<double> times;
  dovr::Progress progress("dovr-large-bench:", frames, "frame");
  for (int f = 0; f < frames; ++f)
  {
    camera->Azimuth(360.0 / frames);
    start = std::chrono::steady_clock::now();
    window->Render();
    glFinish();
    times.push_back(Seconds(start));
    progress.Advance();
  }
  progress.Finish();
  std::sort(times.begin(), times.end());
  const double median = times[times.size() / 2];
  std::cout << "volume " << dims[0] << "x" << dims[1] << "x" << dims[2] << " unsigned short ("
            << dataMiB << " MiB), window " << size[0] << "x" << size[1] << "\n"
            << "  generated in " << generation << " s\n"
            << "  bricks: " << mapper->GetLastRenderStatistics().Bricks << " (limit " << brickLimit
            << " MiB each), slices: " << mapper->GetLastRenderStatistics().NumberOfSlices << "\n"
            << "  first frame (uploads and derived volumes): " << first << " s\n"
            << "  later frames: median " << 1000.0 * median << " ms of " << frames << "\n"
            << "  peak resident memory: " << peakBefore << " MiB before rendering, "
            << StatusMiB("VmHWM:") << " MiB after (" << StatusMiB("VmRSS:") << " MiB now)\n";
  return 0;
}
