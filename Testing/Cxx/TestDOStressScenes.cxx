// Odd geometry, cameras, windows and clipping planes. Each case asserts a
// property, and no case may leave an OpenGL error:
// - scale and translation invariance: spacing 1e-6 or 1e6 (the opacity unit
//   distance scaled alike) and an origin 1e6 away render the unit-cube picture;
// - a mirrored volume (flipping user matrix, or negative spacing) renders the
//   mirrored picture; 2x2x2 and extreme aspect ratios render; volumes with a
//   single point along an axis are refused with one clear error;
// - a camera far away (1e6) with a narrow view matches parallel projection; a
//   camera on a face and a near plane through the volume render; the near
//   plane cuts like a clipping plane at the same place;
// - a 4096x4096 window renders the same centre as a small one; one mapper
//   drawn in two render windows gives the same picture in both;
// - clipping planes that keep everything, nothing, or coincide with a face.
#include "dovrTestScene.h"

#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

namespace
{
int failures = 0;

void Check(const char* what, bool ok, const std::string& detail)
{
  dovrTest::Check(failures, what, ok, detail);
}

bool Sane(const std::vector<float>& f)
{
  for (float v : f)
  {
    if (!std::isfinite(v) || v < -1e-6f || v > 1.0f + 1e-5f)
    {
      return false;
    }
  }
  return true;
}

// A ball with a bright blob toward +x, so mirroring shows.
vtkSmartPointer<vtkImageData> Asymmetric()
{
  auto image = dovrTest::MakeBall(24);
  float* v = static_cast<float*>(image->GetScalarPointer());
  for (int k = 10; k < 14; ++k)
  {
    for (int j = 10; j < 14; ++j)
    {
      for (int i = 17; i < 21; ++i)
      {
        v[(k * 24 + j) * 24 + i] = 1.0f;
      }
    }
  }
  image->Modified();
  return image;
}

// Renders `image` seen from +y, with `setUp` applied before the camera reset.
template<typename SetUp>
std::vector<float> Picture(vtkImageData* image, SetUp setUp, int* errors = nullptr)
{
  dovrTest::Scene scene(image, 48, 48);
  dovrTest::ApplyWhite(scene.Property, 1.0, 0.4);
  scene.Mapper->UseJitteringOff();
  setUp(scene);
  std::vector<float> f = scene.RenderFloat();
  const int gl = dovrTest::CountGLErrors(scene.Window);
  if (errors)
  {
    *errors = gl;
  }
  else if (gl)
  {
    Check("OpenGL errors", false, std::to_string(gl));
  }
  return f;
}

std::vector<float> MirrorX(const std::vector<float>& f, int width)
{
  std::vector<float> m(f.size());
  const int height = static_cast<int>(f.size() / (4 * width));
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      for (int c = 0; c < 4; ++c)
      {
        m[4 * (y * width + x) + c] = f[4 * (y * width + (width - 1 - x)) + c];
      }
    }
  }
  return m;
}

std::string Diff(double d)
{
  return "largest difference " + std::to_string(d);
}
}

int TestDOStressScenes(int, char*[])
{
  auto front = [](dovrTest::Scene& s) { s.FrontView(1.0); };
  auto base = Asymmetric();
  const std::vector<float> reference = Picture(base, front);
  Check("unit cube renders", Sane(reference) && dovrTest::Mean(reference) > 0.01,
    "mean " + std::to_string(dovrTest::Mean(reference)));

  // Scale and translation invariance.
  for (double scale : { 1e-6, 1e6 })
  {
    auto scaled = Asymmetric();
    scaled->SetSpacing(scale / 23, scale / 23, scale / 23);
    scaled->SetOrigin(-0.5 * scale, -0.5 * scale, -0.5 * scale);
    const std::vector<float> f = Picture(scaled,
      [&](dovrTest::Scene& s)
      {
        s.Property->SetScalarOpacityUnitDistance(0.05 * scale);
        s.FrontView(1.0);
      });
    Check(scale < 1 ? "spacing 1e-6" : "spacing 1e6",
      Sane(f) && dovrTest::MaxDifference(f, reference) < 1e-3,
      Diff(dovrTest::MaxDifference(f, reference)));
  }
  {
    auto moved = Asymmetric();
    moved->SetOrigin(1e6 - 0.5, 1e6 - 0.5, 1e6 - 0.5);
    const std::vector<float> f = Picture(moved, front);
    Check("origin 1e6 away", Sane(f) && dovrTest::MaxDifference(f, reference) < 1e-3,
      Diff(dovrTest::MaxDifference(f, reference)));
  }

  // Mirrors, without occlusion: the disk's taps are not mirror-symmetric.
  auto plain = [](dovrTest::Scene& s)
  {
    s.Mapper->DirectionalOcclusionOff();
    s.FrontView(1.0);
  };
  const std::vector<float> mirrored = MirrorX(Picture(base, plain), 48);
  {
    const std::vector<float> f = Picture(base,
      [&](dovrTest::Scene& s)
      {
        s.Volume->SetScale(-1.0, 1.0, 1.0);
        plain(s);
      });
    Check("flipping user matrix", Sane(f) && dovrTest::MaxDifference(f, mirrored) < 1e-3,
      Diff(dovrTest::MaxDifference(f, mirrored)) + " from the mirrored picture, " +
        Diff(dovrTest::MaxDifference(f, reference)) + " from the unmirrored one");
  }
  {
    auto negative = Asymmetric();
    negative->SetSpacing(-1.0 / 23, 1.0 / 23, 1.0 / 23);
    negative->SetOrigin(0.5, -0.5, -0.5);
    const std::vector<float> f = Picture(negative, plain);
    Check("negative spacing", Sane(f) && dovrTest::MaxDifference(f, mirrored) < 1e-3,
      Diff(dovrTest::MaxDifference(f, mirrored)) + " from the mirrored picture");
  }

  // Small and thin volumes.
  {
    vtkNew<vtkImageData> tiny;
    tiny->SetDimensions(2, 2, 2);
    tiny->AllocateScalars(VTK_FLOAT, 1);
    float* v = static_cast<float*>(tiny->GetScalarPointer());
    for (int i = 0; i < 8; ++i)
    {
      v[i] = 0.125f * i;
    }
    const std::vector<float> f = Picture(tiny, front);
    Check("2x2x2 volume", Sane(f) && dovrTest::Mean(f) > 0.01,
      "mean " + std::to_string(dovrTest::Mean(f)));
  }
  {
    // 64 x 4 x 4 voxels seen from the side; a ball stretched 200 times along
    // z (3000 slices) seen along its length.
    vtkNew<vtkImageData> thin;
    thin->SetDimensions(64, 4, 4);
    thin->AllocateScalars(VTK_FLOAT, 1);
    float* v = static_cast<float*>(thin->GetScalarPointer());
    for (int i = 0; i < 64 * 16; ++i)
    {
      v[i] = (i % 64) / 63.0f;
    }
    const std::vector<float> f = Picture(thin,
      [](dovrTest::Scene& s)
      {
        s.Property->SetScalarOpacityUnitDistance(1.0);
        s.FrontView(1.0);
      });
    Check("64x4x4 volume", Sane(f) && dovrTest::Mean(f) > 1e-3,
      "mean " + std::to_string(dovrTest::Mean(f)));
    auto tall = dovrTest::MakeBall(16);
    tall->SetSpacing(1.0, 1.0, 200.0);
    int slices = 0;
    const std::vector<float> g = Picture(tall,
      [&](dovrTest::Scene& s)
      {
        s.Property->SetScalarOpacityUnitDistance(100.0);
        vtkCamera* camera = s.Renderer->GetActiveCamera();
        camera->ParallelProjectionOn();
        camera->SetPosition(0.0, 0.0, 1.0);
        camera->SetViewUp(0.0, 1.0, 0.0);
        s.Renderer->ResetCamera();
        camera->SetParallelScale(8.0); // the 15 x 15 cross-section
        s.Window->Render();
        slices = s.Mapper->GetLastRenderStatistics().NumberOfSlices;
      });
    Check("spacing aspect 1:200 along its length", Sane(g) && dovrTest::Mean(g) > 1e-3,
      "mean " + std::to_string(dovrTest::Mean(g)) + ", " + std::to_string(slices) + " slices");
  }
  for (const std::array<int, 3>& dims : { std::array<int, 3>{ { 1, 1, 1 } },
         std::array<int, 3>{ { 1, 8, 8 } }, std::array<int, 3>{ { 8, 1, 1 } } })
  {
    vtkNew<vtkImageData> flat;
    flat->SetDimensions(dims.data());
    flat->AllocateScalars(VTK_FLOAT, 1);
    flat->GetPointData()->GetScalars()->Fill(1.0);
    dovrTest::Scene scene(flat, 32, 32);
    dovrTest::ApplyWhite(scene.Property);
    dovrTest::ErrorCatcher catcher(scene.Mapper);
    scene.Renderer->ResetCamera();
    scene.Window->Render();
    const std::string name = std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
      std::to_string(dims[2]) + " volume";
    Check(name.c_str(),
      catcher.Count == 1 && catcher.Last.find("at least 2 points") != std::string::npos &&
        scene.Mapper->GetLastRenderStatistics().NumberOfSlices == 0 &&
        dovrTest::CountGLErrors(scene.Window) == 0,
      "refused: " + catcher.Last.substr(catcher.Last.find(')') + 2));
  }

  // Cameras.
  const std::vector<float> parallel = Picture(base,
    [](dovrTest::Scene& s)
    {
      s.FrontView(1.0);
      s.Renderer->GetActiveCamera()->ParallelProjectionOn();
      s.Renderer->GetActiveCamera()->SetParallelScale(0.6);
      s.Renderer->ResetCameraClippingRange();
    });
  {
    const std::vector<float> f = Picture(base,
      [](dovrTest::Scene& s)
      {
        vtkCamera* camera = s.Renderer->GetActiveCamera();
        camera->SetFocalPoint(0.0, 0.0, 0.0);
        camera->SetPosition(0.0, 1e6, 0.0);
        camera->SetViewUp(0.0, 0.0, 1.0);
        camera->SetViewAngle(2.0 * vtkMath::DegreesFromRadians(std::atan(0.6 / 1e6)));
        s.Renderer->ResetCameraClippingRange();
      });
    Check("camera 1e6 away", Sane(f) && dovrTest::MaxDifference(f, parallel) < 1e-2,
      Diff(dovrTest::MaxDifference(f, parallel)) + " from parallel projection");
  }
  {
    const std::vector<float> f = Picture(base,
      [](dovrTest::Scene& s)
      {
        vtkCamera* camera = s.Renderer->GetActiveCamera();
        camera->SetFocalPoint(0.0, 0.0, 0.0);
        camera->SetPosition(0.0, 0.5, 0.0); // on the face y = 0.5
        camera->SetViewUp(0.0, 0.0, 1.0);
        s.Renderer->ResetCameraClippingRange();
      });
    Check("camera on a face", Sane(f) && dovrTest::Mean(f) > 0.01,
      "mean " + std::to_string(dovrTest::Mean(f)));
  }
  {
    auto halfView = [](dovrTest::Scene& s, double nearPlane)
    {
      vtkCamera* camera = s.Renderer->GetActiveCamera();
      camera->ParallelProjectionOn();
      camera->SetParallelScale(0.6);
      camera->SetFocalPoint(0.0, 0.0, 0.0);
      camera->SetPosition(0.0, 10.0, 0.0);
      camera->SetViewUp(0.0, 0.0, 1.0);
      camera->SetClippingRange(nearPlane, 20.0);
    };
    // Fine slices: both cuts are then sampled alike to well under 1e-3.
    const std::vector<float> cut = Picture(base,
      [&](dovrTest::Scene& s)
      {
        halfView(s, 10.0);
        s.Mapper->SetSampleDistance(0.1 / 23);
      });
    const std::vector<float> clipped = Picture(base,
      [&](dovrTest::Scene& s)
      {
        halfView(s, 5.0);
        s.Mapper->SetSampleDistance(0.1 / 23);
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(0.0, 0.0, 0.0);
        plane->SetNormal(0.0, -1.0, 0.0);
        s.Mapper->AddClippingPlane(plane);
      });
    Check("near plane through the volume",
      Sane(cut) && dovrTest::Mean(cut) > 0.005 && dovrTest::Mean(cut) < dovrTest::Mean(parallel) &&
        dovrTest::MaxDifference(cut, clipped) < 1e-3,
      "mean " + std::to_string(dovrTest::Mean(cut)) + " (whole " +
        std::to_string(dovrTest::Mean(parallel)) + "), " +
        Diff(dovrTest::MaxDifference(cut, clipped)) + " from a clipping plane there");
  }

  // Windows: 4096x4096, and one mapper in two windows.
  {
    vtkNew<vtkRenderWindow> big;
    big->OffScreenRenderingOn();
    big->SetMultiSamples(0);
    big->SetSize(4096, 4096);
    vtkNew<vtkRenderer> renderer;
    big->AddRenderer(renderer);
    vtkNew<vtkVolume> volume;
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkDirectionalOcclusionVolumeMapper> mapper;
    dovrTest::ApplyWhite(property, 1.0, 0.4);
    mapper->SetInputData(base);
    mapper->UseJitteringOff();
    mapper->CaptureFloatImageOn();
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.0, 1.0, 0.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    big->Render();
    vtkDataArray* a = mapper->GetFloatImage()->GetPointData()->GetScalars();
    const int errors = dovrTest::CountGLErrors(big);
    const double centre =
      a && a->GetNumberOfTuples() == 4096 * 4096 ? a->GetComponent(2048 * 4096 + 2048, 3) : -1.0;
    // The small picture's centre: pixel (24, 24) of 48x48 sits on the same ray.
    const double small = reference[4 * (24 * 48 + 24) + 3];
    Check("4096x4096 window", errors == 0 && std::abs(centre - small) < 2e-2,
      "centre alpha " + std::to_string(centre) + " against " + std::to_string(small) + " at 48x48");
    mapper->ReleaseGraphicsResources(big);
  }
  {
    dovrTest::Scene scene(base, 48, 48);
    dovrTest::ApplyWhite(scene.Property, 1.0, 0.4);
    scene.Mapper->UseJitteringOff();
    scene.FrontView(1.0);
    vtkNew<vtkRenderWindow> second;
    second->OffScreenRenderingOn();
    second->SetMultiSamples(0);
    second->SetSize(48, 48);
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.1, 0.1, 0.15);
    second->AddRenderer(renderer);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(scene.Mapper);
    volume->SetProperty(scene.Property);
    renderer->AddVolume(volume);
    renderer->SetActiveCamera(scene.Renderer->GetActiveCamera());
    auto grab = [&](vtkRenderWindow* w)
    {
      scene.Mapper->CaptureFloatImageOn();
      w->Render();
      vtkDataArray* a = scene.Mapper->GetFloatImage()->GetPointData()->GetScalars();
      std::vector<float> f(static_cast<size_t>(a->GetNumberOfTuples()) * 4);
      for (size_t i = 0; i < f.size(); ++i)
      {
        f[i] = static_cast<float>(a->GetComponent(i / 4, i % 4));
      }
      return f;
    };
    const std::vector<float> a1 = grab(scene.Window);
    const std::vector<float> b1 = grab(second);
    const std::vector<float> a2 = grab(scene.Window);
    const std::vector<float> b2 = grab(second);
    const int errors = dovrTest::CountGLErrors(scene.Window) + dovrTest::CountGLErrors(second);
    const double d = std::max({ dovrTest::MaxDifference(a1, b1), dovrTest::MaxDifference(a1, a2),
      dovrTest::MaxDifference(b1, b2) });
    Check("one mapper, two windows", errors == 0 && dovrTest::Mean(a1) > 0.01 && d < 1e-6,
      Diff(d) + " between the windows' frames");
    scene.Mapper->ReleaseGraphicsResources(second);
    renderer->RemoveAllViewProps();
  }

  // Cone angles from 0 to 89 degrees (a disk far wider than the image), both
  // modes: finite, in range, and never brighter than no occlusion (V <= 1).
  {
    const std::vector<float> unoccluded = Picture(base, plain);
    for (int mode : { vtkDirectionalOcclusionVolumeMapper::DISK_BLUR,
           vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES })
    {
      for (double angle : { 0.0, 30.0, 60.0, 89.0 })
      {
        const std::vector<float> f = Picture(base,
          [&](dovrTest::Scene& s)
          {
            s.Mapper->SetOcclusionMode(mode);
            s.Mapper->SetConeAngle(angle);
            s.FrontView(1.0);
          });
        double brighter = 0.0;
        for (size_t i = 0; i < f.size(); ++i)
        {
          brighter = std::max(brighter, double(f[i] - unoccluded[i]));
        }
        const std::string name = std::string(mode ? "straight lines" : "disk blur") + ", cone " +
          std::to_string(int(angle)) + " degrees";
        Check(name.c_str(), Sane(f) && dovrTest::Mean(f) > 0.01 && brighter < 1e-5,
          "mean " + std::to_string(dovrTest::Mean(f)) + " (unoccluded " +
            std::to_string(dovrTest::Mean(unoccluded)) + "), brighter by at most " +
            std::to_string(brighter));
      }
    }
  }

  // Clipping planes.
  auto withPlane = [&](double z, double nz)
  {
    return Picture(base,
      [&](dovrTest::Scene& s)
      {
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(0.0, 0.0, z);
        plane->SetNormal(0.0, 0.0, nz);
        s.Mapper->AddClippingPlane(plane);
        s.FrontView(1.0);
      });
  };
  {
    const std::vector<float> all = withPlane(2.0, 1.0);
    Check("plane clipping everything", Sane(all) && dovrTest::Mean(all) == 0.0,
      "mean " + std::to_string(dovrTest::Mean(all)));
    const std::vector<float> none = withPlane(-5.0, 1.0);
    Check("plane clipping nothing", dovrTest::MaxDifference(none, reference) < 1e-6,
      Diff(dovrTest::MaxDifference(none, reference)));
    const std::vector<float> face = withPlane(-0.5, 1.0);
    Check("plane on a face", dovrTest::MaxDifference(face, reference) < 1e-3,
      Diff(dovrTest::MaxDifference(face, reference)));
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
