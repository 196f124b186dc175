// dovr-accuracy-bench: run time against error against the reference of the
// model. For each scene (CT head, MRI head, Marschner-Lobb) it renders the
// CPU reference (cached), then sweeps the DO mapper's two occlusion modes and
// VTK's GPU ray caster over slice spacing, taps or directions and occlusion
// resolution; each point gets ms/frame (median of --frames frames, glFinish)
// and RMSE, max error, PSNR and SSIM of its linear float image against the
// reference. Plain compositing (DO off, the ray caster) is compared with the
// reference at V = 1, the same integral. The shadowed ray caster is timed only.
// Writes DIR/accuracy.csv, DIR/accuracy-<scene>.png (error against time) and
// error maps of the default settings; prints a summary.
//
// --budget instead measures where the defaults' error comes from, one knob
// at a time: each approximation alone turned to its converged value from the
// defaults, and each alone turned back to its default value from the most
// converged setting (straight lines, 16 directions, f = 1, one slice per
// update, h/4). Writes DIR/budget.csv.
#include "dovrDataDirectory.h"
#include "dovrImageMetrics.h"
#include "dovrInput.h"
#include "dovrPresets.h"
#include "dovrProgress.h"
#include "dovrReferenceRenderer.h"
#include "dovrSyntheticVolumes.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkColorTransferFunction.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::string Out = "benchmark-results";
  int Size = 128;
  int Frames = 5;
  std::vector<std::string> Scenes = { "ct", "mri", "ml" };
  bool Quick = false;
  bool Budget = false;
  std::string Configs; // --configs: these knob sets only
};

// One occlusion configuration of the error budget.
struct Knobs
{
  int Mode = vtkDirectionalOcclusionVolumeMapper::DISK_BLUR;
  int Samples = 8;
  int Factor = 4;
  int Stride = 4;
  double SpacingOverH = 1.0;
  bool Jitter = true;
  bool Prefilter = true;
  int NearField = 0;
  bool Preintegration = false;
  double LightVolumeSampleDistance = 0.75; // the mapper's default
  int LightDirections = 8;

  std::string Text() const
  {
    std::ostringstream s;
    s << (this->Mode == vtkDirectionalOcclusionVolumeMapper::DISK_BLUR ? "disk taps="
                                                                       : "lines dirs=")
      << this->Samples << " f=" << this->Factor << " S=" << this->Stride
      << " ds=" << this->SpacingOverH << "h" << (this->Jitter ? "" : " no-jitter")
      << (this->Prefilter ? "" : " no-prefilter");
    if (this->NearField > 0)
    {
      s << " near=" << this->NearField;
    }
    if (this->Preintegration)
    {
      s << " preintegrated";
    }
    if (this->LightVolumeSampleDistance != 0.75 || this->LightDirections != 8)
    {
      s << " light-volume=" << this->LightVolumeSampleDistance
        << "voxels light-dirs=" << this->LightDirections;
    }
    return s.str();
  }
};

// Knob sets from "lines|disk,N,fF,SS,dsR[,nfK][,nopre][,nojit][,pi][,lvR][,ldN]"
// (lv: light-volume sample distance in voxels, ld: light directions) separated by
// ';' (unnamed items keep the defaults); false on a bad item.
bool ParseConfigs(const std::string& text, std::vector<std::pair<std::string, Knobs>>& rows)
{
  std::istringstream entries(text);
  std::string entry;
  while (std::getline(entries, entry, ';'))
  {
    Knobs k;
    std::istringstream items(entry);
    std::string item;
    while (std::getline(items, item, ','))
    {
      try
      {
        if (item == "lines")
          k.Mode = vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES;
        else if (item == "disk")
          k.Mode = vtkDirectionalOcclusionVolumeMapper::DISK_BLUR;
        else if (item == "nopre")
          k.Prefilter = false;
        else if (item == "nojit")
          k.Jitter = false;
        else if (item == "pi")
          k.Preintegration = true;
        else if (item.rfind("lv", 0) == 0)
          k.LightVolumeSampleDistance = std::stod(item.substr(2));
        else if (item.rfind("ld", 0) == 0)
          k.LightDirections = std::stoi(item.substr(2));
        else if (item.rfind("nf", 0) == 0)
          k.NearField = std::stoi(item.substr(2));
        else if (item.rfind("ds", 0) == 0)
          k.SpacingOverH = std::stod(item.substr(2));
        else if (item[0] == 'f')
          k.Factor = std::stoi(item.substr(1));
        else if (item[0] == 'S')
          k.Stride = std::stoi(item.substr(1));
        else
          k.Samples = std::stoi(item);
      }
      catch (const std::exception&)
      {
        std::cerr << "dovr-accuracy-bench: error: bad --configs item '" << item << "'\n";
        return false;
      }
    }
    rows.push_back({ entry, k });
  }
  return !rows.empty();
}

// The budget's rows: what changes, from which end, and the knobs.
std::vector<std::pair<std::string, Knobs>> BudgetRows()
{
  const Knobs old; // the defaults
  Knobs best;
  best.Mode = vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES;
  best.Samples = 16;
  best.Factor = 1;
  best.Stride = 1;
  best.SpacingOverH = 0.25;
  std::vector<std::pair<std::string, Knobs>> rows = { { "defaults", old } };
  auto fromDefaults = [&](const std::string& what, const std::function<void(Knobs&)>& change)
  {
    Knobs k = old;
    change(k);
    rows.push_back({ "defaults: " + what, k });
  };
  fromDefaults("f=1", [](Knobs& k) { k.Factor = 1; });
  fromDefaults("S=1", [](Knobs& k) { k.Stride = 1; });
  fromDefaults("ds=h/4", [](Knobs& k) { k.SpacingOverH = 0.25; });
  fromDefaults("16 taps", [](Knobs& k) { k.Samples = 16; });
  fromDefaults("lines (8 dirs)",
    [](Knobs& k) { k.Mode = vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES; });
  fromDefaults("no jitter", [](Knobs& k) { k.Jitter = false; });
  fromDefaults("no prefilter", [](Knobs& k) { k.Prefilter = false; });
  rows.push_back({ "converged", best });
  auto fromBest = [&](const std::string& what, const std::function<void(Knobs&)>& change)
  {
    Knobs k = best;
    change(k);
    rows.push_back({ "converged: " + what, k });
  };
  fromBest("f=4", [](Knobs& k) { k.Factor = 4; });
  fromBest("f=2", [](Knobs& k) { k.Factor = 2; });
  fromBest("f=4 no prefilter",
    [](Knobs& k)
    {
      k.Factor = 4;
      k.Prefilter = false;
    });
  fromBest("f=2 no prefilter",
    [](Knobs& k)
    {
      k.Factor = 2;
      k.Prefilter = false;
    });
  fromBest("S=4", [](Knobs& k) { k.Stride = 4; });
  fromBest("ds=h", [](Knobs& k) { k.SpacingOverH = 1.0; });
  fromBest("ds=h/2", [](Knobs& k) { k.SpacingOverH = 0.5; });
  fromBest("8 dirs", [](Knobs& k) { k.Samples = 8; });
  fromBest(
    "disk (16 taps)", [](Knobs& k) { k.Mode = vtkDirectionalOcclusionVolumeMapper::DISK_BLUR; });
  fromBest("no jitter", [](Knobs& k) { k.Jitter = false; });
  return rows;
}

struct Scene
{
  std::string Name;   // as given: base, then "-below" and/or "-45"
  std::string Base;   // ct, mri, brain or ml
  bool Below = false; // the heads seen from below (the chin, the teeth)
  double ConeAngle = 30.0;
  /// "-lightA": one camera light A degrees (azimuth) from the view direction
  /// casting occlusion over a cone of ConeAngle (docs/lights.md); < 0: the headlight.
  double LightAzimuth = -1.0;
  vtkSmartPointer<vtkImageData> Image;
  vtkNew<vtkVolumeProperty> Property;
  double Spacing = 1.0; // smallest voxel spacing: the default slice spacing h
};

struct Point
{
  std::string Scene, Method, Settings;
  double SampleDistance = 0.0;
  double Milliseconds = 0.0;
  dovr::ErrorMetrics Error;
  bool HasError = true;
};

std::string DataDirectory()
{
  return dovr::DataDirectory();
}

bool MakeScene(const std::string& sceneName, Scene& scene, std::string& error)
{
  scene.Name = sceneName;
  std::string name = sceneName;
  for (;;)
  {
    const size_t dash = name.rfind('-');
    if (dash == std::string::npos)
    {
      break;
    }
    const std::string modifier = name.substr(dash + 1);
    if (modifier == "below")
    {
      scene.Below = true;
    }
    else if (modifier == "45")
    {
      scene.ConeAngle = 45.0;
    }
    else if (modifier.rfind("light", 0) == 0 && modifier.size() > 5 &&
      modifier.find_first_not_of("0123456789", 5) == std::string::npos)
    {
      scene.LightAzimuth = std::stod(modifier.substr(5));
    }
    else
    {
      error = "unknown scene modifier '" + modifier + "' in '" + sceneName +
        "' (below, 45, lightA: a shadowing light A degrees from the view)";
      return false;
    }
    name = name.substr(0, dash);
  }
  scene.Base = name;
  if (name != "ml" && name != "ct" && name != "mri" && name != "brain")
  {
    error = "unknown scene '" + name + "' (ct, mri, brain, ml)";
    return false;
  }
  if (name == "ml")
  {
    scene.Image = dovr::MakeMarschnerLobb(41); // docs/model.md section 5
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, 0.9, 0.8, 0.6);
    color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
    vtkNew<vtkPiecewiseFunction> opacity; // a band around the classic iso-value 0.5
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(0.4, 0.0);
    opacity->AddPoint(0.5, 0.5);
    opacity->AddPoint(0.6, 0.0);
    opacity->AddPoint(1.0, 0.0);
    scene.Property->SetColor(color);
    scene.Property->SetScalarOpacity(opacity);
    scene.Property->SetInterpolationTypeToLinear();
    scene.Spacing = 2.0 / 40;
    scene.Property->SetScalarOpacityUnitDistance(scene.Spacing);
    return true;
  }
  const std::string path = DataDirectory() +
    (name == "ct" ? "/cranium_ct.mhd"
                  : (name == "brain" ? "/brainsmall.mhd" : "/mri_head_t1.nii.gz"));
  scene.Image = dovr::ReadVolume(path, error);
  if (!scene.Image)
  {
    error = path + ": " + error + " (run scripts/fetch-data.sh --all)";
    return false;
  }
  double range[2];
  scene.Image->GetScalarRange(range);
  const dovr::TransferFunction tf = dovr::MakePreset(name == "ct" ? "ct-skin" : "mri", range);
  scene.Spacing = dovr::SmallestSpacing(scene.Image);
  dovr::ApplyTransferFunction(tf, scene.Spacing, scene.Property);
  scene.Property->ShadeOff();
  return true;
}

// The view every method and the reference share.
void SetCamera(vtkRenderer* renderer, const Scene& scene)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  if (scene.Base == "ml")
  {
    camera->SetPosition(0.6, -1.0, 0.8);
  }
  else if (scene.Below)
  {
    camera->SetPosition(0, 0.3, -1); // from under the chin, the face up
    camera->SetViewUp(0, 1, 0);
  }
  else
  {
    camera->SetPosition(0, 1, 0); // the heads: the face looks toward +y
  }
  camera->SetViewAngle(30);
  renderer->ResetCamera();
  camera->Zoom(1.3);
  renderer->ResetCameraClippingRange();
}

double TimeFrames(vtkRenderWindow* window, int frames)
{
  window->Render(); // warm-up: uploads, shader builds
  glFinish();
  std::vector<double> ms;
  for (int f = 0; f < frames; ++f)
  {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    glFinish();
    ms.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// The window's RGB over a black background is the premultiplied colour.
dovr::ImageRGBA WindowImage(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  dovr::ImageRGBA image;
  image.Width = size[0];
  image.Height = size[1];
  image.Pixels.assign(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * size[0] * size[1]);
  return image;
}

std::string Format(double v, int digits = 4)
{
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

void WritePlot(const std::string& path, const std::string& title, const std::vector<Point>& points)
{
  std::map<std::string, std::vector<const Point*>> byMethod;
  for (const Point& p : points)
  {
    if (p.HasError && std::isfinite(p.Error.RMSE) && p.Error.RMSE > 0)
    {
      byMethod[p.Method].push_back(&p);
    }
  }
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetSize(800, 560);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->SetShowLegend(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms / frame");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE against the reference");
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  const double colors[][3] = { { 0.85, 0.2, 0.1 }, { 0.1, 0.4, 0.85 }, { 0.2, 0.65, 0.2 },
    { 0.55, 0.3, 0.7 }, { 0.9, 0.6, 0.1 }, { 0.0, 0.0, 0.0 }, { 0.5, 0.5, 0.5 },
    { 0.0, 0.7, 0.7 } };
  constexpr int palette = static_cast<int>(sizeof(colors) / sizeof(colors[0]));
  int c = 0;
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (auto& method : byMethod)
  {
    std::sort(method.second.begin(), method.second.end(),
      [](const Point* a, const Point* b) { return a->Milliseconds < b->Milliseconds; });
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkFloatArray> x, y;
    x->SetName("ms");
    // Plain compositing is measured against the reference with V = 1.
    const bool plain = method.first == "do-off" || method.first == "raycast";
    y->SetName((method.first + (plain ? " (vs V=1)" : " (vs DO)")).c_str());
    for (const Point* p : method.second)
    {
      x->InsertNextValue(static_cast<float>(p->Milliseconds));
      y->InsertNextValue(static_cast<float>(p->Error.RMSE));
    }
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* plot = chart->AddPlot(vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    const double* rgb = colors[c++ % palette];
    plot->SetColorF(rgb[0], rgb[1], rgb[2]);
    plot->SetWidth(method.first == "do-default" || method.first == "do-old-default" ? 8.0 : 3.0);
    tables.push_back(table);
  }
  // The Pareto front of the DO configurations against the DO reference:
  // those no other one beats in both time and error.
  std::vector<const Point*> front;
  for (const auto& method : byMethod)
  {
    if (method.first.rfind("do-", 0) != 0 || method.first == "do-off")
    {
      continue;
    }
    for (const Point* p : method.second)
    {
      front.push_back(p);
    }
  }
  std::sort(front.begin(), front.end(),
    [](const Point* a, const Point* b) { return a->Milliseconds < b->Milliseconds; });
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkFloatArray> x, y;
  x->SetName("ms");
  y->SetName("Pareto front (DO)");
  double best = VTK_DOUBLE_MAX;
  for (const Point* p : front)
  {
    if (p->Error.RMSE < best)
    {
      best = p->Error.RMSE;
      x->InsertNextValue(static_cast<float>(p->Milliseconds));
      y->InsertNextValue(static_cast<float>(p->Error.RMSE));
    }
  }
  if (x->GetNumberOfTuples() > 1)
  {
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColorF(0.0, 0.0, 0.0);
    line->SetWidth(1.0);
    tables.push_back(table);
  }
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
}

// The points one scene measures outside --budget: the defaults, the old
// defaults, 6 + 1 lines with pre-integration and near field, 2 disk blur,
// 3 per slice spacing of plain lines (2 spacings with --quick, else 3) and
// 1 more, 3 without occlusion, 4 ray casts and the shadowed one. Only the
// progress line's total: keep it in step with the measurements in main().
size_t PointsPerScene(bool quick)
{
  return 1 + 1 + 7 + 2 + 3 * (quick ? 2 : 3) + 1 + 3 + 4 + 1;
}
}

int main(int argc, char* argv[])
{
  Options opt;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "dovr-accuracy-bench: error: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--out")
    {
      opt.Out = next();
    }
    else if (a == "--size")
    {
      opt.Size = std::max(16, std::atoi(next().c_str()));
    }
    else if (a == "--frames")
    {
      opt.Frames = std::max(1, std::atoi(next().c_str()));
    }
    else if (a == "--scenes")
    {
      opt.Scenes.clear();
      std::stringstream list(next());
      for (std::string s; std::getline(list, s, ',');)
      {
        opt.Scenes.push_back(s);
      }
    }
    else if (a == "--quick")
    {
      opt.Quick = true;
    }
    else if (a == "--configs")
    {
      opt.Configs = next();
      opt.Budget = true;
    }
    else if (a == "--budget")
    {
      opt.Budget = true;
    }
    else
    {
      std::cerr << "usage: dovr-accuracy-bench [--out DIR] [--size N] [--frames F] "
                   "[--scenes ct,mri,ml] [--quick] [--budget]\n";
      return a == "-h" || a == "--help" ? 0 : 2;
    }
  }
  std::filesystem::create_directories(opt.Out);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(opt.Size, opt.Size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);

  // Progress over scenes x configurations on stderr (dovrProgress.h).
  std::vector<std::pair<std::string, Knobs>> budgetRows;
  if (opt.Budget && !opt.Configs.empty() && !ParseConfigs(opt.Configs, budgetRows))
  {
    return 2;
  }
  const size_t perScene = !opt.Budget ? PointsPerScene(opt.Quick)
    : opt.Configs.empty()             ? BudgetRows().size()
                                      : budgetRows.size();
  dovr::Progress progress(
    "dovr-accuracy-bench:", static_cast<long long>(perScene * opt.Scenes.size()), "configuration");
  // A result line on stdout: the progress line steps aside for it.
  auto result = [&progress](const std::string& line)
  {
    progress.Clear();
    std::cout << line << std::flush;
  };

  std::vector<Point> points;
  const double background[3] = { 0, 0, 0 };
  for (const std::string& name : opt.Scenes)
  {
    progress.SetLabel("dovr-accuracy-bench: " + name);
    Scene scene;
    std::string error;
    if (!MakeScene(name, scene, error))
    {
      std::cerr << "dovr-accuracy-bench: error: " << error << "\n";
      return 1;
    }
    const double h = scene.Spacing;
    vtkNew<vtkDirectionalOcclusionVolumeMapper> mapper;
    mapper->SetInputData(scene.Image);
    mapper->SetConeAngle(scene.ConeAngle);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(scene.Property);
    renderer->RemoveAllViewProps();
    renderer->AddVolume(volume);
    SetCamera(renderer, scene);
    renderer->RemoveAllLights();
    if (scene.LightAzimuth >= 0.0)
    {
      // As dovr-render --light-azimuth: a camera light, casting.
      vtkNew<vtkLight> light;
      light->SetLightTypeToCameraLight();
      light->SetDirectionAngle(0.0, scene.LightAzimuth);
      renderer->AddLight(light);
      mapper->SetShadowingLights(1);
      mapper->SetLightConeAngle(scene.ConeAngle);
    }
    window->Render(); // positions the headlight (or the camera light) for the reference

    // References: DO (cone 30) and plain compositing (V = 1).
    dovr::ReferenceSettings ref;
    ref.ConeAngle = scene.ConeAngle;
    ref.ShadowingLights = scene.LightAzimuth >= 0.0 ? 1 : 0;
    ref.LightConeAngle = scene.ConeAngle;
    ref.ViewStep = h / 4;
    ref.ShadowStep = h / 2;
    ref.Directions = opt.Quick ? 16 : 128;
    const auto t0 = std::chrono::steady_clock::now();
    // Minutes each unless cached: a progress line of their own, over a second.
    auto reference = [&](const std::string& what)
    {
      progress.Clear();
      dovr::Progress rows("reference " + name + " " + std::to_string(opt.Size) + "x" +
          std::to_string(opt.Size) + what,
        opt.Size, std::string(), 1.0);
      ref.OnRowsDone = [&rows](int done, int) { rows.Set(done); };
      dovr::ImageRGBA image =
        dovr::RenderReferenceCached(renderer, volume, opt.Size, opt.Size, ref, "", &error);
      ref.OnRowsDone = nullptr;
      rows.Finish();
      return image;
    };
    const dovr::ImageRGBA refDO = reference("");
    ref.Occlusion = false;
    const dovr::ImageRGBA refPlain = reference(" (no occlusion)");
    if (refDO.Empty() || refPlain.Empty())
    {
      std::cerr << "dovr-accuracy-bench: error: reference: " << error << "\n";
      return 1;
    }
    {
      std::ostringstream line;
      line << name << ": references ready in "
           << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
           << " s (cached after the first run)\n";
      result(line.str());
    }
    dovr::WritePNG(refDO, opt.Out + "/reference-" + name + ".png", background);

    std::vector<Point> scenePoints;
    auto measureDO = [&](const std::string& method, const std::string& settings, double ds,
                       bool plain, const std::string& errorMap = "")
    {
      mapper->SetSampleDistance(ds);
      mapper->CaptureFloatImageOff();
      Point p;
      p.Scene = name;
      p.Method = method;
      p.Settings = settings;
      p.SampleDistance = ds;
      p.Milliseconds = TimeFrames(window, opt.Frames);
      mapper->CaptureFloatImageOn();
      window->Render();
      const dovr::ImageRGBA image = dovr::FromVTK(mapper->GetFloatImage());
      p.Error = dovr::Compare(image, plain ? refPlain : refDO);
      if (!errorMap.empty())
      {
        dovr::WriteErrorMap(image, plain ? refPlain : refDO, opt.Out + "/" + errorMap, 0.1);
        dovr::WritePNG(image, opt.Out + "/image-" + errorMap, background);
      }
      scenePoints.push_back(p);
      result("  " + method + " " + settings + ": " + Format(p.Milliseconds) + " ms, RMSE " +
        Format(p.Error.RMSE) + ", SSIM " + Format(p.Error.SSIM) + "\n");
      progress.Advance();
    };
    // The sweep's classic points: slabs classified at their middle, no
    // near field (what the mapper had before issue 12), unless `modern`.
    auto configure = [&](int mode, int samples, int f, int stride, bool modern = false)
    {
      mapper->SetDirectionalOcclusion(true);
      mapper->SetOcclusionMode(mode);
      mapper->SetKernelSamples(samples);
      mapper->SetOcclusionImageSampleDistance(f);
      mapper->SetSlicesPerOcclusionUpdate(stride);
      mapper->SetNearFieldSlices(modern ? -1 : 0);
      mapper->SetPreIntegration(modern);
    };
    if (opt.Budget)
    {
      const std::vector<std::pair<std::string, Knobs>> rows =
        opt.Configs.empty() ? BudgetRows() : budgetRows;
      for (const auto& row : rows)
      {
        const Knobs& k = row.second;
        configure(k.Mode, k.Samples, k.Factor, k.Stride);
        mapper->SetUseJittering(k.Jitter);
        mapper->SetPrefilterOcclusionExtinction(k.Prefilter);
        mapper->SetNearFieldSlices(k.NearField);
        mapper->SetPreIntegration(k.Preintegration);
        mapper->SetLightVolumeSampleDistance(k.LightVolumeSampleDistance);
        mapper->SetLightDirections(k.LightDirections);
        // --configs: an error map (and the image) of every row.
        const std::string map = opt.Configs.empty()
          ? std::string()
          : "errormap-" + name + "-" + std::to_string(&row - rows.data()) + ".png";
        measureDO(row.first, k.Text(), k.SpacingOverH * h, false, map);
      }
      mapper->SetUseJittering(true);
      mapper->PrefilterOcclusionExtinctionOn();
      points.insert(points.end(), scenePoints.begin(), scenePoints.end());
      renderer->RemoveAllViewProps();
      continue;
    }
    auto settings = [](double dsOverH, int samples, int f, int stride, const char* what)
    {
      std::ostringstream s;
      s << "ds=" << dsOverH << "h " << what << "=" << samples << " f=" << f << " S=" << stride;
      return s.str();
    };

    // The mapper's defaults as a user gets them, and those before issue 12.
    {
      vtkNew<vtkDirectionalOcclusionVolumeMapper> fresh;
      configure(fresh->GetOcclusionMode(), fresh->GetKernelSamples(),
        fresh->GetOcclusionImageSampleDistance(), fresh->GetSlicesPerOcclusionUpdate(), true);
      mapper->SetNearFieldSlices(fresh->GetNearFieldSlices());
      mapper->SetPreIntegration(fresh->GetPreIntegration());
      measureDO("do-default", "defaults: lines dirs=8 f=auto S=4 ds=1h near=auto preintegrated", h,
        false, "errormap-" + name + "-default.png");
    }
    configure(vtkDirectionalOcclusionVolumeMapper::DISK_BLUR, 8, 4, 4);
    measureDO("do-old-default", settings(1, 8, 4, 4, "taps") + " (old default)", h, false,
      "errormap-" + name + "-old-default.png");
    // The new levers at other settings: lines with pre-integration and the
    // near field, over slice spacing and occlusion resolution.
    for (double r : { 1.0, 0.5 })
    {
      for (int f : { 1, 2, 4 })
      {
        configure(vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES, 8, f, 4, true);
        measureDO("do-lines-pi-near", settings(r, 8, f, 4, "dirs") + " preintegrated near=auto",
          r * h, false);
      }
    }
    configure(vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES, 16, 1, 4, true);
    measureDO(
      "do-lines-pi-near", settings(0.25, 16, 1, 4, "dirs") + " preintegrated", 0.25 * h, false);
    // Disk blur: the paper's update (full resolution, every slice).
    for (double r : { 1.0, 0.5 })
    {
      configure(vtkDirectionalOcclusionVolumeMapper::DISK_BLUR, 16, 1, 1);
      measureDO("do-disk", settings(r, 16, 1, 1, "taps"), r * h, false);
    }
    // Straight lines: slices, directions and occlusion resolution.
    bool first = true;
    for (double r :
      opt.Quick ? std::vector<double>{ 1.0, 0.5 } : std::vector<double>{ 1.0, 0.5, 0.25 })
    {
      configure(vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES, 8, 4, 4);
      measureDO("do-lines", settings(r, 8, 4, 4, "dirs"), r * h, false,
        first ? "errormap-" + name + "-lines-f4.png" : "");
      configure(vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES, 8, 2, 4);
      measureDO("do-lines", settings(r, 8, 2, 4, "dirs"), r * h, false);
      configure(vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES, 16, 1, 4);
      measureDO("do-lines", settings(r, 16, 1, 4, "dirs"), r * h, false,
        first ? "errormap-" + name + "-lines-f1.png" : "");
      first = false;
    }
    configure(vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES, 16, 1, 1);
    measureDO("do-lines", settings(0.25, 16, 1, 1, "dirs"), 0.25 * h, false);
    // Plain compositing with the slicer, against V = 1.
    mapper->SetDirectionalOcclusion(false);
    for (double r : { 1.0, 0.5, 0.25 })
    {
      std::ostringstream s;
      s << "ds=" << r << "h";
      measureDO("do-off", s.str(), r * h, true);
    }

    // VTK's ray caster: plain compositing against V = 1; the shadowed one timed.
    vtkNew<vtkOpenGLGPUVolumeRayCastMapper> raycaster;
    raycaster->SetInputData(scene.Image);
    raycaster->AutoAdjustSampleDistancesOff();
    raycaster->LockSampleDistanceToInputSpacingOff();
    volume->SetMapper(raycaster);
    for (double r : { 2.0, 1.0, 0.5, 0.25 })
    {
      raycaster->SetSampleDistance(r * h);
      Point p;
      p.Scene = name;
      p.Method = "raycast";
      std::ostringstream s;
      s << "ds=" << r << "h";
      p.Settings = s.str();
      p.SampleDistance = r * h;
      p.Milliseconds = TimeFrames(window, opt.Frames);
      p.Error = dovr::Compare(WindowImage(window), refPlain);
      scenePoints.push_back(p);
      result("  raycast " + p.Settings + ": " + Format(p.Milliseconds) + " ms, RMSE " +
        Format(p.Error.RMSE) + ", SSIM " + Format(p.Error.SSIM) + " (8-bit window)\n");
      progress.Advance();
    }
    raycaster->SetSampleDistance(h);
    raycaster->SetGlobalIlluminationReach(0.5f);
    raycaster->SetVolumetricScatteringBlending(1.0f);
    scene.Property->ShadeOn();
    {
      Point p;
      p.Scene = name;
      p.Method = "raycast-shadows";
      p.Settings = "ds=1h reach=0.5 blending=1";
      p.SampleDistance = h;
      p.Milliseconds = TimeFrames(window, opt.Frames);
      p.HasError = false;
      scenePoints.push_back(p);
      result("  raycast-shadows: " + Format(p.Milliseconds) + " ms (time only)\n");
      progress.Advance();
    }
    scene.Property->ShadeOff();
    volume->SetMapper(mapper);
    renderer->RemoveAllViewProps();

    WritePlot(opt.Out + "/accuracy-" + name + ".png",
      name + ": error against run time (" + std::to_string(opt.Size) + "^2, llvmpipe)",
      scenePoints);
    points.insert(points.end(), scenePoints.begin(), scenePoints.end());
  }

  progress.Finish();
  std::ofstream csv(opt.Out + (opt.Budget ? "/budget.csv" : "/accuracy.csv"));
  csv << "scene,method,settings,sample_distance,ms_per_frame,rmse,max_abs,psnr,ssim\n";
  for (const Point& p : points)
  {
    csv << p.Scene << "," << p.Method << ",\"" << p.Settings << "\"," << p.SampleDistance << ","
        << p.Milliseconds << ",";
    if (p.HasError)
    {
      csv << p.Error.RMSE << "," << p.Error.MaxAbs << "," << p.Error.PSNR << "," << p.Error.SSIM;
    }
    else
    {
      csv << ",,,";
    }
    csv << "\n";
  }
  std::cout << "wrote " << opt.Out
            << (opt.Budget ? "/budget.csv\n" : "/accuracy.csv and the plots\n");
  return 0;
}
