// dovr-render: renders a volume with vtkDirectionalOcclusionVolumeMapper, or
// with VTK's GPU ray caster for comparison, and writes PNG and/or OpenEXR.
// Run with --help for the options.

#include "dovrDataDirectory.h"
#include "dovrExrWriter.h"
#include "dovrInput.h"
#include "dovrOptions.h"
#include "dovrPresets.h"
#include "dovrProgress.h"
#include "dovrViewer.h"

#include "vtkDirectionalOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPNGWriter.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include "vtk_glew.h" // glFinish

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h> // getpid

#ifndef DOVR_SOURCE_DIR
#error "DOVR_SOURCE_DIR must name the source tree (for scripts/fetch-data.sh)"
#endif

namespace
{
namespace fs = std::filesystem;
using dovr::Fail;
using dovr::Options;

//------------------------------------------------------------------------------
// Input

// The default CT head; runs scripts/fetch-data.sh when it is missing.
std::string DefaultInput()
{
  const std::string dir = dovr::DataDirectory();
  if (dir.empty())
  {
    Fail("no INPUT given and none of DOVR_DATA_DIR, XDG_CACHE_HOME, HOME is set");
  }
  const std::string path = dir + "/cranium_ct.mhd";
  std::error_code ec;
  if (fs::exists(path, ec))
  {
    return path;
  }

  const std::string script = std::string(DOVR_SOURCE_DIR) + "/scripts/fetch-data.sh";
  if (!fs::exists(script, ec))
  {
    Fail("no INPUT given, " + path + " is missing and " + script + " is not there to fetch it");
  }
  std::cerr << "dovr-render: " << path << " is missing; running " << script << "\n";
  // The script's output goes to stderr so that stdout keeps only our summary.
  auto quote = [](const std::string& s)
  {
    std::string q = "'";
    for (char c : s)
    {
      q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
  };
  const std::string command = "DOVR_DATA_DIR=" + quote(dir) + " bash " + quote(script) + " 1>&2";
  const int status = std::system(command.c_str());
  if (status != 0 || !fs::exists(path, ec))
  {
    Fail("fetching the CT head with " + script + " failed; " + path + " is still missing");
  }
  return path;
}

//------------------------------------------------------------------------------
// Output: files are written under a temporary name in the same folder and
// renamed once everything succeeded.

class OutputFiles
{
public:
  // Checks that `path` can be created; returns the temporary name to write.
  std::string Add(const std::string& path)
  {
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
    {
      Fail("cannot write " + path + ": no folder " + dir.string());
    }
    if (fs::is_directory(target, ec))
    {
      Fail("cannot write " + path + ": it is a folder");
    }
    const fs::path temp =
      dir / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
    this->Files.push_back({ target.string(), temp.string() });
    return temp.string();
  }

  void Commit()
  {
    for (auto& f : this->Files)
    {
      std::error_code ec;
      fs::rename(f.second, f.first, ec);
      if (ec)
      {
        Fail("cannot write " + f.first + ": " + ec.message());
      }
      f.second.clear();
    }
  }

  ~OutputFiles()
  {
    for (const auto& f : this->Files)
    {
      if (!f.second.empty())
      {
        std::error_code ec;
        fs::remove(f.second, ec);
      }
    }
  }

private:
  std::vector<std::pair<std::string, std::string>> Files; // target, temporary
};

void WritePng(vtkRenderWindow* window, const std::string& path, const std::string& shownName)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  std::string error;
  if (!dovr::UpdateQuietly(writer, error) || writer->GetErrorCode() != vtkErrorCode::NoError)
  {
    Fail("cannot write " + shownName + (error.empty() ? std::string() : ": " + error));
  }
}

// Linear float RGBA of the last frame, alpha 1 (see --help).
std::vector<float> FloatImage(vtkRenderWindow* window,
  vtkDirectionalOcclusionVolumeMapper* doMapper, const std::array<double, 3>& bg, int width,
  int height)
{
  const size_t pixels = static_cast<size_t>(width) * height;
  std::vector<float> rgba(4 * pixels);
  if (doMapper)
  {
    vtkImageData* image = doMapper->GetFloatImage();
    int dims[3] = { 0, 0, 0 };
    if (image)
    {
      image->GetDimensions(dims);
    }
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    if (!scalars || dims[0] != width || dims[1] != height || scalars->GetNumberOfComponents() != 4)
    {
      Fail("the mapper returned no " + std::to_string(width) + "x" + std::to_string(height) +
        " float image");
    }
    for (size_t i = 0; i < pixels; ++i)
    {
      double c[4];
      scalars->GetTuple(static_cast<vtkIdType>(i), c);
      for (int k = 0; k < 3; ++k)
      {
        rgba[4 * i + k] = static_cast<float>(c[k] + (1.0 - c[3]) * bg[k]);
      }
      rgba[4 * i + 3] = 1.0f;
    }
  }
  else
  {
    // The framebuffer is 8 bits per channel.
    vtkNew<vtkFloatArray> pixelData;
    window->GetRGBAPixelData(0, 0, width - 1, height - 1, 0, pixelData);
    if (static_cast<size_t>(pixelData->GetNumberOfValues()) != 4 * pixels)
    {
      Fail("cannot read the window back");
    }
    std::copy_n(pixelData->GetPointer(0), 4 * pixels, rgba.begin());
    for (size_t i = 0; i < pixels; ++i)
    {
      rgba[4 * i + 3] = 1.0f;
    }
  }
  return rgba;
}

//------------------------------------------------------------------------------
// Scene

// Default view of the CT head: from the front (the face looks towards +y in
// the volume, the head rest is at -y), the top of the head (+z) up. Then
// --azimuth, --elevation, --zoom.
void SetUpCamera(vtkRenderer* renderer, const Options& opt)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetParallelProjection(opt.Parallel);
  renderer->ResetCamera();
  camera->Azimuth(opt.Azimuth);
  camera->Elevation(opt.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(opt.Zoom);
  renderer->ResetCameraClippingRange();
}

std::string Format(const char* format, double v)
{
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

// --print-settings: what the mapper holds (read back, not what was asked for).
void PrintSettings(vtkVolumeMapper* mapper, vtkDirectionalOcclusionVolumeMapper* m)
{
  auto onOff = [](bool on) { return on ? "on" : "off"; };
  if (!m)
  {
    auto* ray = vtkGPUVolumeRayCastMapper::SafeDownCast(mapper);
    std::cout << "settings: mapper=raycast blend=" << dovr::BlendModeName(mapper->GetBlendMode())
              << " sample-distance=" << Format("%g", ray->GetSampleDistance())
              << " jittering=" << onOff(ray->GetUseJittering())
              << " lod=" << onOff(ray->GetAutoAdjustSampleDistances()) << std::endl;
    return;
  }
  std::cout << "settings: mapper=do blend=" << dovr::BlendModeName(mapper->GetBlendMode())
            << " cone-angle=" << Format("%g", m->GetConeAngle())
            << " shadowing-lights=" << m->GetShadowingLights()
            << " light-cone=" << Format("%g", m->GetLightConeAngle())
            << " light-volume=" << Format("%g", m->GetLightVolumeSampleDistance())
            << " sample-distance=" << Format("%g", m->GetSampleDistance())
            << " kernel=" << m->GetKernelSamples()
            << " occlusion=" << onOff(m->GetDirectionalOcclusion()) << " occlusion-mode="
            << (m->GetOcclusionMode() == vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES
                   ? "straight-lines"
                   : "disk-blur")
            << " occlusion-image-sample-distance=" << m->GetOcclusionImageSampleDistance()
            << " slices-per-occlusion-update=" << m->GetSlicesPerOcclusionUpdate()
            << " near-field=" << m->GetNearFieldSlices()
            << " preintegration=" << onOff(m->GetPreIntegration())
            << " jittering=" << onOff(m->GetUseJittering())
            << " occlusion-prefilter=" << onOff(m->GetPrefilterOcclusionExtinction())
            << " early-ray-termination=" << onOff(m->GetEarlyRayTermination())
            << " empty-space-skipping=" << onOff(m->GetEmptySpaceSkipping())
            << " tight-slicing=" << onOff(m->GetTightSlicing())
            << " lod=" << onOff(m->GetAutoAdjustSampleDistances()) << std::endl;
  std::cout << "last-frame: slices=" << m->GetLastRenderStatistics().NumberOfSlices
            << " eye-passes=" << m->GetLastRenderStatistics().EyePasses
            << " occlusion-passes=" << m->GetLastRenderStatistics().OcclusionPasses
            << " pixel-slices=" << Format("%.0f", m->GetLastRenderStatistics().PixelSlices)
            << " skipped-slices=" << m->GetLastRenderStatistics().SkippedSlices
            << " empty-blocks=" << m->GetLastRenderStatistics().EmptyBlocks
            << " lod-factor=" << Format("%g", m->GetLastRenderStatistics().LODFactor)
            << " occlusion-texel=" << m->GetLastRenderStatistics().OcclusionImageSampleDistance
            << " near-field-slabs=" << m->GetLastRenderStatistics().NearFieldSlices
            << " pre-integrated=" << onOff(m->GetLastRenderStatistics().PreIntegrated)
            << " light-volumes=" << m->GetLastRenderStatistics().ShadowingLights
            << " light-layers=" << m->GetLastRenderStatistics().LightLayers << std::endl;
}

// The first scalar where the opacity reaches half its maximum (linear
// between the function's points): --blend iso's default value.
double HalfOpacityScalar(const dovr::TransferFunction& tf, const double range[2])
{
  double most = 0.0;
  for (const auto& p : tf.Opacity)
  {
    most = std::max(most, p[1]);
  }
  const double half = 0.5 * most;
  for (size_t i = 0; most > 0.0 && i < tf.Opacity.size(); ++i)
  {
    const auto& b = tf.Opacity[i];
    if (b[1] >= half)
    {
      if (i == 0)
      {
        return b[0];
      }
      const auto& a = tf.Opacity[i - 1];
      return a[0] + (half - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
    }
  }
  return 0.5 * (range[0] + range[1]);
}

// --blend, --iso and --average-range on either mapper; `range` is the input's
// scalar range.
void SetUpBlendMode(const Options& opt, const dovr::TransferFunction& tf, const double range[2],
  vtkVolumeMapper* mapper, vtkVolumeProperty* property)
{
  int mode = vtkVolumeMapper::COMPOSITE_BLEND;
  dovr::BlendModeFromName(opt.Blend, &mode);
  mapper->SetBlendMode(mode);
  if (opt.AverageRangeGiven)
  {
    mapper->SetAverageIPScalarRange(opt.AverageRange[0], opt.AverageRange[1]);
  }
  if (mode == vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    const std::vector<double> values =
      opt.IsoValues.empty() ? std::vector<double>{ HalfOpacityScalar(tf, range) } : opt.IsoValues;
    property->GetIsoSurfaceValues()->SetNumberOfContours(static_cast<int>(values.size()));
    for (size_t i = 0; i < values.size(); ++i)
    {
      property->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), values[i]);
    }
  }
  if (mode == vtkVolumeMapper::SLICE_BLEND)
  {
    vtkNew<vtkPlane> plane;
    if (opt.SlicePlaneGiven)
    {
      plane->SetOrigin(opt.SlicePlane[0], opt.SlicePlane[1], opt.SlicePlane[2]);
      plane->SetNormal(opt.SlicePlane[3], opt.SlicePlane[4], opt.SlicePlane[5]);
    }
    else
    {
      plane->SetOrigin(mapper->GetInput()->GetCenter());
      plane->SetNormal(0.0, 1.0, 0.0); // the default camera looks along -y
    }
    property->SetSliceFunction(plane);
  }
}

int Run(const Options& opt)
{
  // Outputs first: a bad path fails before any rendering.
  OutputFiles outputs;
  const std::string pngTemp = opt.Png.empty() ? std::string() : outputs.Add(opt.Png);
  const std::string exrTemp = opt.Exr.empty() ? std::string() : outputs.Add(opt.Exr);

  const std::string input = opt.Input.empty() ? DefaultInput() : opt.Input;
  std::string error;
  // Progress on stderr (dovrProgress.h): reading and uploading when they
  // take more than a second, and --frames.
  const std::string inputName = fs::path(input).filename().string();
  vtkSmartPointer<vtkImageData> image =
    dovr::ReadVolume(input, error, "dovr-render: reading " + inputName);
  if (!image || !dovr::ValidateVolume(image, error))
  {
    Fail(input + ": " + error);
  }
  const double spacing = dovr::SmallestSpacing(image);
  const double sampleDistance = opt.SampleDistance > 0.0 ? opt.SampleDistance : spacing;

  // Transfer function: preset, then the file over it.
  double range[2];
  dovr::ScalarRange(image->GetPointData()->GetScalars(), range); // VTK's takes seconds
  const std::string presetName = opt.Preset.empty() ? dovr::DefaultPresetName(range) : opt.Preset;
  dovr::TransferFunction tf = dovr::MakePreset(presetName, range);
  if (!opt.TFFile.empty())
  {
    dovr::TransferFunction fromFile;
    if (!dovr::ReadTransferFunctionFile(opt.TFFile, fromFile, error))
    {
      Fail(error);
    }
    dovr::LayerTransferFunction(tf, fromFile);
  }
  if (opt.Shade || opt.Mapper == "raycast-shadows")
  {
    tf.Shade = true; // VTK's volumetric shadows need shading on
  }
  vtkNew<vtkVolumeProperty> property;
  dovr::ApplyTransferFunction(tf, spacing, property);

  // Mapper.
  vtkSmartPointer<vtkVolumeMapper> mapper;
  vtkDirectionalOcclusionVolumeMapper* doMapper = nullptr;
  if (opt.Mapper == "do")
  {
    auto m = vtkSmartPointer<vtkDirectionalOcclusionVolumeMapper>::New();
    m->SetConeAngle(opt.ConeAngle);
    m->SetShadowingLights(
      opt.ShadowingLights == -2 ? static_cast<int>(opt.Lights.size()) : opt.ShadowingLights);
    m->SetLightConeAngle(opt.LightCone);
    if (opt.LightVolume > 0.0)
    {
      m->SetLightVolumeSampleDistance(opt.LightVolume);
    }
    m->SetSampleDistance(opt.SampleDistance); // 0: the mapper's own default
    m->SetKernelSamples(opt.Kernel);
    m->SetDirectionalOcclusion(opt.Occlusion);
    m->SetOcclusionMode(opt.OcclusionMode == "straight-lines"
        ? vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES
        : vtkDirectionalOcclusionVolumeMapper::DISK_BLUR);
    m->SetOcclusionImageSampleDistance(opt.OcclusionImageSampleDistance);
    m->SetSlicesPerOcclusionUpdate(opt.SlicesPerOcclusionUpdate);
    m->SetNearFieldSlices(opt.NearFieldSlices);
    m->SetPreIntegration(opt.PreIntegration);
    m->SetUseJittering(opt.Jittering);
    m->SetPrefilterOcclusionExtinction(opt.OcclusionPrefilter);
    m->SetEarlyRayTermination(opt.EarlyRayTermination);
    m->SetEmptySpaceSkipping(opt.EmptySpaceSkipping);
    m->SetTightSlicing(opt.TightSlicing);
    m->SetAutoAdjustSampleDistances(opt.LevelOfDetail);
    // The read-back stalls: on only for the frame the EXR is taken from.
    m->SetCaptureFloatImage(!opt.Exr.empty() && opt.Frames == 0);
    doMapper = m;
    mapper = m;
  }
  else
  {
    // No InteractiveAdjustSampleDistances here: in VTK 9.2 that flag exists
    // only on vtkSmartVolumeMapper; AutoAdjustSampleDistances off covers it.
    auto m = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
    m->AutoAdjustSampleDistancesOff();
    m->LockSampleDistanceToInputSpacingOff();
    m->SetSampleDistance(static_cast<float>(sampleDistance));
    m->UseJitteringOff();
    if (opt.Mapper == "raycast-shadows")
    {
      m->SetGlobalIlluminationReach(0.5f);
      m->SetVolumetricScatteringBlending(1.0f);
    }
    mapper = m;
  }
  mapper->SetInputData(image);
  SetUpBlendMode(opt, tf, range, mapper, property);
  for (const auto& c : opt.Clips)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(c[0], c[1], c[2]);
    plane->SetNormal(c[3], c[4], c[5]);
    mapper->AddClippingPlane(plane);
  }

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(opt.Background.data());
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(opt.Width, opt.Height);
  window->SetMultiSamples(0);
  window->SetWindowName("dovr-render");
  window->AddRenderer(renderer);
  SetUpCamera(renderer, opt);
  // --light-azimuth: camera lights in place of the automatic headlight.
  for (const dovr::LightOption& l : opt.Lights)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToCameraLight();
    light->SetDirectionAngle(l.Elevation, l.Azimuth);
    light->SetDiffuseColor(l.Color.data());
    light->SetSpecularColor(l.Color.data());
    if (opt.LightFixed)
    {
      // Where the camera light is now, as a scene light.
      vtkMatrix4x4* toWorld = renderer->GetActiveCamera()->GetCameraLightTransformMatrix();
      double position[4], focal[4];
      const double* p = light->GetPosition();
      const double* f = light->GetFocalPoint();
      const double ph[4] = { p[0], p[1], p[2], 1.0 }, fh[4] = { f[0], f[1], f[2], 1.0 };
      toWorld->MultiplyPoint(ph, position);
      toWorld->MultiplyPoint(fh, focal);
      light->SetLightTypeToSceneLight();
      light->SetPosition(position);
      light->SetFocalPoint(focal);
    }
    renderer->AddLight(light);
  }

  // Interaction (set up before the first render opens the window):
  // dovrViewer.h has the keys.
  vtkNew<vtkRenderWindowInteractor> interactor;
  std::unique_ptr<dovr::Viewer> viewer;
  if (opt.Interactive)
  {
    interactor->SetRenderWindow(window);
    interactor->Initialize();
    viewer = std::make_unique<dovr::Viewer>(
      renderer, volume, mapper, doMapper, range, spacing, presetName);
    viewer->SetUp(interactor);
  }

  // The mapper's upload of the volume (its ProgressEvent runs), over a second.
  dovr::ProgressObserver uploadProgress(mapper, "dovr-render: uploading " + inputName, 1.0, true);
  window->Render();
  double medianMs = 0.0, minMs = 0.0;
  if (opt.Frames > 0)
  {
    if (opt.UpdateRate > 0.0)
    {
      window->SetDesiredUpdateRate(opt.UpdateRate); // as an interaction asks
    }
    glFinish(); // the render above is the untimed warm-up frame
    std::vector<double> ms;
    ms.reserve(opt.Frames);
    vtkCamera* camera = renderer->GetActiveCamera();
    dovr::Progress frames("dovr-render:", opt.Frames, "frame");
    for (int f = 0; f < opt.Frames; ++f)
    {
      camera->Azimuth(1.0);
      renderer->ResetCameraClippingRange();
      const auto start = std::chrono::steady_clock::now();
      window->Render();
      glFinish();
      const auto stop = std::chrono::steady_clock::now();
      ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
      frames.Advance(); // outside the timed part
    }
    frames.Finish();
    std::sort(ms.begin(), ms.end());
    const size_t n = ms.size();
    medianMs = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    minMs = ms.front();
    if (doMapper && !opt.Exr.empty())
    {
      doMapper->CaptureFloatImageOn(); // one more, untimed, for the EXR
      window->Render();
    }
  }

  const int slices = doMapper ? doMapper->GetLastRenderStatistics().NumberOfSlices : 0;
  const double usedDistance =
    doMapper ? doMapper->GetLastRenderStatistics().SampleDistance : sampleDistance;
  if (doMapper && std::abs(usedDistance - sampleDistance) > 1e-6 * sampleDistance)
  {
    std::cerr << "dovr-render: warning: the mapper used sample distance " << usedDistance
              << ", expected " << sampleDistance << "\n";
  }

  if (opt.PrintSettings)
  {
    PrintSettings(mapper, doMapper);
    std::cout << "lights:";
    if (opt.Lights.empty())
    {
      std::cout << " headlight";
    }
    for (const dovr::LightOption& l : opt.Lights)
    {
      std::cout << " azimuth=" << Format("%g", l.Azimuth)
                << ",elevation=" << Format("%g", l.Elevation)
                << ",color=" << Format("%g", l.Color[0]) << "," << Format("%g", l.Color[1]) << ","
                << Format("%g", l.Color[2]);
    }
    std::cout << std::endl;
  }

  std::string written;
  if (!pngTemp.empty())
  {
    WritePng(window, pngTemp, opt.Png);
    written = opt.Png;
  }
  if (!exrTemp.empty())
  {
    const auto rgba = FloatImage(window, doMapper, opt.Background, opt.Width, opt.Height);
    if (!dovr::WriteExrRgba(exrTemp, opt.Width, opt.Height, rgba.data(), error))
    {
      Fail("cannot write " + opt.Exr + ": " + error);
    }
    written += (written.empty() ? "" : ", ") + opt.Exr;
  }
  outputs.Commit();
  if (doMapper)
  {
    doMapper->CaptureFloatImageOff(); // keep interaction fast
  }
  if (!written.empty())
  {
    std::cout << "wrote " << written << " (" << opt.Width << "x" << opt.Height
              << ", mapper=" << opt.Mapper << ", slices=" << slices
              << ", sample-distance=" << Format("%g", usedDistance) << ")" << std::endl;
  }
  if (opt.Frames > 0)
  {
    std::cout << "ms/frame median=" << Format("%.2f", medianMs) << " min=" << Format("%.2f", minMs)
              << " frames=" << opt.Frames << std::endl;
  }
  if (opt.Interactive)
  {
    std::cout << dovr::Viewer::GetHelpText() << std::flush;
    interactor->Start();
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  try
  {
    const Options opt = dovr::ParseCommandLine(argc, argv);
    if (opt.Help)
    {
      std::cout << dovr::HelpText;
      return 0;
    }
    if (opt.PrintDataDir)
    {
      const std::string dir = dovr::DataDirectory();
      if (dir.empty())
      {
        Fail("none of DOVR_DATA_DIR, XDG_CACHE_HOME, HOME is set");
      }
      std::cout << dir << std::endl;
      return 0;
    }
    return Run(opt);
  }
  catch (const dovr::Failure& f)
  {
    std::cerr << "dovr-render: error: " << f.Message << std::endl;
    return f.Code;
  }
  catch (const std::exception& e)
  {
    std::cerr << "dovr-render: error: " << dovr::OneLine(e.what()) << std::endl;
    return dovr::ExitError;
  }
}
