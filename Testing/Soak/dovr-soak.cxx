// dovr-soak: a long randomized run of the directional-occlusion mapper that
// looks for OpenGL errors, growing memory and leaked OpenGL objects. Run it
// with scripts/soak.sh (docs/soak.md); ctest runs a short one (dovr-soak).
//
// Every frame a seeded RNG changes some of: the camera (orbit, zoom, now and
// then inside the volume), the transfer functions (points added, moved and
// removed, opacity, colour, new function objects, gradient opacity),
// clipping planes (added, moved, removed), the window size, Shade, the
// occlusion mode, DirectionalOcclusion, the cone angle, the sample distance,
// the interpolation, the volume's matrix, an opaque sphere, and now and then
// ReleaseGraphicsResources, an in-place Modified() of the input or a new input
// of another size and scalar type. The first frames (the warm-up) step
// through every shader variant those settings can ask for and every scalar
// type with both interpolations, so the caches are full before the first
// sample.
//
// After each frame it drains glGetError(). At the end of the warm-up, every
// --every frames and at the end it samples VmRSS, the heap in use (glibc's
// mallinfo2: what malloc handed out and did not get back) and the live OpenGL
// objects: the names n for which glIsTexture, glIsBuffer, ..., glIsShader is
// true, n from 1 to --names or to the driver's next name, whichever is
// higher (by default Mesa never reuses names, so they keep climbing). It
// fails (exit 1) when
//   - any OpenGL error or VTK error message occurred;
//   - the heap in use at the end exceeds that after the warm-up by more than
//     --heap-limit MiB (default 16), or the largest of the first half (warm-up
//     sample included) by more than half that;
//   - VmRSS at the end exceeds VmRSS after the warm-up by more than
//     --rss-limit MiB (default 128: a coarse guard, as VmRSS also holds the
//     driver's JIT-compiled shader variants and the heap's free blocks, which
//     grow by up to about 60 MiB over thousands of frames, docs/soak.md);
//   - for any kind of object, the count at the end exceeds the largest count
//     sampled in the first half by more than --object-slack (default 4).
// The run is reproducible: the same --seed and options give the same frames.
#include "dovrProgress.h"
#include "dovrSyntheticVolumes.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <malloc.h>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const char* const Usage = R"(usage: dovr-soak [options]

Renders a volume with vtkDirectionalOcclusionVolumeMapper for many frames while
a seeded RNG changes the camera, transfer functions, clipping planes, window
size, shading, occlusion mode, cone angle, sample distance, input and GPU
resources. Checks glGetError after every frame and samples VmRSS and the live
OpenGL objects; exits 1 on any OpenGL or VTK error or on growth beyond the
limits, 2 on a bad command line.

  --frames N         frames to render, warm-up included (default 3000)
  --seed S           RNG seed (default 1)
  --size N           edge of the synthetic ball volume, N^3 float (default 64)
  --warmup N         frames before the reference sample (default 256, at least 64)
  --every N          frames between samples (default 100)
  --csv FILE         write the samples as CSV
  --names N          probe OpenGL names 1..N at least, more when the driver's
                     next name is higher (default 4096)
  --heap-limit MIB   allowed growth of the heap in use from the warm-up to the end
                     (default 16; half of it from the first half's maximum)
  --rss-limit MIB    allowed VmRSS growth from the warm-up to the end (default 128)
  --object-slack N   allowed objects per kind above the first half's maximum (default 4)
  --trace            print what changed in every frame and its render time
  -h, --help         this text
)";

constexpr int NumberOfKinds = 7;
const char* const KindNames[NumberOfKinds] = { "textures", "buffers", "framebuffers",
  "renderbuffers", "vertex arrays", "programs", "shaders" };
using Counts = std::array<int, NumberOfKinds>;

struct Options
{
  int Frames = 3000;
  std::uint32_t Seed = 1;
  int Size = 64;
  int Warmup = 256;
  int Every = 100;
  std::string Csv;
  int Names = 4096;
  double HeapLimit = 16.0;
  double RssLimit = 128.0;
  int ObjectSlack = 4;
  bool Trace = false;
};

struct Sample
{
  int Frame = 0;
  double Seconds = 0.0;
  double CpuSeconds = 0.0;
  double RssMiB = 0.0;
  double HeapMiB = 0.0;
  Counts Objects = {};
  int ProbedNames = 0;
};

struct GLErrorRecord
{
  int Frame;
  unsigned int Code;
  const char* Where;
};

// The frame being rendered, for messages.
int CurrentFrame = -1;

// Portable across standard libraries: only mt19937's raw output is used.
class Random
{
public:
  explicit Random(std::uint32_t seed)
    : Engine(seed)
  {
  }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * (this->Engine() / 4294967296.0); }
  int Int(int lo, int hi) { return lo + static_cast<int>(this->Engine() % (hi - lo + 1)); }
  bool Chance(double p) { return this->Uniform(0.0, 1.0) < p; }

private:
  std::mt19937 Engine;
};

const char* GLErrorName(unsigned int code)
{
  switch (code)
  {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown GL error";
  }
}

// Pending OpenGL errors, oldest first (bounded: a lost context repeats one).
std::vector<unsigned int> DrainGLErrors()
{
  std::vector<unsigned int> codes;
  for (int i = 0; i < 32; ++i)
  {
    const GLenum code = glGetError();
    if (code == GL_NO_ERROR)
    {
      break;
    }
    codes.push_back(code);
  }
  return codes;
}

// The mapper, with OpenGL errors drained before and after its Render, so that
// errors raised inside it are told apart from the rest of the frame's.
class vtkDOSoakMapper : public vtkDirectionalOcclusionVolumeMapper
{
public:
  static vtkDOSoakMapper* New();
  vtkTypeMacro(vtkDOSoakMapper, vtkDirectionalOcclusionVolumeMapper);

  void Render(vtkRenderer* ren, vtkVolume* vol) override
  {
    for (unsigned int code : DrainGLErrors())
    {
      this->Errors.push_back({ CurrentFrame, code, "before the mapper's Render" });
    }
    this->Superclass::Render(ren, vol);
    for (unsigned int code : DrainGLErrors())
    {
      this->Errors.push_back({ CurrentFrame, code, "in the mapper's Render" });
    }
  }

  std::vector<GLErrorRecord> Errors;

protected:
  vtkDOSoakMapper() = default;
  ~vtkDOSoakMapper() override = default;

private:
  vtkDOSoakMapper(const vtkDOSoakMapper&) = delete;
  void operator=(const vtkDOSoakMapper&) = delete;
};
vtkStandardNewMacro(vtkDOSoakMapper);

// Counts VTK's error and warning messages and prefixes them with the frame.
class vtkDOSoakOutputWindow : public vtkOutputWindow
{
public:
  static vtkDOSoakOutputWindow* New();
  vtkTypeMacro(vtkDOSoakOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override
  {
    ++this->Errors;
    this->Superclass::DisplayErrorText(this->Prefixed(text).c_str());
  }
  void DisplayWarningText(const char* text) override
  {
    ++this->Warnings;
    this->Superclass::DisplayWarningText(this->Prefixed(text).c_str());
  }
  void DisplayGenericWarningText(const char* text) override
  {
    ++this->Warnings;
    this->Superclass::DisplayGenericWarningText(this->Prefixed(text).c_str());
  }

  int Errors = 0;
  int Warnings = 0;

protected:
  vtkDOSoakOutputWindow() = default;
  ~vtkDOSoakOutputWindow() override = default;

private:
  vtkDOSoakOutputWindow(const vtkDOSoakOutputWindow&) = delete;
  void operator=(const vtkDOSoakOutputWindow&) = delete;

  static std::string Prefixed(const char* text)
  {
    return "dovr-soak: frame " + std::to_string(CurrentFrame) + ": " + (text ? text : "");
  }
};
vtkStandardNewMacro(vtkDOSoakOutputWindow);

// Bytes malloc has handed out and not got back, all arenas (glibc), in MiB;
// unlike VmRSS it leaves out code the driver JIT-compiles into mmapped pages.
double HeapInUseMiB()
{
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd) / (1024.0 * 1024.0);
#else
  return -1.0;
#endif
}

double ResidentMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmRSS:", 0) == 0)
    {
      return std::strtod(line.c_str() + 6, nullptr) / 1024.0; // the line is in kB
    }
  }
  return -1.0;
}

// The name the driver would give the next object of kind k (made and deleted
// at once, never bound). Drivers that never reuse names (Mesa by default)
// hand out one more than the highest name ever used.
GLuint NextName(int k)
{
  GLuint n = 0;
  switch (k)
  {
    case 0:
      glGenTextures(1, &n);
      glDeleteTextures(1, &n);
      break;
    case 1:
      glGenBuffers(1, &n);
      glDeleteBuffers(1, &n);
      break;
    case 2:
      glGenFramebuffers(1, &n);
      glDeleteFramebuffers(1, &n);
      break;
    case 3:
      glGenRenderbuffers(1, &n);
      glDeleteRenderbuffers(1, &n);
      break;
    case 4:
      glGenVertexArrays(1, &n);
      glDeleteVertexArrays(1, &n);
      break;
    default: // programs and shaders share one name space
      n = glCreateShader(GL_VERTEX_SHADER);
      glDeleteShader(n);
      break;
  }
  return n;
}

// Live OpenGL objects of each kind among the names 1..max(names, next name of
// any kind); `probed` gets that bound, `next` the driver's next name and
// `highest` the largest live name found (one above `next` and near `names`
// means the driver reuses names and objects above `names` may be missed).
Counts CountObjects(int names, int& probed, int& highest, int& next)
{
  GLuint top = 0;
  for (int k = 0; k < NumberOfKinds; ++k)
  {
    top = std::max(top, NextName(k));
  }
  next = static_cast<int>(top);
  top = std::max(top, static_cast<GLuint>(names));
  Counts counts = {};
  highest = 0;
  for (GLuint n = 1; n <= top; ++n)
  {
    const bool live[NumberOfKinds] = { glIsTexture(n) == GL_TRUE, glIsBuffer(n) == GL_TRUE,
      glIsFramebuffer(n) == GL_TRUE, glIsRenderbuffer(n) == GL_TRUE, glIsVertexArray(n) == GL_TRUE,
      glIsProgram(n) == GL_TRUE, glIsShader(n) == GL_TRUE };
    for (int k = 0; k < NumberOfKinds; ++k)
    {
      if (live[k])
      {
        ++counts[k];
        highest = static_cast<int>(n);
      }
    }
  }
  probed = static_cast<int>(top);
  return counts;
}

bool ParseInt(const char* text, int lo, int& value)
{
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > 100000000)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

// Returns 0 to run, 1 after --help, 2 on a bad command line.
int ParseOptions(int argc, char* argv[], Options& options)
{
  auto bad = [](const std::string& message)
  {
    std::cerr << "dovr-soak: error: " << message << " (see --help)\n";
    return 2;
  };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      std::cout << Usage;
      return 1;
    }
    if (arg == "--trace")
    {
      options.Trace = true;
      continue;
    }
    if (i + 1 >= argc)
    {
      return bad("unknown option or missing value: " + arg);
    }
    const char* value = argv[++i];
    int n = 0;
    if (arg == "--frames" && ParseInt(value, 1, n))
    {
      options.Frames = n;
    }
    else if (arg == "--seed" && ParseInt(value, 0, n))
    {
      options.Seed = static_cast<std::uint32_t>(n);
    }
    else if (arg == "--size" && ParseInt(value, 2, n) && n <= 512)
    {
      options.Size = n;
    }
    else if (arg == "--warmup" && ParseInt(value, 64, n))
    {
      options.Warmup = n;
    }
    else if (arg == "--every" && ParseInt(value, 1, n))
    {
      options.Every = n;
    }
    else if (arg == "--names" && ParseInt(value, 1, n))
    {
      options.Names = n;
    }
    else if (arg == "--object-slack" && ParseInt(value, 0, n))
    {
      options.ObjectSlack = n;
    }
    else if (arg == "--rss-limit" || arg == "--heap-limit")
    {
      char* end = nullptr;
      const double limit = std::strtod(value, &end);
      if (end == value || *end != '\0' || !(limit >= 0.0))
      {
        return bad("bad value for " + arg + ": " + value);
      }
      (arg == "--rss-limit" ? options.RssLimit : options.HeapLimit) = limit;
    }
    else if (arg == "--csv")
    {
      options.Csv = value;
    }
    else
    {
      return bad("unknown option or bad value: " + arg + " " + value);
    }
  }
  if (options.Frames <= options.Warmup)
  {
    return bad("--frames must exceed --warmup (" + std::to_string(options.Warmup) + ")");
  }
  return 0;
}

const int ScalarTypes[13] = { VTK_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT,
  VTK_UNSIGNED_SHORT, VTK_INT, VTK_UNSIGNED_INT, VTK_LONG, VTK_UNSIGNED_LONG, VTK_LONG_LONG,
  VTK_UNSIGNED_LONG_LONG, VTK_FLOAT, VTK_DOUBLE };

// A soft ball plus a ripple, `dims` samples on about [-0.5, 0.5]^3, values
// mapped onto [lo, hi] and stored as `type`.
vtkSmartPointer<vtkImageData> MakeInput(
  const int dims[3], int type, double lo, double hi, Random& random)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  double spacing[3], origin[3];
  for (int a = 0; a < 3; ++a)
  {
    spacing[a] = random.Uniform(0.7, 1.4) / (dims[a] - 1);
    origin[a] = -0.5 * spacing[a] * (dims[a] - 1);
  }
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->AllocateScalars(type, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const double radius = random.Uniform(0.2, 0.45);
  const double ripple = random.Uniform(4.0, 20.0);
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        const double x = double(i) / (dims[0] - 1) - 0.5;
        const double y = double(j) / (dims[1] - 1) - 0.5;
        const double z = double(k) / (dims[2] - 1) - 0.5;
        const double r = std::sqrt(x * x + y * y + z * z);
        const double ball = 1.0 / (1.0 + std::exp((r - radius) * 40.0));
        const double v =
          std::clamp(0.8 * ball + 0.2 * (0.5 + 0.5 * std::sin(ripple * x)), 0.0, 1.0);
        scalars->SetComponent(id, 0, std::round(lo + v * (hi - lo)));
      }
    }
  }
  return image;
}

class Soak
{
public:
  explicit Soak(const Options& options)
    : Opts(options)
    , Rng(options.Seed)
  {
  }

  int Run();

private:
  void SetUp();
  void Mutate(int frame);
  void ApplyTransferFunctions();
  void MutateTransferFunctions();
  void SetClipPlaneCount(int count, bool throughCentre = false);
  void MutateClipPlanes();
  void NewInput(int forcedType = -1);
  void ModifyInput();
  void MutateCamera();
  void SetParallel(bool parallel);
  void SetOcclusion(bool on);
  void SetShade(bool on);
  void SetGradientOpacity(bool on);
  void SetOcclusionMode(int mode);
  void TakeSample(int frame);
  void ReplaceMapper();
  int Report();
  void WriteCsv() const;

  std::ostringstream& Note()
  {
    if (this->Events.tellp() > 0)
    {
      this->Events << "; ";
    }
    return this->Events;
  }

  const Options& Opts;
  Random Rng;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkDOSoakMapper> Mapper = vtkSmartPointer<vtkDOSoakMapper>::New();
  vtkNew<vtkActor> Sphere;
  vtkSmartPointer<vtkImageData> Ball;
  vtkSmartPointer<vtkImageData> Image;
  std::vector<vtkSmartPointer<vtkPlane>> Planes;

  // Transfer functions on [0, 1], mapped onto the input's scalar range.
  std::vector<std::array<double, 2>> OpacityPoints;
  std::vector<std::array<double, 4>> ColorPoints;
  double OpacityScale = 1.0;
  double UnitDistanceFactor = 4.0; // ScalarOpacityUnitDistance in voxels
  bool Gray = false;
  vtkSmartPointer<vtkPiecewiseFunction> Opacity;
  vtkSmartPointer<vtkColorTransferFunction> Color;
  vtkSmartPointer<vtkPiecewiseFunction> GrayColor;
  vtkSmartPointer<vtkPiecewiseFunction> GradientOpacity;

  double Zoom = 1.0;
  int InsideFrames = 0; // > 0 while the camera is inside the volume
  std::ostringstream Events;

  std::chrono::steady_clock::time_point Start;
  std::clock_t StartCpu = 0;
  std::vector<double> FrameMilliseconds;
  std::vector<GLErrorRecord> FrameErrors; // found after the frame
  std::vector<std::string> ErrorFrameEvents;
  std::vector<Sample> Samples;
  int HighestName = 0;
  int ProbedNames = 0;
  int NextName = 0;
  int NewInputs = 0, Releases = 0, Modifies = 0, Replacements = 0;
  vtkSmartPointer<vtkDOSoakOutputWindow> Output;
};

void Soak::SetUp()
{
  this->Output = vtkSmartPointer<vtkDOSoakOutputWindow>::New();
  vtkOutputWindow::SetInstance(this->Output);

  this->Window->SetMultiSamples(0);
  this->Window->SetSize(96, 96);
  this->Window->AddRenderer(this->Renderer);
  this->Renderer->SetBackground(0.1, 0.1, 0.15);

  this->Ball = dovr::MakeBall(this->Opts.Size, VTK_FLOAT);
  this->Image = this->Ball;
  this->Mapper->SetInputData(this->Image);
  this->Volume->SetMapper(this->Mapper);
  this->Volume->SetProperty(this->Property);
  this->Renderer->AddVolume(this->Volume);

  vtkNew<vtkSphereSource> source;
  source->SetRadius(0.18);
  source->SetThetaResolution(24);
  source->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(source->GetOutputPort());
  this->Sphere->SetMapper(sphereMapper);
  this->Sphere->GetProperty()->SetColor(0.8, 0.3, 0.2);
  this->Sphere->VisibilityOff();
  this->Renderer->AddActor(this->Sphere);

  this->OpacityPoints = { { 0.0, 0.0 }, { 0.3, 0.0 }, { 0.6, 0.4 }, { 1.0, 0.8 } };
  this->ColorPoints = { { 0.0, 0.9, 0.5, 0.3 }, { 0.5, 0.9, 0.8, 0.6 }, { 1.0, 1.0, 1.0, 0.9 } };
  this->Opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  this->Color = vtkSmartPointer<vtkColorTransferFunction>::New();
  this->GrayColor = vtkSmartPointer<vtkPiecewiseFunction>::New();
  this->GradientOpacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  this->Property->SetScalarOpacity(this->Opacity);
  this->Property->SetColor(this->Color);
  this->Property->SetGradientOpacity(this->GradientOpacity);
  this->Property->DisableGradientOpacityOn();
  this->Property->SetInterpolationTypeToLinear();
  this->ApplyTransferFunctions();

  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0.3, -1.0, 0.5);
  camera->SetViewUp(0, 0, 1);
  this->Renderer->ResetCamera();
}

void Soak::ApplyTransferFunctions()
{
  double range[2];
  this->Image->GetScalarRange(range);
  const double width = range[1] > range[0] ? range[1] - range[0] : 1.0;
  this->Opacity->RemoveAllPoints();
  for (const auto& p : this->OpacityPoints)
  {
    this->Opacity->AddPoint(range[0] + p[0] * width, std::min(1.0, p[1] * this->OpacityScale));
  }
  this->Color->RemoveAllPoints();
  this->GrayColor->RemoveAllPoints();
  for (const auto& p : this->ColorPoints)
  {
    this->Color->AddRGBPoint(range[0] + p[0] * width, p[1], p[2], p[3]);
    this->GrayColor->AddPoint(range[0] + p[0] * width, (p[1] + p[2] + p[3]) / 3.0);
  }
  // Gradient magnitudes are in scalar units per world unit; the volume is
  // about one unit wide.
  this->GradientOpacity->RemoveAllPoints();
  this->GradientOpacity->AddPoint(0.0, 0.1);
  this->GradientOpacity->AddPoint(2.0 * width, 1.0);
  double spacing[3];
  this->Image->GetSpacing(spacing);
  const double h = std::min({ spacing[0], spacing[1], spacing[2] });
  this->Property->SetScalarOpacityUnitDistance(this->UnitDistanceFactor * h);
}

void Soak::MutateTransferFunctions()
{
  const int what = this->Rng.Int(0, 6);
  auto& o = this->OpacityPoints;
  auto& c = this->ColorPoints;
  switch (what)
  {
    case 0:
      if (o.size() < 12)
      {
        o.push_back({ this->Rng.Uniform(0, 1), this->Rng.Uniform(0, 1) });
        this->Note() << "TF: add point";
      }
      break;
    case 1:
      if (o.size() > 2)
      {
        o.erase(o.begin() + this->Rng.Int(0, static_cast<int>(o.size()) - 1));
        this->Note() << "TF: remove point";
      }
      break;
    case 2:
    {
      auto& p = o[this->Rng.Int(0, static_cast<int>(o.size()) - 1)];
      p[0] = std::clamp(p[0] + this->Rng.Uniform(-0.2, 0.2), 0.0, 1.0);
      p[1] = std::clamp(p[1] + this->Rng.Uniform(-0.3, 0.3), 0.0, 1.0);
      this->Note() << "TF: move point";
      break;
    }
    case 3:
      this->OpacityScale = this->Rng.Uniform(0.1, 3.0);
      this->Note() << "TF: opacity x" << this->OpacityScale;
      break;
    case 4:
    {
      auto& p = c[this->Rng.Int(0, static_cast<int>(c.size()) - 1)];
      p = { p[0], this->Rng.Uniform(0, 1), this->Rng.Uniform(0, 1), this->Rng.Uniform(0, 1) };
      this->Note() << "TF: colour";
      break;
    }
    case 5:
      // New function objects: the mapper must follow the property's new pointers.
      this->Opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
      this->Color = vtkSmartPointer<vtkColorTransferFunction>::New();
      this->GrayColor = vtkSmartPointer<vtkPiecewiseFunction>::New();
      this->Gray = this->Rng.Chance(0.3);
      this->Property->SetScalarOpacity(this->Opacity);
      if (this->Gray)
      {
        this->Property->SetColor(this->GrayColor);
      }
      else
      {
        this->Property->SetColor(this->Color);
      }
      this->Note() << "TF: new functions" << (this->Gray ? " (gray)" : "");
      break;
    default:
      this->UnitDistanceFactor = this->Rng.Uniform(0.5, 8.0);
      this->Note() << "TF: unit distance " << this->UnitDistanceFactor << " voxels";
      break;
  }
  this->ApplyTransferFunctions();
}

void Soak::SetClipPlaneCount(int count, bool throughCentre)
{
  double bounds[6];
  this->Volume->GetBounds(bounds);
  while (static_cast<int>(this->Planes.size()) < count)
  {
    auto plane = vtkSmartPointer<vtkPlane>::New();
    double normal[3] = { this->Rng.Uniform(-1, 1), this->Rng.Uniform(-1, 1),
      this->Rng.Uniform(-1, 1) };
    if (vtkMath::Normalize(normal) == 0.0)
    {
      normal[0] = 1.0;
    }
    double origin[3];
    for (int a = 0; a < 3; ++a)
    {
      const double centre = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
      const double shift = throughCentre ? 0.0 : this->Rng.Uniform(-0.3, 0.3);
      origin[a] = centre + shift * (bounds[2 * a + 1] - bounds[2 * a]);
    }
    plane->SetNormal(normal);
    plane->SetOrigin(origin);
    this->Mapper->AddClippingPlane(plane);
    this->Planes.push_back(plane);
  }
  while (static_cast<int>(this->Planes.size()) > count)
  {
    const int i = this->Rng.Int(0, static_cast<int>(this->Planes.size()) - 1);
    this->Mapper->RemoveClippingPlane(this->Planes[i]);
    this->Planes.erase(this->Planes.begin() + i);
  }
}

void Soak::MutateClipPlanes()
{
  const int n = static_cast<int>(this->Planes.size());
  if (n < 3 && this->Rng.Chance(0.35))
  {
    this->SetClipPlaneCount(n + 1);
    this->Note() << "clip: add (" << n + 1 << ")";
  }
  else if (n > 0 && this->Rng.Chance(0.4))
  {
    this->SetClipPlaneCount(n - 1);
    this->Note() << "clip: remove (" << n - 1 << ")";
  }
  else if (n > 0)
  {
    vtkPlane* plane = this->Planes[this->Rng.Int(0, n - 1)];
    double origin[3], normal[3];
    plane->GetOrigin(origin);
    plane->GetNormal(normal);
    for (int a = 0; a < 3; ++a)
    {
      origin[a] += this->Rng.Uniform(-0.1, 0.1);
      normal[a] += this->Rng.Uniform(-0.3, 0.3);
    }
    if (vtkMath::Normalize(normal) > 0.0)
    {
      plane->SetNormal(normal);
    }
    plane->SetOrigin(origin);
    this->Note() << "clip: move";
  }
}

void Soak::NewInput(int forcedType)
{
  ++this->NewInputs;
  if (forcedType < 0 && this->Image != this->Ball && this->Rng.Chance(0.3))
  {
    this->Image = this->Ball;
    this->Note() << "input: the ball again";
  }
  else
  {
    const int type = forcedType >= 0 ? forcedType : ScalarTypes[this->Rng.Int(0, 12)];
    int dims[3];
    for (int& d : dims)
    {
      d = this->Rng.Int(8, this->Opts.Size + 8);
    }
    // Values every type holds; signed types get negative values too.
    double lo = 0.0, hi = 100.0;
    switch (type)
    {
      case VTK_SIGNED_CHAR:
      case VTK_CHAR:
        lo = -100.0;
        break;
      case VTK_SHORT:
        lo = -1000.0;
        hi = 3000.0;
        break;
      case VTK_UNSIGNED_SHORT:
        hi = 60000.0;
        break;
      case VTK_INT:
      case VTK_LONG:
      case VTK_LONG_LONG:
        lo = -1.0e6;
        hi = 1.0e6;
        break;
      case VTK_UNSIGNED_INT:
      case VTK_UNSIGNED_LONG:
      case VTK_UNSIGNED_LONG_LONG:
        hi = 4.0e9;
        break;
      case VTK_FLOAT:
      case VTK_DOUBLE:
        lo = this->Rng.Uniform(-1000.0, 0.0);
        hi = lo + std::pow(10.0, this->Rng.Uniform(0.0, 4.0));
        break;
      default:
        break;
    }
    this->Image = MakeInput(dims, type, lo, hi, this->Rng);
    this->Note() << "input: new " << dims[0] << "x" << dims[1] << "x" << dims[2] << " "
                 << vtkImageScalarTypeNameMacro(type);
  }
  this->Mapper->SetInputData(this->Image);
  this->ApplyTransferFunctions();
  this->Renderer->ResetCamera();
  this->Zoom = 1.0;
  this->InsideFrames = 0;
}

void Soak::ModifyInput()
{
  ++this->Modifies;
  // Change a slab of values in place, then mark either the array or the image.
  if (this->Image == this->Ball)
  {
    this->Ball = dovr::MakeBall(this->Opts.Size, VTK_FLOAT); // keep the original intact
    this->Image = this->Ball;
    this->Mapper->SetInputData(this->Image);
  }
  vtkDataArray* scalars = this->Image->GetPointData()->GetScalars();
  int dims[3];
  this->Image->GetDimensions(dims);
  const int k0 = this->Rng.Int(0, dims[2] - 1);
  const int k1 = std::min(dims[2] - 1, k0 + this->Rng.Int(0, dims[2] / 4));
  double range[2];
  scalars->GetRange(range);
  const double value = std::round(range[0] + this->Rng.Uniform(0, 1) * (range[1] - range[0]));
  const vtkIdType slab = static_cast<vtkIdType>(dims[0]) * dims[1];
  for (vtkIdType id = k0 * slab; id < (k1 + 1) * slab; id += this->Rng.Int(1, 7))
  {
    scalars->SetComponent(id, 0, value);
  }
  if (this->Rng.Chance(0.5))
  {
    scalars->Modified();
    this->Note() << "input: scalars Modified() (slices " << k0 << "-" << k1 << ")";
  }
  else
  {
    this->Image->Modified();
    this->Note() << "input: image Modified() (slices " << k0 << "-" << k1 << ")";
  }
}

void Soak::SetParallel(bool parallel)
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  if (camera->GetParallelProjection() != (parallel ? 1 : 0))
  {
    camera->SetParallelProjection(parallel);
    camera->SetViewAngle(30.0);
    this->Renderer->ResetCamera();
    this->Zoom = 1.0;
    this->InsideFrames = 0;
    this->Note() << (parallel ? "parallel projection" : "perspective projection");
  }
}

void Soak::MutateCamera()
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->Azimuth(this->Rng.Uniform(-12.0, 12.0));
  camera->Elevation(this->Rng.Uniform(-6.0, 6.0));
  camera->OrthogonalizeViewUp();
  if (this->Rng.Chance(0.05))
  {
    const double factor = this->Rng.Uniform(0.8, 1.25);
    if (this->Zoom * factor > 0.5 && this->Zoom * factor < 4.0)
    {
      camera->Zoom(factor);
      this->Zoom *= factor;
      this->Note() << "camera: zoom " << this->Zoom;
    }
  }
  if (this->InsideFrames > 0 && --this->InsideFrames == 0)
  {
    this->Renderer->ResetCamera();
    this->Zoom = 1.0;
    this->Note() << "camera: back outside";
  }
  else if (this->InsideFrames == 0 && this->Rng.Chance(0.02))
  {
    double bounds[6];
    this->Volume->GetBounds(bounds);
    double position[3], focal[3];
    double direction[3] = { this->Rng.Uniform(-1, 1), this->Rng.Uniform(-1, 1),
      this->Rng.Uniform(-1, 1) };
    if (vtkMath::Normalize(direction) == 0.0)
    {
      direction[1] = 1.0;
    }
    for (int a = 0; a < 3; ++a)
    {
      const double centre = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
      const double extent = bounds[2 * a + 1] - bounds[2 * a];
      position[a] = centre + this->Rng.Uniform(-0.3, 0.3) * extent;
      focal[a] = position[a] + 0.5 * direction[a];
    }
    camera->SetPosition(position);
    camera->SetFocalPoint(focal);
    const double up[3] = { direction[1] - direction[2], direction[2] - direction[0],
      direction[0] - direction[1] };
    camera->SetViewUp(up);
    camera->OrthogonalizeViewUp();
    this->InsideFrames = this->Rng.Int(1, 10);
    this->Note() << "camera: inside the volume for " << this->InsideFrames << " frames";
  }
  this->Renderer->ResetCameraClippingRange();
}

void Soak::SetOcclusion(bool on)
{
  if (this->Mapper->GetDirectionalOcclusion() != on)
  {
    this->Mapper->SetDirectionalOcclusion(on);
    this->Note() << "DirectionalOcclusion " << (on ? "on" : "off");
  }
}

void Soak::SetShade(bool on)
{
  if ((this->Property->GetShade() != 0) != on)
  {
    this->Property->SetShade(on);
    this->Note() << "Shade " << (on ? "on" : "off");
  }
}

void Soak::SetGradientOpacity(bool on)
{
  if ((this->Property->GetDisableGradientOpacity() == 0) != on)
  {
    this->Property->SetDisableGradientOpacity(!on);
    this->Note() << "gradient opacity " << (on ? "on" : "off");
  }
}

void Soak::SetOcclusionMode(int mode)
{
  if (this->Mapper->GetOcclusionMode() != mode)
  {
    this->Mapper->SetOcclusionMode(mode);
    this->Note() << (mode == vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES ? "STRAIGHT_LINES"
                                                                                 : "DISK_BLUR");
  }
}

void Soak::Mutate(int frame)
{
  Random& r = this->Rng;
  if (frame < this->Opts.Warmup)
  {
    // Every combination of what selects a shader variant: the eye pass's
    // (occlusion, Shade, gradient opacity, projection, planes) and, with the
    // mode tied to Shade (which the occlusion pass ignores), the occlusion
    // pass's (mode, gradient opacity, projection, planes).
    // Bit 6: ConeAngle 0 (no occlusion passes, the eye pass's own V). The
    // warm-up's planes pass through the centre, so something is always left
    // to draw (tight slicing draws nothing, and compiles nothing, otherwise).
    // Groups of 16 slices: frames of several groups also build the eye pass's
    // open-ray test variant (the whole-sweep early stop).
    const int bits = frame % 128;
    this->Mapper->SetConeAngle((bits & 64) ? 0.0 : 30.0);
    this->Mapper->SetSlicesPerPass(16);
    // The second half asks for 10000 frames per second: the interactive
    // level of detail (spread slices, half the disk's taps) in every variant.
    this->Window->SetDesiredUpdateRate((frame / 128) % 2 ? 10000.0 : 0.0001);
    this->SetOcclusion((bits & 1) != 0);
    this->SetShade((bits & 2) != 0);
    this->SetOcclusionMode((bits & 2) ? vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES
                                      : vtkDirectionalOcclusionVolumeMapper::DISK_BLUR);
    this->SetGradientOpacity((bits & 4) != 0);
    this->SetParallel((bits & 8) != 0);
    const int planes = (bits >> 4) & 3;
    if (planes != static_cast<int>(this->Planes.size()))
    {
      this->SetClipPlaneCount(0);
      this->SetClipPlaneCount(planes, true);
      this->Note() << "clip: " << planes << " planes";
    }
    this->Sphere->SetVisibility((frame / 128) % 2 == 1);
    // Every scalar type, with both interpolations: the driver's texture and
    // sampler variants (llvmpipe compiles them on first use).
    this->Property->SetInterpolationType(
      (frame / 4) % 2 ? VTK_NEAREST_INTERPOLATION : VTK_LINEAR_INTERPOLATION);
    if (frame % 8 == 7)
    {
      this->NewInput(ScalarTypes[(frame / 8) % 13]);
    }
  }
  else
  {
    if (frame == this->Opts.Warmup || r.Chance(0.03))
    {
      static const double rates[3] = { 0.0001, 15.0, 10000.0 };
      this->Window->SetDesiredUpdateRate(frame == this->Opts.Warmup ? 0.0001 : rates[r.Int(0, 2)]);
      this->Note() << "desired update rate " << this->Window->GetDesiredUpdateRate();
    }
    if (frame == this->Opts.Warmup || r.Chance(0.02))
    {
      this->Mapper->SetSlicesPerPass(frame == this->Opts.Warmup ? 128 : r.Int(8, 256));
      this->Note() << "slices per pass " << this->Mapper->GetSlicesPerPass();
    }
    if (r.Chance(0.03))
    {
      this->SetShade(this->Property->GetShade() == 0);
    }
    if (r.Chance(0.03))
    {
      this->SetOcclusionMode(1 - this->Mapper->GetOcclusionMode());
    }
    if (r.Chance(0.02))
    {
      this->SetOcclusion(!this->Mapper->GetDirectionalOcclusion());
    }
    if (r.Chance(0.02))
    {
      this->SetGradientOpacity(this->Property->GetDisableGradientOpacity() != 0);
    }
    if (r.Chance(0.01))
    {
      this->SetParallel(!this->Renderer->GetActiveCamera()->GetParallelProjection());
    }
    if (r.Chance(0.08))
    {
      this->MutateClipPlanes();
    }
    if (r.Chance(0.02))
    {
      this->Sphere->SetVisibility(!this->Sphere->GetVisibility());
      this->Note() << "sphere " << (this->Sphere->GetVisibility() ? "shown" : "hidden");
    }
  }

  if (r.Chance(0.1))
  {
    const bool tiny = r.Chance(0.05);
    const int w = tiny ? r.Int(1, 8) : r.Int(32, 160);
    const int h = tiny ? r.Int(1, 8) : r.Int(32, 160);
    this->Window->SetSize(w, h);
    this->Note() << "window " << w << "x" << h;
  }
  if (r.Chance(0.15))
  {
    this->MutateTransferFunctions();
  }
  if (r.Chance(0.1))
  {
    this->Mapper->SetConeAngle(r.Chance(0.1) ? 0.0 : r.Uniform(0.0, 89.0));
    this->Note() << "cone angle " << this->Mapper->GetConeAngle();
  }
  if (r.Chance(0.05))
  {
    double spacing[3];
    this->Image->GetSpacing(spacing);
    const double h = std::min({ spacing[0], spacing[1], spacing[2] });
    this->Mapper->SetSampleDistance(r.Chance(0.4) ? 0.0 : h * r.Uniform(0.5, 3.0));
    this->Note() << "sample distance " << this->Mapper->GetSampleDistance();
  }
  if (r.Chance(0.03))
  {
    this->Property->SetAmbient(r.Uniform(0.0, 0.5));
    this->Property->SetDiffuse(r.Uniform(0.3, 1.0));
    this->Property->SetSpecular(r.Uniform(0.0, 0.6));
    this->Property->SetSpecularPower(r.Uniform(1.0, 60.0));
    this->Note() << "Phong coefficients";
  }
  if (r.Chance(0.02))
  {
    const bool linear = this->Property->GetInterpolationType() != VTK_LINEAR_INTERPOLATION;
    this->Property->SetInterpolationType(
      linear ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
    this->Note() << (linear ? "linear" : "nearest") << " interpolation";
  }
  if (r.Chance(0.01))
  {
    if (r.Chance(0.3))
    {
      this->Volume->SetOrientation(0, 0, 0);
      this->Volume->SetScale(1.0);
      this->Note() << "volume matrix: identity";
    }
    else
    {
      this->Volume->SetOrientation(
        r.Uniform(-180, 180), r.Uniform(-180, 180), r.Uniform(-180, 180));
      this->Volume->SetScale(r.Uniform(0.6, 1.4), r.Uniform(0.6, 1.4), r.Uniform(0.6, 1.4));
      this->Note() << "volume matrix: rotated and scaled";
    }
  }
  if (r.Chance(0.02))
  {
    this->ModifyInput();
  }
  if (r.Chance(0.01))
  {
    this->NewInput();
  }
  // Not in the warm-up: its sample should hold every variant's quad helper
  // (one vertex array each), the most a run can have.
  if (r.Chance(0.01) && frame >= this->Opts.Warmup)
  {
    ++this->Releases;
    this->Mapper->ReleaseGraphicsResources(this->Window);
    this->Note() << "ReleaseGraphicsResources";
  }
  else if (r.Chance(0.01) && frame >= this->Opts.Warmup)
  {
    this->ReplaceMapper();
  }
  this->MutateCamera();
}

// A new mapper with the old one's settings; the old one is deleted while the
// window lives, and nobody released it first: its OpenGL objects must go.
void Soak::ReplaceMapper()
{
  auto next = vtkSmartPointer<vtkDOSoakMapper>::New();
  vtkDOSoakMapper* old = this->Mapper;
  next->SetInputData(this->Image);
  for (const vtkSmartPointer<vtkPlane>& plane : this->Planes)
  {
    next->AddClippingPlane(plane);
  }
  next->SetOcclusionMode(old->GetOcclusionMode());
  next->SetDirectionalOcclusion(old->GetDirectionalOcclusion());
  next->SetConeAngle(old->GetConeAngle());
  next->SetSampleDistance(old->GetSampleDistance());
  next->SetSlicesPerPass(old->GetSlicesPerPass());
  next->Errors = std::move(old->Errors);
  this->Volume->SetMapper(next);
  this->Mapper = next; // the old mapper is deleted here
  ++this->Replacements;
  this->Note() << "new mapper (the old one deleted)";
}

void Soak::TakeSample(int frame)
{
  this->Window->MakeCurrent();
  Sample s;
  s.Frame = frame;
  s.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  s.CpuSeconds = static_cast<double>(std::clock() - this->StartCpu) / CLOCKS_PER_SEC;
  s.RssMiB = ResidentMiB();
  s.HeapMiB = HeapInUseMiB();
  int highest = 0, next = 0;
  s.Objects = CountObjects(this->Opts.Names, s.ProbedNames, highest, next);
  this->HighestName = std::max(this->HighestName, highest);
  this->ProbedNames = std::max(this->ProbedNames, s.ProbedNames);
  this->NextName = std::max(this->NextName, next);
  this->Samples.push_back(s);
  std::cout << "frame " << std::setw(5) << frame << std::fixed << std::setprecision(1) << "  "
            << std::setw(7) << s.Seconds << " s (CPU " << std::setw(7) << s.CpuSeconds
            << " s)  RSS " << std::setw(6) << s.RssMiB << " MiB  heap " << std::setw(6) << s.HeapMiB
            << " MiB ";
  for (int k = 0; k < NumberOfKinds; ++k)
  {
    std::cout << " " << KindNames[k] << " " << s.Objects[k];
  }
  std::cout << " (names 1.." << s.ProbedNames << ")" << std::endl;
}

void Soak::WriteCsv() const
{
  std::ofstream csv(this->Opts.Csv);
  csv << "frame,seconds,cpu_seconds,rss_mib,heap_mib,textures,buffers,framebuffers,renderbuffers,"
         "vertex_arrays,"
         "programs,shaders,names_probed\n";
  for (const Sample& s : this->Samples)
  {
    csv << s.Frame << "," << s.Seconds << "," << s.CpuSeconds << "," << s.RssMiB << ","
        << s.HeapMiB;
    for (int n : s.Objects)
    {
      csv << "," << n;
    }
    csv << "," << s.ProbedNames << "\n";
  }
  if (!csv)
  {
    std::cerr << "dovr-soak: error: could not write " << this->Opts.Csv << "\n";
  }
}

int Soak::Report()
{
  const Sample& warm = this->Samples.front();
  const Sample& end = this->Samples.back();
  const int half = this->Opts.Warmup + (this->Opts.Frames - this->Opts.Warmup) / 2;
  double rssMax = 0.0, heapMax = 0.0, heapFirstHalf = 0.0;
  Counts maxAll = {}, maxFirstHalf = {};
  for (const Sample& s : this->Samples)
  {
    rssMax = std::max(rssMax, s.RssMiB);
    heapMax = std::max(heapMax, s.HeapMiB);
    for (int k = 0; k < NumberOfKinds; ++k)
    {
      maxAll[k] = std::max(maxAll[k], s.Objects[k]);
    }
    if (s.Frame <= half)
    {
      heapFirstHalf = std::max(heapFirstHalf, s.HeapMiB);
      for (int k = 0; k < NumberOfKinds; ++k)
      {
        maxFirstHalf[k] = std::max(maxFirstHalf[k], s.Objects[k]);
      }
    }
  }

  std::vector<GLErrorRecord> errors = this->Mapper->Errors;
  errors.insert(errors.end(), this->FrameErrors.begin(), this->FrameErrors.end());
  std::stable_sort(errors.begin(), errors.end(),
    [](const GLErrorRecord& a, const GLErrorRecord& b) { return a.Frame < b.Frame; });
  int inMapper = 0;
  for (const GLErrorRecord& e : this->Mapper->Errors)
  {
    inMapper += std::string(e.Where) == "in the mapper's Render";
  }

  std::vector<double> ms = this->FrameMilliseconds;
  std::sort(ms.begin(), ms.end());
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();

  std::vector<std::string> failures;
  std::cout << std::fixed << std::setprecision(1) << "\ndovr-soak summary (seed " << this->Opts.Seed
            << ", volume " << this->Opts.Size << "^3 float, windows 1-160 px)\n"
            << "frames            " << this->Opts.Frames << " (warm-up " << this->Opts.Warmup
            << ", samples every " << this->Opts.Every << ")\n"
            << "events            " << this->NewInputs << " new inputs, " << this->Modifies
            << " input Modified(), " << this->Releases << " ReleaseGraphicsResources, "
            << this->Replacements << " mappers deleted and replaced\n"
            << "GL errors         " << errors.size() << " (in the mapper's Render " << inMapper
            << ", elsewhere " << errors.size() - inMapper << ")\n";
  for (size_t i = 0; i < errors.size() && i < 10; ++i)
  {
    std::cout << "  frame " << errors[i].Frame << ": " << GLErrorName(errors[i].Code) << " (0x"
              << std::hex << errors[i].Code << std::dec << ") " << errors[i].Where << "\n";
  }
  for (const std::string& line : this->ErrorFrameEvents)
  {
    std::cout << "  " << line << "\n";
  }
  if (!errors.empty())
  {
    failures.push_back(std::to_string(errors.size()) + " OpenGL errors, the first in frame " +
      std::to_string(errors.front().Frame));
  }
  std::cout << "VTK messages      " << this->Output->Errors << " errors, " << this->Output->Warnings
            << " warnings\n";
  if (this->Output->Errors > 0)
  {
    failures.push_back(std::to_string(this->Output->Errors) + " VTK error messages");
  }

  const double heapGrowth = end.HeapMiB - warm.HeapMiB;
  const double heapLate = end.HeapMiB - heapFirstHalf;
  const double heapLateLimit = 0.5 * this->Opts.HeapLimit;
  std::cout << "heap in use MiB   warm-up " << warm.HeapMiB << "  max " << heapMax << "  end "
            << end.HeapMiB << "  (growth " << heapGrowth << ", limit " << this->Opts.HeapLimit
            << "; end - first-half max " << heapLate << ", limit " << heapLateLimit << ")\n";
  if (warm.HeapMiB < 0.0)
  {
    std::cout << "  (no mallinfo2 on this C library: the heap is not checked)\n";
  }
  else if (heapGrowth > this->Opts.HeapLimit)
  {
    failures.push_back(
      "the heap in use grew by " + std::to_string(heapGrowth) + " MiB after the warm-up");
  }
  else if (heapLate > heapLateLimit)
  {
    failures.push_back("the heap in use at the end is " + std::to_string(heapLate) +
      " MiB above the first half's maximum");
  }
  const double rssGrowth = end.RssMiB - warm.RssMiB;
  std::cout << "RSS MiB           warm-up " << warm.RssMiB << "  max " << rssMax << "  end "
            << end.RssMiB << "  (growth " << rssGrowth << ", limit " << this->Opts.RssLimit
            << ")\n";
  if (rssGrowth > this->Opts.RssLimit)
  {
    failures.push_back("VmRSS grew by " + std::to_string(rssGrowth) + " MiB after the warm-up");
  }

  std::cout << "GPU objects       warm-up  max(1st half)  max  end  limit\n";
  for (int k = 0; k < NumberOfKinds; ++k)
  {
    const int limit = maxFirstHalf[k] + this->Opts.ObjectSlack;
    std::cout << "  " << std::left << std::setw(15) << KindNames[k] << std::right << std::setw(8)
              << warm.Objects[k] << std::setw(15) << maxFirstHalf[k] << std::setw(5) << maxAll[k]
              << std::setw(5) << end.Objects[k] << std::setw(7) << limit << "\n";
    if (end.Objects[k] > limit)
    {
      failures.push_back(std::string(KindNames[k]) + ": " + std::to_string(end.Objects[k]) +
        " live at the end, above " + std::to_string(maxFirstHalf[k]) + " (first half) + " +
        std::to_string(this->Opts.ObjectSlack));
    }
  }
  std::cout << "  names probed: 1.." << this->ProbedNames << " (largest live name "
            << this->HighestName << ")\n";
  if (this->HighestName > this->Opts.Names * 9 / 10 && this->HighestName >= this->NextName)
  {
    std::cout << "  (a live name is near the top of the probed range: counts may be low; raise "
                 "--names)\n";
  }
  const double cpuSeconds = static_cast<double>(std::clock() - this->StartCpu) / CLOCKS_PER_SEC;
  std::cout << "time              " << seconds << " s wall, " << cpuSeconds
            << " s CPU (all threads); ms/frame median " << ms[ms.size() / 2] << ", max "
            << ms.back() << "\n";
  if (!this->Opts.Csv.empty())
  {
    this->WriteCsv();
    std::cout << "samples           " << this->Opts.Csv << "\n";
  }
  if (failures.empty())
  {
    std::cout << "result            PASS\n";
    return EXIT_SUCCESS;
  }
  for (const std::string& f : failures)
  {
    std::cout << "FAIL: " << f << "\n";
  }
  std::cout << "result            FAIL (reproduce: dovr-soak --seed " << this->Opts.Seed
            << " --frames " << this->Opts.Frames << " --size " << this->Opts.Size << " --warmup "
            << this->Opts.Warmup << " --trace)\n";
  return EXIT_FAILURE;
}

int Soak::Run()
{
  this->SetUp();
  this->Start = std::chrono::steady_clock::now();
  this->StartCpu = std::clock();
  // Progress on stderr (dovrProgress.h); it steps aside for the lines on stdout.
  dovr::Progress progress("dovr-soak:", this->Opts.Frames, "frame");
  for (int frame = 0; frame < this->Opts.Frames; ++frame)
  {
    CurrentFrame = frame;
    this->Events.str("");
    this->Mutate(frame);

    const size_t before = this->Mapper->Errors.size();
    const auto t0 = std::chrono::steady_clock::now();
    this->Window->Render();
    this->FrameMilliseconds.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());

    this->Window->MakeCurrent();
    for (unsigned int code : DrainGLErrors())
    {
      this->FrameErrors.push_back({ frame, code, "after the mapper, by the end of the frame" });
    }
    const bool newErrors = this->Mapper->Errors.size() > before ||
      (!this->FrameErrors.empty() && this->FrameErrors.back().Frame == frame);
    if (newErrors && this->ErrorFrameEvents.size() < 10)
    {
      this->ErrorFrameEvents.push_back(
        "frame " + std::to_string(frame) + " changed: " + this->Events.str());
    }
    if (this->Opts.Trace)
    {
      progress.Clear();
      std::cout << "frame " << frame << " (" << this->FrameMilliseconds.back()
                << " ms): " << this->Events.str() << "\n";
    }
    if (frame + 1 == this->Opts.Warmup || frame + 1 == this->Opts.Frames ||
      (frame + 1 > this->Opts.Warmup && (frame + 1 - this->Opts.Warmup) % this->Opts.Every == 0))
    {
      progress.Clear();
      this->TakeSample(frame + 1);
    }
    progress.Advance();
  }
  progress.Finish();
  CurrentFrame = -1;
  const int status = this->Report();
  vtkOutputWindow::SetInstance(nullptr);
  return status;
}
}

int main(int argc, char* argv[])
{
  Options options;
  const int parsed = ParseOptions(argc, argv, options);
  if (parsed != 0)
  {
    return parsed == 1 ? EXIT_SUCCESS : 2;
  }
  Soak soak(options);
  return soak.Run();
}
