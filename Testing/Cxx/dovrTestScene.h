// Shared scene set-up for the mapper's tests: the CT head, a synthetic sphere
// volume, a render window of a given size and float read-back of its pixels.
#ifndef dovrTestScene_h
#define dovrTestScene_h

#include "dovrDataDirectory.h"
#include "dovrSyntheticVolumes.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTesting.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace dovrTest
{
/// Folder of the fetched data sets (scripts/fetch-data.sh).
inline std::string DataDirectory()
{
  return dovr::DataDirectory();
}

/// A MetaImage of the data folder, or nullptr with a message naming `what`.
inline vtkSmartPointer<vtkImageData> LoadMetaImage(const std::string& file, const char* what)
{
  const std::string path = DataDirectory() + "/" + file;
  vtkNew<vtkMetaImageReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    std::cerr << "ERROR: " << what << " not found at " << path << " (run scripts/fetch-data.sh)\n";
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

/// The CT head (256x256x108 short), or nullptr with a message.
inline vtkSmartPointer<vtkImageData> LoadCTHead()
{
  return LoadMetaImage("cranium_ct.mhd", "CT head");
}

/// Skin over bone, in Hounsfield units.
inline void ApplyCTSkin(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1024, 0.0, 0.0, 0.0);
  color->AddRGBPoint(-500, 0.85, 0.6, 0.48);
  color->AddRGBPoint(100, 0.9, 0.62, 0.52);
  color->AddRGBPoint(300, 0.95, 0.9, 0.78);
  color->AddRGBPoint(3000, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1024, 0.0);
  opacity->AddPoint(-650, 0.0);
  opacity->AddPoint(-450, 0.15);
  opacity->AddPoint(-250, 0.15);
  opacity->AddPoint(-100, 0.0);
  opacity->AddPoint(180, 0.0);
  opacity->AddPoint(400, 0.6);
  opacity->AddPoint(3000, 0.95);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
}

// Synthetic volumes (Accuracy/dovrSyntheticVolumes.h).
using dovr::MakeBall;
using dovr::MakePlateAndBackdrop;

/// White emission, opacity ramping with the value in [0, valueMax].
inline void ApplyWhite(vtkVolumeProperty* property, double valueMax = 1.0, double opacity = 0.2)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(valueMax, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0.0, 0.0);
  o->AddPoint(valueMax, opacity);
  property->SetColor(color);
  property->SetScalarOpacity(o);
  property->SetScalarOpacityUnitDistance(0.05);
  property->SetInterpolationTypeToLinear();
}

/**
 * One render window for the whole test process: opening an X connection per
 * window now and then fails under Xvfb (VTK then aborts), so scenes share one.
 */
inline vtkRenderWindow* SharedWindow()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetMultiSamples(0);
  }
  return window;
}

/// A window, renderer, volume and mapper wired together.
struct Scene
{
  vtkRenderWindow* Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkDirectionalOcclusionVolumeMapper> Mapper;

  Scene(vtkImageData* image, int width = 200, int height = 200)
    : Window(SharedWindow())
  {
    this->Window->SetSize(width, height);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0.1, 0.1, 0.15);
    this->Mapper->SetInputData(image);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
  }

  ~Scene()
  {
    this->Mapper->ReleaseGraphicsResources(this->Window);
    this->Window->RemoveRenderer(this->Renderer);
  }

  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Front view of the CT head (face toward +y, top of the head +z up).
  void FrontView(double zoom = 1.3)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(0.0, 1.0, 0.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    this->Renderer->ResetCamera();
    camera->Zoom(zoom);
    this->Renderer->ResetCameraClippingRange();
  }

  /**
   * Calls draw() with `other` drawing the scene in place of its mapper (a
   * volume of its own with the same property, in the same renderer), then
   * puts the scene's volume back; returns what draw() returns.
   */
  template<typename Draw>
  auto With(vtkVolumeMapper* other, Draw draw)
  {
    vtkNew<vtkVolume> volume;
    volume->SetMapper(other);
    volume->SetProperty(this->Property);
    this->Renderer->RemoveVolume(this->Volume);
    this->Renderer->AddVolume(volume);
    auto result = draw();
    this->Renderer->RemoveVolume(volume);
    this->Renderer->AddVolume(this->Volume);
    return result;
  }

  /// Renders and returns the window's RGB as floats in [0, 1], rows bottom up.
  std::vector<float> RenderRGB()
  {
    this->Window->Render();
    const int* size = this->Window->GetSize();
    vtkNew<vtkFloatArray> pixels;
    this->Window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
    std::vector<float> rgb;
    rgb.reserve(3 * static_cast<size_t>(size[0]) * size[1]);
    for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        rgb.push_back(pixels->GetValue(4 * i + c));
      }
    }
    return rgb;
  }

  /// Renders with the mapper's float capture on; returns premultiplied RGBA.
  std::vector<float> RenderFloat()
  {
    this->Mapper->CaptureFloatImageOn();
    this->Window->Render();
    vtkDataArray* a = this->Mapper->GetFloatImage()->GetPointData()->GetScalars();
    std::vector<float> out(static_cast<size_t>(a->GetNumberOfTuples()) * 4);
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        out[4 * i + c] = static_cast<float>(a->GetComponent(i, c));
      }
    }
    return out;
  }
};

/// Component 0 of each image (same structure), interleaved into one image of
/// that many components of type `vtkType`.
inline vtkSmartPointer<vtkImageData> Interleave(
  const std::vector<vtkImageData*>& parts, int vtkType)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(parts[0]);
  out->AllocateScalars(vtkType, static_cast<int>(parts.size()));
  vtkDataArray* target = out->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    for (size_t c = 0; c < parts.size(); ++c)
    {
      target->SetComponent(
        i, static_cast<int>(c), parts[c]->GetPointData()->GetScalars()->GetComponent(i, 0));
    }
  }
  return out;
}

inline double Mean(const std::vector<float>& v)
{
  double sum = 0.0;
  for (float x : v)
  {
    sum += x;
  }
  return v.empty() ? 0.0 : sum / v.size();
}

/// Counts the error events of one object and keeps the last message.
struct ErrorCatcher
{
  int Count = 0;
  std::string Last;
  vtkNew<vtkCallbackCommand> Callback;

  vtkObject* Watched;
  unsigned long Tag;

  explicit ErrorCatcher(vtkObject* watched)
    : Watched(watched)
  {
    this->Callback->SetCallback(&ErrorCatcher::OnError);
    this->Callback->SetClientData(this);
    this->Tag = watched->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }

  ~ErrorCatcher() { this->Watched->RemoveObserver(this->Tag); }

  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  static void OnError(vtkObject*, unsigned long, void* self, void* data)
  {
    auto* me = static_cast<ErrorCatcher*>(self);
    ++me->Count;
    me->Last = data ? static_cast<const char*>(data) : "";
  }
};

/// Number of pending OpenGL errors of the window's context (clears them).
inline int CountGLErrors(vtkRenderWindow* window)
{
  window->MakeCurrent();
  int count = 0;
  while (glGetError() != GL_NO_ERROR && count < 100)
  {
    ++count;
  }
  return count;
}

/// Live OpenGL objects of each kind among the names handed out so far.
struct LiveObjects
{
  int Textures = 0;
  int Framebuffers = 0;
  int Buffers = 0;
  int Programs = 0;
  int VertexArrays = 0;
  int Queries = 0;

  bool operator==(const LiveObjects& o) const
  {
    return this->Textures == o.Textures && this->Framebuffers == o.Framebuffers &&
      this->Buffers == o.Buffers && this->Programs == o.Programs &&
      this->VertexArrays == o.VertexArrays && this->Queries == o.Queries;
  }
  std::string Text() const
  {
    return std::to_string(this->Textures) + " textures, " + std::to_string(this->Framebuffers) +
      " framebuffers, " + std::to_string(this->Buffers) + " buffers, " +
      std::to_string(this->Programs) + " programs, " + std::to_string(this->VertexArrays) +
      " vertex arrays, " + std::to_string(this->Queries) + " queries";
  }
};

/// Counts them in the window's context (Mesa never reuses names, so a leak
/// shows as a growing count).
inline LiveObjects CountLiveObjects(vtkRenderWindow* window)
{
  window->MakeCurrent();
  GLuint next[4] = { 0, 0, 0, 0 };
  glGenTextures(1, &next[0]);
  glDeleteTextures(1, &next[0]);
  glGenFramebuffers(1, &next[1]);
  glDeleteFramebuffers(1, &next[1]);
  glGenBuffers(1, &next[2]);
  glDeleteBuffers(1, &next[2]);
  glGenVertexArrays(1, &next[3]);
  glDeleteVertexArrays(1, &next[3]);
  const GLuint nextProgram = glCreateProgram();
  glDeleteProgram(nextProgram);
  LiveObjects c;
  const GLuint most = std::max({ next[0], next[1], next[2], next[3], nextProgram }) + 64;
  for (GLuint n = 1; n < most; ++n)
  {
    c.Textures += glIsTexture(n) ? 1 : 0;
    c.Framebuffers += glIsFramebuffer(n) ? 1 : 0;
    c.Buffers += glIsBuffer(n) ? 1 : 0;
    c.Programs += glIsProgram(n) ? 1 : 0;
    c.VertexArrays += glIsVertexArray(n) ? 1 : 0;
    c.Queries += glIsQuery(n) ? 1 : 0;
  }
  return c;
}

/// Largest absolute difference of two pictures (1e9 if their sizes differ).
inline double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double worst = a.size() == b.size() ? 0.0 : 1e9;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    worst = std::max(worst, double(std::abs(a[i] - b[i])));
  }
  return worst;
}

/// Root mean square difference of two images of the same size (1e9 if not).
inline double RMSE(const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    sum += double(a[i] - b[i]) * double(a[i] - b[i]);
  }
  return a.size() == b.size() && !a.empty() ? std::sqrt(sum / a.size()) : 1e9;
}

/// `v` with four decimals, for the tests' report lines.
inline std::string Number(double v)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", v);
  return text;
}

/// Prints one line "ok" or "FAILED" with `what` and `detail`; a failure also
/// goes to stderr as "ERROR: ..." (ctest's fail pattern) and counts in `failures`.
inline void Check(int& failures, const char* what, bool ok, const std::string& detail)
{
  std::cout << (ok ? "ok    " : "FAILED") << " " << what << ": " << detail << "\n";
  if (!ok)
  {
    std::cerr << "ERROR: " << what << ": " << detail << "\n";
    ++failures;
  }
}

/// Prints "ERROR: message" (which ctest's fail regex catches) and returns 1.
inline int Fail(const std::string& message)
{
  std::cerr << "ERROR: " << message << "\n";
  return EXIT_FAILURE;
}

/**
 * Renders the scene from the front and compares the window with the test's
 * baseline (vtkRegressionTestImage's test, with argc and argv of the test);
 * a frame that drew no slice fails first.
 */
inline int CompareFrontViewWithBaseline(Scene& scene, int argc, char* argv[])
{
  scene.FrontView();
  scene.Window->Render();
  if (scene.Mapper->GetLastRenderStatistics().NumberOfSlices == 0)
  {
    return Fail("nothing was drawn");
  }
  const int result = vtkTesting::Test(argc, argv, scene.Window, 0.15);
  return result == vtkTesting::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
}

#endif
