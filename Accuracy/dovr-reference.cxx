// dovr-reference: the CPU reference solution of the directional-occlusion
// model (dovrReferenceRenderer.h) for a volume file, or (--convergence) the
// reference renderer's self-convergence check on a built-in scene.
// Run with --help for the options.

#include "dovrProgress.h"
#include "dovrReferenceRenderer.h"
#include "dovrSyntheticVolumes.h"
#include "vtkDOInputOnlyVolumeMapper.h"

#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
const char* const Usage =
  "usage: dovr-reference INPUT.(mhd|mha|vti) -o OUT.exr [options]\n"
  "       dovr-reference --convergence [--threads N]\n"
  "\n"
  "Renders the CPU reference solution of the directional-occlusion model\n"
  "(docs/shading.md) of a volume to a linear float EXR (premultiplied RGBA).\n"
  "\n"
  "Scene of an input file: white emission; opacity rising linearly from 0 at\n"
  "the data's minimum to --opacity at its maximum, per unit distance equal to\n"
  "the smallest voxel spacing; no shading. Perspective camera (view angle 30)\n"
  "from the front: focal point at the volume's centre, looking along -y from\n"
  "+y, view up +z, ResetCamera.\n"
  "\n"
  "Options:\n"
  "  -o, --output FILE     EXR to write (required unless --convergence)\n"
  "  --png FILE            also an 8-bit PNG over a black background\n"
  "  --size W H            image size in pixels (default 128 128)\n"
  "  --cone-angle DEG      cone half-angle, [0, 90) (default 30)\n"
  "  --no-occlusion        V = 1: plain emission-absorption\n"
  "  --view-step H         step along view rays, world units\n"
  "                        (default 0.25 x the smallest spacing)\n"
  "  --shadow-step H       step along cone rays, world units\n"
  "                        (default 0.5 x the smallest spacing)\n"
  "  --directions K        cone directions (default 64)\n"
  "  --opacity A           opacity at the data maximum (default 0.1)\n"
  "  --parallel            parallel projection\n"
  "  --threads N           worker threads (default: all cores)\n"
  "  --convergence         self-convergence check on a built-in soft ball\n"
  "                        (32^3, radius 0.35 in [-0.5, 0.5]^3, white, opacity\n"
  "                        0.3 per 0.05, parallel camera, 48x48, cone 30 deg):\n"
  "                        4 levels halving both steps (1/16 .. 1/128 of the\n"
  "                        volume's width) and doubling K (8 .. 64); prints\n"
  "                        the change from level to level and exits 1 unless\n"
  "                        it shrinks every time\n"
  "  -h, --help            this text\n"
  "\n"
  "Exit status: 0 success, 1 failure (or no convergence), 2 bad usage.\n";

int UsageError(const std::string& message)
{
  std::fprintf(stderr, "dovr-reference: error: %s (see --help)\n", message.c_str());
  return 2;
}

int Error(const std::string& message)
{
  std::fprintf(stderr, "dovr-reference: error: %s\n", message.c_str());
  return 1;
}

bool ParseDouble(const char* text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value);
}

bool ParseInt(const char* text, int& value)
{
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < -1000000000L || v > 1000000000L)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

bool EndsWith(std::string s, const std::string& suffix)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Seconds before a progress line shows (dovrProgress.h): quick work stays quiet.
constexpr double ProgressDelay = 1.0;

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}


int Convergence(int threads)
{
  auto image = dovr::MakeBall(32);
  vtkNew<vtkDOInputOnlyVolumeMapper> mapper;
  mapper->SetInputData(image);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.3);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.05);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkCamera> camera;
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 3.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetParallelScale(0.5);
  camera->SetClippingRange(1.0, 5.0);
  renderer->SetActiveCamera(camera);

  const int size = 48;
  const double width = 1.0;
  std::printf("self-convergence: soft ball 32^3, %dx%d, parallel, cone 30 deg, white, opacity "
              "0.3 per 0.05\n",
    size, size);
  std::printf("%-5s %-10s %-10s %-4s %9s %12s %12s\n", "level", "view step", "shadow step", "K",
    "seconds", "RMSE", "max abs");
  dovr::ImageRGBA previous;
  double previousRmse = 0.0, previousMax = 0.0;
  bool shrinks = true;
  for (int level = 0; level < 4; ++level)
  {
    dovr::ReferenceSettings settings;
    settings.ConeAngle = 30.0;
    settings.ViewStep = settings.ShadowStep = width / (16 << level);
    settings.Directions = 8 << level;
    settings.Threads = threads;
    std::string error;
    const auto start = std::chrono::steady_clock::now();
    dovr::Progress progress("reference level " + std::to_string(level) + " " +
        std::to_string(size) + "x" + std::to_string(size),
      size, std::string(), ProgressDelay);
    settings.OnRowsDone = [&progress](int done, int) { progress.Set(done); };
    dovr::ImageRGBA out = dovr::RenderReference(renderer, volume, size, size, settings, &error);
    progress.Dismiss(); // the level's row follows
    const double seconds = Seconds(start);
    if (out.Empty())
    {
      return Error(error);
    }
    char step[32];
    std::snprintf(step, sizeof step, "1/%d", 16 << level);
    if (previous.Empty())
    {
      std::printf("%-5d %-10s %-10s %-4d %9.2f %12s %12s\n", level, step, step, settings.Directions,
        seconds, "-", "-");
    }
    else
    {
      double rmse, maxAbs;
      {
        const dovr::ErrorMetrics m = dovr::Compare(out, previous);
        rmse = m.RMSE;
        maxAbs = m.MaxAbs;
      }
      std::printf("%-5d %-10s %-10s %-4d %9.2f %12.3e %12.3e\n", level, step, step,
        settings.Directions, seconds, rmse, maxAbs);
      if (level > 1 && !(rmse < previousRmse && maxAbs < previousMax))
      {
        shrinks = false;
      }
      previousRmse = rmse;
      previousMax = maxAbs;
    }
    previous = std::move(out);
  }
  std::printf("(RMSE and max abs: RGB change from the previous level)\n");
  if (!shrinks)
  {
    std::printf("FAILED: the change did not shrink from level to level\n");
    return 1;
  }
  std::printf("converges: the change shrinks from level to level\n");
  return 0;
}
}

int main(int argc, char* argv[])
{
  std::string input, output, png;
  int width = 128, height = 128;
  dovr::ReferenceSettings settings;
  double viewStep = 0.0, shadowStep = 0.0, opacityMax = 0.1;
  bool convergence = false, parallel = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](int count) { return i + count < argc; };
    if (a == "-h" || a == "--help")
    {
      std::fputs(Usage, stdout);
      return 0;
    }
    else if (a == "-o" || a == "--output")
    {
      if (!value(1))
      {
        return UsageError(a + " needs a file name");
      }
      output = argv[++i];
    }
    else if (a == "--png")
    {
      if (!value(1))
      {
        return UsageError("--png needs a file name");
      }
      png = argv[++i];
    }
    else if (a == "--size")
    {
      if (!value(2) || !ParseInt(argv[i + 1], width) || !ParseInt(argv[i + 2], height) ||
        width <= 0 || height <= 0 || width > 16384 || height > 16384)
      {
        return UsageError("--size needs two positive integers");
      }
      i += 2;
    }
    else if (a == "--cone-angle")
    {
      if (!value(1) || !ParseDouble(argv[++i], settings.ConeAngle) || settings.ConeAngle < 0.0 ||
        settings.ConeAngle >= 90.0)
      {
        return UsageError("--cone-angle needs degrees in [0, 90)");
      }
    }
    else if (a == "--no-occlusion")
    {
      settings.Occlusion = false;
    }
    else if (a == "--view-step" || a == "--shadow-step")
    {
      double& v = a == "--view-step" ? viewStep : shadowStep;
      if (!value(1) || !ParseDouble(argv[++i], v) || !(v > 0.0))
      {
        return UsageError(a + " needs a positive length");
      }
    }
    else if (a == "--directions")
    {
      if (!value(1) || !ParseInt(argv[++i], settings.Directions) || settings.Directions < 1 ||
        settings.Directions > 100000)
      {
        return UsageError("--directions needs a positive integer");
      }
    }
    else if (a == "--opacity")
    {
      if (!value(1) || !ParseDouble(argv[++i], opacityMax) || opacityMax < 0.0 || opacityMax > 1.0)
      {
        return UsageError("--opacity needs a value in [0, 1]");
      }
    }
    else if (a == "--threads")
    {
      if (!value(1) || !ParseInt(argv[++i], settings.Threads) || settings.Threads < 0)
      {
        return UsageError("--threads needs a non-negative integer");
      }
    }
    else if (a == "--parallel")
    {
      parallel = true;
    }
    else if (a == "--convergence")
    {
      convergence = true;
    }
    else if (!a.empty() && a[0] == '-')
    {
      return UsageError("unknown option " + a);
    }
    else if (input.empty())
    {
      input = a;
    }
    else
    {
      return UsageError("more than one input file");
    }
  }

  if (convergence)
  {
    return Convergence(settings.Threads);
  }
  if (input.empty())
  {
    return UsageError("no input file");
  }
  if (output.empty())
  {
    return UsageError("no output file (-o OUT.exr)");
  }

  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(input, ".mhd") || EndsWith(input, ".mha"))
  {
    auto r = vtkSmartPointer<vtkMetaImageReader>::New();
    if (!r->CanReadFile(input.c_str()))
    {
      return Error("cannot read " + input);
    }
    r->SetFileName(input.c_str());
    reader = r;
  }
  else if (EndsWith(input, ".vti"))
  {
    auto r = vtkSmartPointer<vtkXMLImageDataReader>::New();
    if (!r->CanReadFile(input.c_str()))
    {
      return Error("cannot read " + input);
    }
    r->SetFileName(input.c_str());
    reader = r;
  }
  else
  {
    return UsageError("the input must be .mhd, .mha or .vti");
  }
  const std::string name = std::filesystem::path(input).filename().string();
  {
    dovr::ProgressObserver reading(reader, "dovr-reference: reading " + name, ProgressDelay, false);
    reader->Update();
    reading.Finish();
  }
  vtkImageData* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!image || !image->GetPointData()->GetScalars())
  {
    return Error("no point scalars in " + input);
  }
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range, 0);
  const double* spacing = image->GetSpacing();
  const double smallest =
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  if (!(smallest > 0.0))
  {
    return Error("the voxel spacing must not be zero");
  }
  settings.ViewStep = viewStep > 0.0 ? viewStep : 0.25 * smallest;
  settings.ShadowStep = shadowStep > 0.0 ? shadowStep : 0.5 * smallest;

  vtkNew<vtkDOInputOnlyVolumeMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 1.0, 1.0, 1.0);
  color->AddRGBPoint(range[1], 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1] > range[0] ? range[1] : range[0] + 1.0, opacityMax);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(smallest);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  double center[3];
  image->GetCenter(center);
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0], center[1] + 1.0, center[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetParallelProjection(parallel);
  renderer->ResetCamera();

  std::string error;
  const auto start = std::chrono::steady_clock::now();
  dovr::Progress progress("reference " + std::filesystem::path(input).stem().string() + " " +
      std::to_string(width) + "x" + std::to_string(height),
    height, std::string(), ProgressDelay);
  settings.OnRowsDone = [&progress](int done, int) { progress.Set(done); };
  const dovr::ImageRGBA result =
    dovr::RenderReference(renderer, volume, width, height, settings, &error);
  if (result.Empty())
  {
    return Error(error);
  }
  progress.Finish();
  std::printf("reference %dx%d: view step %g, shadow step %g, %d directions, cone %g deg%s: "
              "%.2f s\n",
    width, height, settings.ViewStep, settings.ShadowStep, settings.Directions, settings.ConeAngle,
    settings.Occlusion ? "" : " (occlusion off)", Seconds(start));
  if (!dovr::WriteEXR(result, output))
  {
    return Error("could not write " + output);
  }
  const double black[3] = { 0.0, 0.0, 0.0 };
  if (!png.empty() && !dovr::WritePNG(result, png, black))
  {
    return Error("could not write " + png);
  }
  return 0;
}
