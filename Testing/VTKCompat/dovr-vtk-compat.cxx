// VTK compatibility suite (docs/vtk-compat.md): the scenes of VTK 9.2.6's
// Rendering/Volume/Testing/Cxx/TestGPURayCast*.cxx that need no external data,
// rewritten here, each rendered in one window by vtkOpenGLGPUVolumeRayCastMapper
// and then by vtkDirectionalOcclusionVolumeMapper with DirectionalOcclusion off
// (same volume, property and camera; jittering and automatic sample distances
// off in both), compared in RGB, then rendered by ours with occlusion on.
//
// Usage: dovr-vtk-compat [table.md] [--images DIR] [--scene NAME]
// Prints one markdown table row per scene (and writes the table to table.md);
// with --images, writes DIR/<scene>-vtk.png, -ours.png and -occlusion.png;
// with --scene, renders only the scene of that name.
// Exit status 1 if our mapper reports an error in any scene, or if a scene of
// the "matching" list exceeds an RMSE of 0.02.
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataSetAttributes.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapToColors.h"
#include "vtkImageMapper3D.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUniformGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// What a scene sets up: the input, the property (shared by both mappers), the
/// mapper settings (applied to each mapper in turn), extra props and the camera.
struct Stage
{
  vtkRenderer* Renderer = nullptr;
  vtkVolume* Volume = nullptr;
  vtkSmartPointer<vtkImageData> Input;
  vtkSmartPointer<vtkVolumeProperty> Property = vtkSmartPointer<vtkVolumeProperty>::New();
  /// Mapper settings through the vtkVolumeMapper API (blend mode, clipping...).
  std::function<void(vtkVolumeMapper*)> Configure;
  /// World units; <= 0: the input's smallest spacing (our mapper's default).
  double SampleDistance = -1.0;
  /// Called once the volume is in the renderer with VTK's mapper (default:
  /// ResetCamera).
  std::function<void(vtkRenderer*)> Camera;
  /// A binary mask (SetMaskInput, SetMaskTypeToBinary on both mappers).
  vtkSmartPointer<vtkImageData> BinaryMask;
  /// A label-map mask (SetMaskInput, SetMaskTypeToLabelMap on both mappers).
  vtkSmartPointer<vtkImageData> LabelMap;
  /// vtkGPUVolumeRayCastMapper's shadow knobs (MapperShadows), set on both.
  float GlobalIlluminationReach = 0.0f;
  float VolumetricScatteringBlending = 0.0f;
  int Width = 150;
  int Height = 150;
  double Background[3] = { 0.1, 0.4, 0.2 };
  std::vector<vtkSmartPointer<vtkProp>> Props;
  /// Set: makes the picture to compare instead of a plain render of the
  /// window, with the volume's mapper as it is (vtkGPUVolumeRayCastMapper's
  /// or ours); it must leave the renderer and camera as it found them.
  std::function<std::vector<float>(vtkRenderWindow*, vtkRenderer*, vtkVolume*)> Picture;
};

struct SceneInfo
{
  const char* Name;
  void (*Setup)(Stage&);
  /// Set: a scene left out because our mapper lacks the API it needs.
  const char* Missing;
};

// ---------------------------------------------------------------------------
// Data sources, written for this suite after what VTK's tests build.

/// x^2 + y^2 + z^2 - 0.01 (vtkSphere of radius 0.1) on n^3 points over
/// [-1, 1]^3, rescaled to [0, 255] unsigned char (VTK's vtkSampleFunction +
/// vtkImageShiftScale pipeline of TestGPURayCastAdditive and siblings).
vtkSmartPointer<vtkImageData> SphereDistanceField(int n)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  const double h = 2.0 / (n - 1);
  image->SetOrigin(-1.0, -1.0, -1.0);
  image->SetSpacing(h, h, h);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  std::vector<double> f(static_cast<size_t>(n) * n * n);
  double lo = 1e300, hi = -1e300;
  size_t i = 0;
  for (int z = 0; z < n; ++z)
  {
    for (int y = 0; y < n; ++y)
    {
      for (int x = 0; x < n; ++x, ++i)
      {
        const double px = -1.0 + h * x, py = -1.0 + h * y, pz = -1.0 + h * z;
        f[i] = px * px + py * py + pz * pz - 0.01;
        lo = std::min(lo, f[i]);
        hi = std::max(hi, f[i]);
      }
    }
  }
  const double scale = hi > lo ? 255.0 / (hi - lo) : 1.0;
  for (i = 0; i < f.size(); ++i)
  {
    p[i] = static_cast<unsigned char>(std::clamp((f[i] - lo) * scale, 0.0, 255.0));
  }
  image->GetPointData()->GetScalars()->SetName("values");
  return image;
}

vtkSmartPointer<vtkImageData> Wavelet(int x0, int x1, int y0, int y1, int z0, int z1)
{
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(x0, x1, y0, y1, z0, z1);
  source->SetCenter(0.0, 0.0, 0.0);
  source->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(source->GetOutput());
  return image;
}

/// An n^3 volume of `components` components of type `type`, each voxel set by
/// value(x, y, z, c).
vtkSmartPointer<vtkImageData> Synthetic(
  int n, int type, int components, const std::function<double(int, int, int, int)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(type, components);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  vtkIdType id = 0;
  for (int z = 0; z < n; ++z)
  {
    for (int y = 0; y < n; ++y)
    {
      for (int x = 0; x < n; ++x, ++id)
      {
        for (int c = 0; c < components; ++c)
        {
          a->SetComponent(id, c, value(x, y, z, c));
        }
      }
    }
  }
  return image;
}

vtkSmartPointer<vtkColorTransferFunction> Colors(
  std::initializer_list<std::initializer_list<double>> points)
{
  auto f = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (const auto& p : points)
  {
    const double* v = p.begin();
    f->AddRGBPoint(v[0], v[1], v[2], v[3]);
  }
  return f;
}

vtkSmartPointer<vtkPiecewiseFunction> Ramp(
  std::initializer_list<std::initializer_list<double>> points)
{
  auto f = vtkSmartPointer<vtkPiecewiseFunction>::New();
  for (const auto& p : points)
  {
    f->AddPoint(p.begin()[0], p.begin()[1]);
  }
  return f;
}

// ---------------------------------------------------------------------------
// The sphere-field scenes (Additive, CompositeToMIP, MIPToComposite,
// PerspectiveParallel): blue-red-white colours; "composite" opacity a shell
// up to 80, "MIP" opacity a step at 200.

void SphereFieldColors(Stage& s, bool shade)
{
  s.Input = SphereDistanceField(127);
  s.Property->SetColor(
    Colors({ { 0.0, 0.0, 0.0, 1.0 }, { 40.0, 1.0, 0.0, 0.0 }, { 255.0, 1.0, 1.0, 1.0 } }));
  s.Property->SetInterpolationTypeToLinear();
  s.Property->SetShade(shade ? 1 : 0);
}

vtkSmartPointer<vtkPiecewiseFunction> ShellOpacity()
{
  return Ramp({ { 0.0, 0.0 }, { 80.0, 1.0 }, { 80.1, 0.0 }, { 255.0, 0.0 } });
}

vtkSmartPointer<vtkPiecewiseFunction> StepOpacity()
{
  return Ramp({ { 0.0, 0.0 }, { 200.0, 0.5 }, { 200.1, 1.0 }, { 255.0, 1.0 } });
}

void Additive(Stage& s)
{
  SphereFieldColors(s, false);
  s.Property->SetScalarOpacity(StepOpacity());
  s.SampleDistance = 0.2;
  s.Configure = [](vtkVolumeMapper* m) { m->SetBlendMode(vtkVolumeMapper::ADDITIVE_BLEND); };
}

void CompositeToMIP(Stage& s)
{
  // VTK renders composite first, then the MIP it compares: the MIP here.
  SphereFieldColors(s, true);
  s.Property->SetScalarOpacity(StepOpacity());
  s.Configure = [](vtkVolumeMapper* m)
  { m->SetBlendMode(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND); };
}

void MIPToComposite(Stage& s)
{
  SphereFieldColors(s, false);
  s.Property->SetScalarOpacity(ShellOpacity());
  s.Configure = [](vtkVolumeMapper* m) { m->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND); };
}

void PerspectiveParallel(Stage& s)
{
  SphereFieldColors(s, false);
  s.Property->SetScalarOpacity(ShellOpacity());
  s.Camera = [](vtkRenderer* r)
  {
    r->ResetCamera();
    r->GetActiveCamera()->ParallelProjectionOn();
  };
}

// BlendModes: a 100^3 box whose 10-voxel shell is 255, inside 0. VTK draws the
// four modes in four viewports of one window; here one scene per mode.
void BlendBox(Stage& s, int blend)
{
  s.Input = Synthetic(100, VTK_UNSIGNED_CHAR, 1,
    [](int x, int y, int z, int)
    {
      auto shell = [](int v) { return v < 10 || v > 89; };
      return shell(x) || shell(y) || shell(z) ? 255.0 : 0.0;
    });
  s.Property->SetColor(Colors({ { 0.0, 0.2, 0.3, 0.6 }, { 255.0, 0.2, 0.6, 0.3 } }));
  s.Property->SetScalarOpacity(Ramp({ { 0.0, 0.0 }, { 255.0, 0.8 } }));
  s.Background[0] = s.Background[1] = s.Background[2] = 0.3;
  s.Configure = [blend](vtkVolumeMapper* m) { m->SetBlendMode(blend); };
  s.Camera = [](vtkRenderer* r)
  {
    r->GetActiveCamera()->Yaw(20.0);
    r->ResetCamera();
  };
}

void BlendModesMaximum(Stage& s)
{
  BlendBox(s, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
}
void BlendModesMinimum(Stage& s)
{
  BlendBox(s, vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
}
void BlendModesAdditive(Stage& s)
{
  BlendBox(s, vtkVolumeMapper::ADDITIVE_BLEND);
}
void BlendModesAverage(Stage& s)
{
  BlendBox(s, vtkVolumeMapper::AVERAGE_INTENSITY_BLEND);
}

// The wavelet scenes: VTK's vtkRTAnalyticSource.
void WaveletColors(Stage& s, double firstRed)
{
  s.Property->SetColor(Colors({ { 37.3531, firstRed, 0.29, 1.0 }, { 157.091, 0.87, 0.87, 0.87 },
    { 276.829, 0.7, 0.015, 0.15 } }));
}

void MapperSampleDistance(Stage& s)
{
  s.Input = Wavelet(-127, 128, -127, 128, -127, 128);
  WaveletColors(s, 0.2);
  s.Property->SetScalarOpacity(Ramp({ { 37.3531, 0.0 }, { 276.829, 1.0 } }));
  s.SampleDistance = 20.0;
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
}

void Clipping(Stage& s)
{
  s.Input = Wavelet(-10, 10, -10, 10, -10, 10);
  double range[2];
  s.Input->GetScalarRange(range);
  s.Property->SetInterpolationTypeToLinear();
  s.Property->SetScalarOpacity(Ramp({ { range[0], 0.0 }, { range[1], 1.0 } }));
  s.Property->SetColor(Colors({ { range[0], 0.1, 0.5, 1.0 }, { range[1], 1.0, 0.5, 0.1 } }));
  const double* b = s.Input->GetBounds();
  auto planes = vtkSmartPointer<vtkPlaneCollection>::New();
  vtkNew<vtkPlane> first;
  first->SetOrigin(0.45 * (b[0] + b[1]), 0.0, 0.0);
  first->SetNormal(0.8, 0.0, 0.0);
  vtkNew<vtkPlane> second;
  second->SetOrigin(0.45 * (b[0] + b[1]), 0.35 * (b[2] + b[3]), 0.0);
  second->SetNormal(0.2, -0.2, 0.0);
  planes->AddItem(first);
  planes->AddItem(second);
  s.Configure = [planes](vtkVolumeMapper* m) { m->SetClippingPlanes(planes); };
  s.Width = s.Height = 200;
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
  s.Camera = [](vtkRenderer* r)
  {
    r->GetActiveCamera()->Azimuth(-40.0);
    r->ResetCamera();
  };
}

void VolumePlane(Stage& s)
{
  s.Input = Wavelet(-49, 50, -49, 50, 0, 1);
  s.Input->SetSpacing(1.0, 1.0, 10.0);
  WaveletColors(s, 0.8);
  s.Property->SetScalarOpacity(Ramp({ { 37.3531, 1.0 }, { 276.829, 1.0 } }));
  s.SampleDistance = 1.0;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-70.0, -70.0, 5.0);
  plane->SetPoint1(70.0, -70.0, 5.0);
  plane->SetPoint2(-70.0, 70.0, 5.0);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(planeMapper);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  s.Props.push_back(actor);
  s.Background[0] = 0.3;
  s.Background[1] = 0.35;
  s.Background[2] = 0.45;
}

// Multi-component scenes.
void TwoComponentsDependent(Stage& s)
{
  s.Input = Synthetic(25, VTK_FLOAT, 2,
    [](int x, int, int, int c)
    {
      const double band = std::floor(x / 5.0);
      return c == 0 ? band : band / 5.0;
    });
  s.SampleDistance = 0.9;
  s.Property->IndependentComponentsOff();
  s.Property->SetInterpolationTypeToLinear();
  s.Property->SetColor(Colors({ { 0.0, 1.0, 0.0, 0.0 }, { 1.0, 1.0, 1.0, 0.0 },
    { 2.0, 1.0, 1.0, 1.0 }, { 3.0, 0.0, 1.0, 1.0 }, { 4.0, 0.0, 0.0, 1.0 } }));
  s.Property->SetScalarOpacity(
    Ramp({ { 0.0, 0.1 }, { 0.2, 1.0 }, { 0.4, 0.1 }, { 0.6, 1.0 }, { 0.8, 0.1 } }));
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
}

void TwoIndependent(Stage& s, bool gradient)
{
  s.Input = Synthetic(35, VTK_DOUBLE, 2,
    [gradient](int x, int, int, int c)
    {
      const bool left = x < 35 / 2;
      if (gradient)
      {
        return left ? 0.0 : 1.0;
      }
      return (left ? c == 0 : c == 1) ? 1.0 : 0.0;
    });
  s.SampleDistance = 0.9;
  s.Property->IndependentComponentsOn();
  s.Property->SetColor(0, Colors({ { 0.0, 0.0, 0.0, 0.0 }, { 1.0, 1.0, 0.0, 0.0 } }));
  s.Property->SetColor(1, Colors({ { 0.0, 0.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0, 1.0 } }));
  const double top = gradient ? 1.0 : 0.5;
  s.Property->SetScalarOpacity(0, Ramp({ { 0.0, 0.0 }, { 1.0, top } }));
  s.Property->SetScalarOpacity(1, Ramp({ { 0.0, 0.0 }, { 1.0, top } }));
  if (gradient)
  {
    s.Property->SetGradientOpacity(0, Ramp({ { 0.0, 0.0 }, { 1.0, 1.0 } }));
    s.Property->SetGradientOpacity(1, Ramp({ { 0.0, 0.0 }, { 1.0, 1.0 } }));
  }
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
}

void TwoComponentsIndependent(Stage& s)
{
  TwoIndependent(s, false);
}
void TwoComponentsGradient(Stage& s)
{
  TwoIndependent(s, true);
}

void TwoComponentsDependentGradient(Stage& s)
{
  s.Input = Synthetic(30, VTK_DOUBLE, 2,
    [](int x, int y, int, int c)
    {
      const int quadrant = (x < 15 ? 0 : 2) + (y < 15 ? 0 : 1);
      static const double first[4] = { 0.0, 0.25, 0.5, 1.0 };
      return c == 0 ? first[quadrant] : 100.0 * first[quadrant];
    });
  s.SampleDistance = 0.5;
  s.Property->IndependentComponentsOff();
  s.Property->SetColor(
    0, Colors({ { 0.0, 0.0, 0.0, 1.0 }, { 0.5, 0.0, 1.0, 0.0 }, { 1.0, 1.0, 0.0, 0.0 } }));
  s.Property->SetColor(1, Colors({ { 0.0, 0.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0, 1.0 } }));
  s.Property->SetScalarOpacity(0, Ramp({ { 0.0, 0.1 }, { 100.0, 0.1 } }));
  s.Property->SetGradientOpacity(0, Ramp({ { 0.0, 0.2 }, { 30.0, 1.0 } }));
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
}

/// Three balls of radius 33 voxels on a 100^3 grid, one per component (0.33
/// inside, 0 outside), red, green and blue.
void ThreeBalls(Stage& s, const double opacity[3], bool additive)
{
  s.Input = Synthetic(100, VTK_DOUBLE, 3,
    [](int x, int y, int z, int c)
    {
      static const double centres[3][3] = { { 33, 50, 50 }, { 66, 50, 50 }, { 50, 33, 50 } };
      const double dx = x - centres[c][0], dy = y - centres[c][1], dz = z - centres[c][2];
      return dx * dx + dy * dy + dz * dz - 33.0 * 33.0 > 0.0 ? 0.0 : 0.33;
    });
  s.SampleDistance = 0.9;
  s.Property->IndependentComponentsOn();
  for (int c = 0; c < 3; ++c)
  {
    s.Property->SetColor(c,
      Colors({ { 0.0, 0.0, 0.0, 0.0 },
        { 1.0, c == 0 ? 1.0 : 0.0, c == 1 ? 1.0 : 0.0, c == 2 ? 1.0 : 0.0 } }));
    s.Property->SetScalarOpacity(c, Ramp({ { 0.0, 0.0 }, { 1.0, opacity[c] } }));
  }
  if (additive)
  {
    s.Configure = [](vtkVolumeMapper* m) { m->SetBlendMode(vtkVolumeMapper::ADDITIVE_BLEND); };
  }
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
}

void ThreeComponentsIndependent(Stage& s)
{
  const double opacity[3] = { 0.2, 0.2, 0.2 };
  ThreeBalls(s, opacity, false);
}

void ThreeComponentsAdditive(Stage& s)
{
  const double opacity[3] = { 0.005, 0.02, 0.01 };
  ThreeBalls(s, opacity, true);
}

/// Three balls as ThreeBalls, all green, shaded with different ambient,
/// diffuse and specular terms per component.
void IndependentComponentsLightParameters(Stage& s)
{
  const double opacity[3] = { 0.2, 0.2, 0.2 };
  ThreeBalls(s, opacity, false);
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
  const double terms[3][4] = { { 0.2, 0.9, 0.4, 10.0 }, { 0.5, 0.3, 0.1, 1.0 },
    { 0.7, 0.9, 0.4, 10.0 } };
  for (int c = 0; c < 3; ++c)
  {
    s.Property->SetColor(c, Colors({ { 0.0, 0.0, 0.0, 0.0 }, { 1.0, 0.0, 1.0, 0.0 } }));
    s.Property->SetAmbient(c, terms[c][0]);
    s.Property->SetDiffuse(c, terms[c][1]);
    s.Property->SetSpecular(c, terms[c][2]);
    s.Property->SetSpecularPower(c, terms[c][3]);
  }
  s.Property->ShadeOn();
  s.Camera = [](vtkRenderer* r)
  {
    r->ResetCamera();
    r->GetActiveCamera()->Zoom(1.5);
  };
}

/// One positional scene light (cone 60 degrees) in place of the headlight.
vtkLight* SceneLight(vtkRenderer* r, const double position[3], const double focal[3])
{
  r->SetTwoSidedLighting(false);
  r->RemoveAllLights();
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(position[0], position[1], position[2]);
  light->SetFocalPoint(focal[0], focal[1], focal[2]);
  light->SetPositional(true);
  light->SetConeAngle(60.0);
  light->SetIntensity(1.0);
  r->AddLight(light);
  return light;
}

void FixedCamera(vtkRenderer* r, const double position[3], const double focal[3], double scale)
{
  vtkCamera* camera = r->GetActiveCamera();
  camera->SetPosition(position[0], position[1], position[2]);
  camera->SetFocalPoint(focal[0], focal[1], focal[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetParallelScale(scale);
  r->ResetCameraClippingRange();
}

/// A 200^3 float volume over [0, 1)^3: 0 inside a ball of radius sqrt(0.2) * 200
/// voxels, 1 outside; opacity 1 at 0, so an opaque shaded ball. VTK's test sets
/// ComputeNormalFromOpacity, which our mapper has not: both render without it.
void ComputeNormalFromOpacity(Stage& s)
{
  const int n = 200;
  s.Input = Synthetic(n, VTK_FLOAT, 1,
    [](int x, int y, int z, int)
    {
      const int dx = x - n / 2, dy = y - n / 2, dz = z - n / 2;
      return dx * dx + dy * dy + dz * dz > 0.2 * n * n ? 1.0 : 0.0;
    });
  s.Input->SetSpacing(0.005, 0.005, 0.005);
  s.SampleDistance = 0.005;
  s.Property->SetScalarOpacity(Ramp({ { 0.0, 1.0 }, { 1.0, 0.0 } }));
  s.Property->SetColor(Colors({ { 0.0, 0.196, 0.659, 0.337 }, { 1.0, 0.196, 0.659, 0.337 } }));
  s.Property->SetDiffuse(1.0);
  s.Property->SetSpecular(1.0);
  s.Property->ShadeOn();
  s.Property->SetScalarOpacityUnitDistance(0.005);
  s.Width = s.Height = 200;
  s.Background[0] = s.Background[1] = s.Background[2] = 0.4;
  s.Configure = [](vtkVolumeMapper* m) { m->ComputeNormalFromOpacityOn(); };
  const double lightAt[3] = { 2.0, 2.0, 2.0 }, origin[3] = { 0.0, 0.0, 0.0 };
  SceneLight(s.Renderer, lightAt, origin);
  s.Camera = [](vtkRenderer* r)
  {
    const double position[3] = { 0.0, 0.0, 3.0 }, focal[3] = { 0.5, 0.5, 0.5 };
    FixedCamera(r, position, focal, 214.0);
  };
}

/// Two boxes (value 1, a thin wall; value 2, a block) in a 200^3 float grid
/// over [0, 1)^3, shaded, nearest interpolation, under a positional light,
/// with VTK's GlobalIlluminationReach 0.82 and VolumetricScatteringBlending 2
/// (shadows in VTK's; our mapper takes both and ignores them). VTK's test
/// jitters; here neither mapper does.
void MapperShadows(Stage& s)
{
  const int n = 200;
  const double h = 0.005;
  s.Input = Synthetic(n, VTK_FLOAT, 1,
    [h](int x, int y, int z, int)
    {
      const double p[3] = { x * h, y * h, z * h };
      auto inside = [&p](double x0, double y0, double z0, double x1, double y1, double z1)
      { return p[0] >= x0 && p[0] <= x1 && p[1] >= y0 && p[1] <= y1 && p[2] >= z0 && p[2] <= z1; };
      if (inside(0.6, 0.35, 0.35, 0.9, 0.65, 0.65))
      {
        return 2.0;
      }
      return inside(0.05, 0.05, 0.05, 0.1, 0.95, 0.95) ? 1.0 : 0.0;
    });
  s.Input->SetSpacing(h, h, h);
  s.SampleDistance = 0.5 * h;
  s.GlobalIlluminationReach = 0.82f;
  s.VolumetricScatteringBlending = 2.0f;
  s.Property->SetDiffuse(1.0);
  s.Property->SetSpecular(1.0);
  s.Property->SetAmbient(1.0);
  s.Property->SetSpecularPower(100.0);
  s.Property->ShadeOn();
  s.Property->SetInterpolationTypeToNearest();
  s.Property->SetScalarOpacity(Ramp({ { 0.0, 0.0 }, { 2.0, 0.8 } }));
  s.Property->SetScalarOpacityUnitDistance(0.1 * h);
  s.Property->SetColor(Colors({ { 0.0, 1.0, 1.0, 1.0 }, { 1.0, 1.0, 1.0, 1.0 },
    { 1.8, 1.0, 0.0, 0.0 }, { 2.0, 1.0, 0.0, 0.0 } }));
  s.Width = s.Height = 200;
  s.Background[0] = s.Background[1] = s.Background[2] = 0.2;
  const double lightAt[3] = { 1.3, 0.5, 1.0 }, lightTo[3] = { 0.0, 0.5, 0.2 };
  SceneLight(s.Renderer, lightAt, lightTo)->SetAmbientColor(0.3, 0.2, 0.1);
  s.Camera = [](vtkRenderer* r)
  {
    const double position[3] = { 1.85, -1.27, 0.97 }, focal[3] = { 0.498, 0.498, 0.498 };
    FixedCamera(r, position, focal, 1.2);
  };
}

/// The 256^3 wavelet, made once and shared (each scene takes a shallow copy).
vtkImageData* BigWavelet()
{
  static vtkSmartPointer<vtkImageData> wavelet;
  if (!wavelet)
  {
    wavelet = Wavelet(-127, 128, -127, 128, -127, 128);
  }
  return wavelet;
}

/// VTK's benchmark renders 120 frames while turning and compares the last one,
/// a front view at VTK's default sample distance; here only that view.
void MapperBenchmark(Stage& s)
{
  s.Input = vtkSmartPointer<vtkImageData>::New();
  s.Input->ShallowCopy(BigWavelet());
  WaveletColors(s, 0.2);
  s.Property->SetScalarOpacity(Ramp({ { 37.3531, 0.0 }, { 276.829, 1.0 } }));
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
  s.Camera = [](vtkRenderer* r)
  {
    vtkCamera* camera = r->GetActiveCamera();
    camera->SetPosition(0.0, 0.0, 1.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    r->ResetCamera();
  };
}

/// The ghost flags of VTK's ghost-array tests on a volume of point dimensions
/// d: hidden, duplicate or refined cells in a block of the middle third in x
/// and half in y; hidden or duplicate points at x >= 3/4 in the lower half of z.
void MarkGhosts(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  image->AllocatePointGhostArray();
  image->AllocateCellGhostArray();
  vtkUnsignedCharArray* points = image->GetPointGhostArray();
  vtkUnsignedCharArray* cells = image->GetCellGhostArray();
  const int c[3] = { d[0] - 1, d[1] - 1, d[2] - 1 };
  for (int k = 0; k < c[2]; ++k)
  {
    for (int j = c[1] / 4; j < 3 * c[1] / 4; ++j)
    {
      for (int i = c[0] / 3; i < 2 * c[0] / 3; ++i)
      {
        unsigned char flag = vtkDataSetAttributes::HIDDENCELL;
        if (i > c[0] / 2 && k < c[2] / 2)
        {
          flag = vtkDataSetAttributes::DUPLICATECELL;
        }
        else if (k > c[2] / 2)
        {
          flag = vtkDataSetAttributes::REFINEDCELL;
        }
        cells->SetValue((static_cast<vtkIdType>(k) * c[1] + j) * c[0] + i, flag);
      }
      if (k < c[2] / 2)
      {
        for (int i = 3 * d[0] / 4; i < d[0]; ++i)
        {
          const unsigned char flag =
            j > c[1] / 2 ? vtkDataSetAttributes::DUPLICATEPOINT : vtkDataSetAttributes::HIDDENPOINT;
          points->SetValue((static_cast<vtkIdType>(k) * d[1] + j) * d[0] + i, flag);
        }
      }
    }
  }
}

void GhostWaveletProperty(Stage& s, double opacity)
{
  WaveletColors(s, 0.2);
  s.Property->SetScalarOpacity(Ramp({ { 37.3531, 0.0 }, { 276.829, opacity } }));
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
}

void LookFromOrigin(Stage& s, double fx, double fy)
{
  s.Camera = [fx, fy](vtkRenderer* r)
  {
    vtkCamera* camera = r->GetActiveCamera();
    camera->SetPosition(0.0, 0.0, 0.0);
    camera->SetFocalPoint(fx, fy, 1.0);
    r->ResetCamera();
  };
}

void VolumeGhostArrays(Stage& s)
{
  s.Input = vtkSmartPointer<vtkImageData>::New();
  s.Input->ShallowCopy(BigWavelet());
  MarkGhosts(s.Input);
  GhostWaveletProperty(s, 0.03);
  LookFromOrigin(s, -0.1, 0.2);
}

/// The same with the wavelet as cell data (each cell the mean of its corners).
void VolumeGhostArraysCellData(Stage& s)
{
  vtkImageData* points = BigWavelet();
  int d[3];
  points->GetDimensions(d);
  s.Input = vtkSmartPointer<vtkImageData>::New();
  s.Input->CopyStructure(points);
  vtkNew<vtkFloatArray> cells;
  cells->SetName("RTData");
  cells->SetNumberOfTuples(static_cast<vtkIdType>(d[0] - 1) * (d[1] - 1) * (d[2] - 1));
  vtkDataArray* p = points->GetPointData()->GetScalars();
  vtkIdType id = 0;
  for (int k = 0; k + 1 < d[2]; ++k)
  {
    for (int j = 0; j + 1 < d[1]; ++j)
    {
      for (int i = 0; i + 1 < d[0]; ++i, ++id)
      {
        double sum = 0.0;
        for (int corner = 0; corner < 8; ++corner)
        {
          const vtkIdType pid =
            (static_cast<vtkIdType>(k + (corner >> 2)) * d[1] + j + ((corner >> 1) & 1)) * d[0] +
            i + (corner & 1);
          sum += p->GetComponent(pid, 0);
        }
        cells->SetValue(id, static_cast<float>(sum / 8.0));
      }
    }
  }
  s.Input->GetCellData()->SetScalars(cells);
  MarkGhosts(s.Input);
  GhostWaveletProperty(s, 0.03);
  LookFromOrigin(s, -0.1, 0.2);
}

/// The wavelet as a vtkUniformGrid with a block of cells and a strip of points
/// blanked in the lowest quarter of z.
void VolumeUniformGridBlanking(Stage& s)
{
  auto grid = vtkSmartPointer<vtkUniformGrid>::New();
  grid->ShallowCopy(BigWavelet());
  int d[3];
  grid->GetDimensions(d);
  const int c[3] = { d[0] - 1, d[1] - 1, d[2] - 1 };
  for (int k = 0; k < c[2] / 4; ++k)
  {
    for (int j = c[1] / 4; j < 3 * c[1] / 4; ++j)
    {
      for (int i = c[0] / 3; i < 2 * c[0] / 3; ++i)
      {
        grid->BlankCell((static_cast<vtkIdType>(k) * c[1] + j) * c[0] + i);
      }
      for (int i = 3 * d[0] / 4; i < d[0]; ++i)
      {
        grid->BlankPoint((static_cast<vtkIdType>(k) * d[1] + j) * d[0] + i);
      }
    }
  }
  s.Input = grid;
  GhostWaveletProperty(s, 0.05);
  LookFromOrigin(s, 0.0, 0.3);
}

/// A 128x128x512 unsigned short ramp along z (0 to 100) masked by a binary
/// cylinder of radius 64 voxels around the z axis through the middle; HSV
/// colours, opacity 0.6, the first colour node then changed to grey.
void CompositeBinaryMask1(Stage& s)
{
  const int nx = 128, ny = 128, nz = 512;
  auto make = [&](int type)
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(nx, ny, nz);
    image->AllocateScalars(type, 1);
    return image;
  };
  s.Input = make(VTK_UNSIGNED_SHORT);
  s.BinaryMask = make(VTK_UNSIGNED_CHAR);
  auto* values = static_cast<unsigned short*>(s.Input->GetScalarPointer());
  auto* mask = static_cast<unsigned char*>(s.BinaryMask->GetScalarPointer());
  size_t i = 0;
  for (int z = 0; z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      for (int x = 0; x < nx; ++x, ++i)
      {
        values[i] = static_cast<unsigned short>(100.0 * z / nz);
        mask[i] = std::hypot(x - nx / 2.0, y - ny / 2.0) < nx / 2.0 ? 255 : 0;
      }
    }
  }
  auto colors = vtkSmartPointer<vtkColorTransferFunction>::New();
  colors->AddHSVPoint(0.0, 0.0, 0.5, 0.5);
  colors->AddHSVPoint(100.0, 2.0 / 3.0, 0.5, 0.5);
  double node[6];
  colors->GetNodeValue(0, node);
  node[2] = node[3] = 0.5;
  colors->SetNodeValue(0, node);
  s.Property->SetColor(colors);
  s.Property->SetScalarOpacity(Ramp({ { 0.0, 0.6 }, { 100.0, 0.6 } }));
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
}

std::vector<float> RenderRGB(vtkRenderWindow* window);

/// TestGPURayCastRenderDepthToImage2's picture: the mapper renders to
/// images (ClampDepthToBackface on), and its depth image is shown through a
/// grey lookup table on an image actor, the volume removed, the camera reset.
std::vector<float> DepthImagePicture(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume)
{
  auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(volume->GetMapper());
  auto* ours = vtkDirectionalOcclusionVolumeMapper::SafeDownCast(volume->GetMapper());
  vtkNew<vtkCamera> camera;
  camera->DeepCopy(renderer->GetActiveCamera());
  vtkNew<vtkImageData> image;
  if (gpu)
  {
    gpu->RenderToImageOn();
    gpu->SetClampDepthToBackface(1);
    window->Render();
    gpu->GetColorImage(image);
    gpu->GetDepthImage(image);
  }
  else
  {
    ours->RenderToImageOn();
    ours->SetClampDepthToBackface(1);
    window->Render();
    ours->GetColorImage(image);
    ours->GetDepthImage(image);
  }
  vtkNew<vtkLookupTable> grey;
  grey->SetRange(0.0, 1.0);
  grey->SetValueRange(0.0, 1.0);
  grey->SetSaturationRange(0.0, 0.0);
  grey->SetRampToLinear();
  grey->Build();
  vtkNew<vtkImageMapToColors> colors;
  colors->SetInputData(image);
  colors->SetLookupTable(grey);
  vtkNew<vtkImageActor> actor;
  actor->GetMapper()->SetInputConnection(colors->GetOutputPort());
  renderer->AddActor(actor);
  renderer->RemoveVolume(volume);
  renderer->ResetCamera();
  const std::vector<float> rgb = RenderRGB(window);
  renderer->RemoveActor(actor);
  renderer->AddVolume(volume);
  renderer->GetActiveCamera()->DeepCopy(camera);
  return rgb;
}

void RenderDepthToImage2(Stage& s)
{
  s.Input = Wavelet(-10, 10, -10, 10, -10, 10);
  s.Property->SetColor(Colors({ { 37.35310363769531, 0.231373, 0.298039, 0.752941 },
    { 157.0909652709961, 0.865003, 0.865003, 0.865003 },
    { 276.8288269042969, 0.705882, 0.0156863, 0.14902 } }));
  const double low = 37.3, high = 276.8;
  s.Property->SetScalarOpacity(Ramp({ { 0.5 * (low + high), 0.0 }, { high, 0.4 } }));
  s.Property->ShadeOn();
  s.Property->SetInterpolationTypeToLinear();
  s.Width = 401; // odd and not a power of two, as VTK's
  s.Height = 399;
  s.Background[0] = s.Background[1] = s.Background[2] = 0.0;
  s.Picture = DepthImagePicture;
}

/// TestGPURayCastLabelMap1Label: the sphere field with the shell opacity,
/// red to magenta colours, shaded; a label map of label 1 on every voxel
/// whose colour is green and whose opacity is the main one.
void LabelMap1Label(Stage& s)
{
  s.Input = SphereDistanceField(127);
  vtkSmartPointer<vtkPiecewiseFunction> opacity = ShellOpacity();
  s.Property->SetShade(1);
  s.Property->SetIndependentComponents(true);
  s.Property->SetInterpolationTypeToLinear();
  s.Property->SetColor(
    Colors({ { 0.0, 1.0, 0.0, 0.0 }, { 40.0, 1.0, 0.0, 0.0 }, { 255.0, 1.0, 0.0, 1.0 } }));
  s.Property->SetScalarOpacity(opacity);
  s.Property->SetLabelColor(
    1, Colors({ { 0.0, 0.0, 1.0, 0.0 }, { 40.0, 0.0, 1.0, 0.0 }, { 255.0, 0.0, 1.0, 0.0 } }));
  s.Property->SetLabelScalarOpacity(1, opacity);
  s.LabelMap = vtkSmartPointer<vtkImageData>::New();
  s.LabelMap->CopyStructure(s.Input);
  s.LabelMap->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* labels = static_cast<unsigned char*>(s.LabelMap->GetScalarPointer());
  std::fill(labels, labels + s.LabelMap->GetNumberOfPoints(), 1);
  s.Configure = [](vtkVolumeMapper* m) { m->SetBlendMode(vtkVolumeMapper::COMPOSITE_BLEND); };
  s.Width = 301; // VTK's intentional NPOT size
  s.Height = 300;
  s.Background[0] = s.Background[1] = s.Background[2] = 0.3;
}

// The scenes in VTK's order (the list of the brief); those that need an API
// our mapper lacks name it and are not rendered.
const SceneInfo Scenes[] = {
  { "Additive", Additive, nullptr },
  { "BlendModes (maximum)", BlendModesMaximum, nullptr },
  { "BlendModes (minimum)", BlendModesMinimum, nullptr },
  { "BlendModes (additive)", BlendModesAdditive, nullptr },
  { "BlendModes (average)", BlendModesAverage, nullptr },
  { "CompositeToMIP", CompositeToMIP, nullptr },
  { "MIPToComposite", MIPToComposite, nullptr },
  { "PerspectiveParallel", PerspectiveParallel, nullptr },
  { "MapperSampleDistance", MapperSampleDistance, nullptr },
  { "Clipping", Clipping, nullptr },
  { "TwoComponentsDependent", TwoComponentsDependent, nullptr },
  { "TwoComponentsIndependent", TwoComponentsIndependent, nullptr },
  { "ThreeComponentsIndependent", ThreeComponentsIndependent, nullptr },
  { "ThreeComponentsAdditive", ThreeComponentsAdditive, nullptr },
  { "TwoComponentsGradient", TwoComponentsGradient, nullptr },
  { "TwoComponentsDependentGradient", TwoComponentsDependentGradient, nullptr },
  { "VolumePlane", VolumePlane, nullptr },
  { "IndependentVectorMode", nullptr,
    "needs vtkSmartVolumeMapper's VectorMode (no vtkVolumeMapper API)" },
  { "CompositeBinaryMask1", CompositeBinaryMask1, nullptr },
  { "LabelMap1Label", LabelMap1Label, nullptr },
  { "RenderDepthToImage2", RenderDepthToImage2, nullptr },
  { "ComputeNormalFromOpacity", ComputeNormalFromOpacity, nullptr },
  { "IndependentComponentsLightParameters", IndependentComponentsLightParameters, nullptr },
  { "MapperBenchmark", MapperBenchmark, nullptr },
  { "MapperShadows", MapperShadows, nullptr },
  { "VolumeGhostArrays", VolumeGhostArrays, nullptr },
  { "VolumeGhostArraysCellData", VolumeGhostArraysCellData, nullptr },
  { "VolumeUniformGridBlanking", VolumeUniformGridBlanking, nullptr },
};

// Scenes that met RMSE < 0.02 when measured (docs/vtk-compat.md); each must
// stay below it.
const std::set<std::string> Matching = {
  "Additive",
  "CompositeBinaryMask1",
  "BlendModes (maximum)",
  "BlendModes (minimum)",
  "BlendModes (average)",
  "BlendModes", // the four modes as VTK's one window
  "CompositeToMIP",
  "MIPToComposite",
  "PerspectiveParallel",
  "TwoComponentsDependent",
  "TwoComponentsIndependent",
  "ThreeComponentsIndependent",
  "ThreeComponentsAdditive",
  "TwoComponentsGradient",
  "IndependentComponentsLightParameters",
  "LabelMap1Label",
  "TwoComponentsDependentGradient",
  "VolumePlane",
  "MapperBenchmark",
  "RenderDepthToImage2",
  "VolumeGhostArrays",
  "VolumeGhostArraysCellData",
  "VolumeUniformGridBlanking",
};
constexpr double MatchingBound = 0.02;

/// Counts ErrorEvent and WarningEvent of one object while it lives.
struct EventCounter
{
  int Errors = 0;
  int Warnings = 0;
  std::string Last;
  vtkNew<vtkCallbackCommand> Callback;
  vtkObject* Watched;
  unsigned long ErrorTag;
  unsigned long WarningTag;

  explicit EventCounter(vtkObject* watched)
    : Watched(watched)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* data)
      {
        auto* me = static_cast<EventCounter*>(self);
        (event == vtkCommand::ErrorEvent ? me->Errors : me->Warnings)++;
        me->Last = data ? static_cast<const char*>(data) : "";
        std::cerr << (event == vtkCommand::ErrorEvent ? "ERROR" : "Warning")
                  << " from our mapper: " << me->Last << "\n";
      });
    this->ErrorTag = watched->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    this->WarningTag = watched->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  ~EventCounter()
  {
    this->Watched->RemoveObserver(this->ErrorTag);
    this->Watched->RemoveObserver(this->WarningTag);
  }
  EventCounter(const EventCounter&) = delete;
  EventCounter& operator=(const EventCounter&) = delete;
};

/// Writes an RGB picture of the window's size (rows bottom up) as a PNG.
void SavePNG(const std::vector<float>& rgb, const int* size, const std::string& file)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(size[0], size[1], 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (size_t i = 0; i < rgb.size(); ++i)
  {
    p[i] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(double(rgb[i]), 0.0, 1.0)));
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  writer->Write();
}

std::string FileName(const std::string& scene)
{
  std::string name;
  for (char ch : scene)
  {
    if (std::isalnum(static_cast<unsigned char>(ch)))
    {
      name += ch;
    }
  }
  return name;
}

std::vector<float> RenderRGB(vtkRenderWindow* window)
{
  window->Render();
  const int* size = window->GetSize();
  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  std::vector<float> rgb;
  rgb.reserve(3 * static_cast<size_t>(pixels->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb.push_back(pixels->GetValue(4 * i + c));
    }
  }
  return rgb;
}

struct Comparison
{
  double RMSE = 0.0;
  double Max = 0.0;
  double Off = 0.0; // share of pixels with a channel off by more than 10/255
};

Comparison Compare(const std::vector<float>& a, const std::vector<float>& b)
{
  Comparison c;
  if (a.size() != b.size() || a.empty())
  {
    c.RMSE = c.Max = c.Off = 1e9;
    return c;
  }
  double sum = 0.0;
  size_t off = 0;
  for (size_t p = 0; p < a.size(); p += 3)
  {
    bool pixelOff = false;
    for (size_t k = p; k < p + 3; ++k)
    {
      const double d = std::abs(double(a[k]) - double(b[k]));
      sum += d * d;
      c.Max = std::max(c.Max, d);
      pixelOff = pixelOff || d > 10.0 / 255.0;
    }
    off += pixelOff ? 1 : 0;
  }
  c.RMSE = std::sqrt(sum / a.size());
  c.Off = double(off) / double(a.size() / 3);
  return c;
}

/// A VTK test whose scenes are rendered apart ("BlendModes (maximum)", ...):
/// its one window of equal viewports, compared as a whole.
struct Group
{
  std::string Name; // the part before " ("
  int Parts = 0;
  int Width = 0, Height = 0;
  double SquareSum = 0.0, FineSquareSum = 0.0, Max = 0.0, Off = 0.0;
  double MeanVTK = 0.0, MeanOurs = 0.0;
  int Errors = 0, Warnings = 0, OccludedErrors = 0;
};

std::string GroupName(const std::string& scene)
{
  const size_t open = scene.find(" (");
  return open == std::string::npos ? std::string() : scene.substr(0, open);
}

std::string Fixed(double v, int digits);

std::string Fixed(double v, int digits)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

double Mean(const std::vector<float>& v)
{
  double sum = 0.0;
  for (float x : v)
  {
    sum += x;
  }
  return v.empty() ? 0.0 : sum / v.size();
}

double SmallestSpacing(vtkImageData* image)
{
  const double* h = image->GetSpacing();
  return std::min({ std::abs(h[0]), std::abs(h[1]), std::abs(h[2]) });
}
}

int main(int argc, char* argv[])
{
  std::string tableFile, imageDir, only;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--images" && i + 1 < argc)
    {
      imageDir = argv[++i];
    }
    else if (arg == "--scene" && i + 1 < argc)
    {
      only = argv[++i];
    }
    else
    {
      tableFile = arg;
    }
  }
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(150, 150);

  std::ostringstream table;
  table << "| Scene | Pixels | RMSE | RMSE, half the sample distance | Largest difference | Pixels "
           "off > 10/255 | Errors (ours) "
           "| Warnings (ours) | Errors, occlusion on | Mean VTK / ours | Status |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::cout << table.str() << std::flush;
  int failures = 0;
  Group group;
  // The row of the group of parts that ends before `next` (or at the end).
  const auto closeGroup = [&](const std::string& next)
  {
    if (group.Parts == 0 || GroupName(next) == group.Name)
    {
      return;
    }
    const double n = group.Parts;
    const double rmse = std::sqrt(group.SquareSum / n);
    const bool matching = Matching.count(group.Name) > 0;
    std::string status = matching ? "matching" : "differs";
    if (matching && !(rmse < MatchingBound))
    {
      status = "FAILED: RMSE over " + Fixed(MatchingBound, 2);
      ++failures;
    }
    std::ostringstream row;
    row << "| " << group.Name << " (the " << group.Parts << " as one window) | " << group.Parts
        << "x" << group.Width << "x" << group.Height << " | " << Fixed(rmse, 4) << " | "
        << Fixed(std::sqrt(group.FineSquareSum / n), 4) << " | " << Fixed(group.Max, 3) << " | "
        << Fixed(100.0 * group.Off / n, 1) << "% | " << group.Errors << " | " << group.Warnings
        << " | " << group.OccludedErrors << " | " << Fixed(group.MeanVTK / n, 3) << " / "
        << Fixed(group.MeanOurs / n, 3) << " | " << status << " |\n";
    std::cout << row.str() << std::flush;
    table << row.str();
    group = Group();
  };
  for (const SceneInfo& info : Scenes)
  {
    if (!only.empty() && only != info.Name)
    {
      continue;
    }
    closeGroup(info.Name);
    std::ostringstream row;
    if (info.Missing)
    {
      row << "| " << info.Name << " | | | | | | | | | | skipped: " << info.Missing << " |\n";
      std::cout << row.str() << std::flush;
      table << row.str();
      continue;
    }
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkVolume> volume;
    Stage s;
    s.Renderer = renderer;
    s.Volume = volume;
    info.Setup(s);
    window->SetSize(s.Width, s.Height);
    renderer->SetBackground(s.Background);
    window->AddRenderer(renderer);
    for (const auto& prop : s.Props)
    {
      renderer->AddViewProp(prop);
    }
    const double sampleDistance =
      s.SampleDistance > 0.0 ? s.SampleDistance : SmallestSpacing(s.Input);

    vtkNew<vtkOpenGLGPUVolumeRayCastMapper> ray;
    ray->SetInputData(s.Input);
    ray->AutoAdjustSampleDistancesOff();
    ray->LockSampleDistanceToInputSpacingOff();
    ray->SetSampleDistance(static_cast<float>(sampleDistance));
    ray->UseJitteringOff();
    vtkNew<vtkDirectionalOcclusionVolumeMapper> ours;
    ours->SetInputData(s.Input);
    ours->AutoAdjustSampleDistancesOff();
    ours->SetSampleDistance(sampleDistance);
    ours->UseJitteringOff();
    ours->DirectionalOcclusionOff();
    ray->SetGlobalIlluminationReach(s.GlobalIlluminationReach);
    ray->SetVolumetricScatteringBlending(s.VolumetricScatteringBlending);
    ours->SetGlobalIlluminationReach(s.GlobalIlluminationReach);
    ours->SetVolumetricScatteringBlending(s.VolumetricScatteringBlending);
    if (s.BinaryMask)
    {
      ray->SetMaskInput(s.BinaryMask);
      ray->SetMaskTypeToBinary();
      ours->SetMaskInput(s.BinaryMask);
      ours->SetMaskTypeToBinary();
    }
    if (s.LabelMap)
    {
      ray->SetMaskInput(s.LabelMap);
      ray->SetMaskTypeToLabelMap();
      ours->SetMaskInput(s.LabelMap);
      ours->SetMaskTypeToLabelMap();
    }
    if (s.Configure)
    {
      s.Configure(ray);
      s.Configure(ours);
    }
    volume->SetProperty(s.Property);
    volume->SetMapper(ray);
    renderer->AddVolume(volume);
    if (s.Camera)
    {
      s.Camera(renderer);
    }
    else
    {
      renderer->ResetCamera();
    }
    auto picture = [&]()
    { return s.Picture ? s.Picture(window, renderer, volume) : RenderRGB(window); };
    const std::vector<float> vtk = picture();

    volume->SetMapper(ours);
    // VTK's tests render only where the mapper says it can.
    const int supported = ours->IsRenderSupported(window, s.Property);
    std::vector<float> plain;
    int errors = 0, warnings = 0, occludedErrors = 0;
    {
      EventCounter events(ours);
      plain = picture();
      errors = events.Errors;
      warnings = events.Warnings;
    }
    {
      EventCounter events(ours);
      ours->DirectionalOcclusionOn();
      const std::vector<float> occluded = picture();
      if (!imageDir.empty())
      {
        const std::string base = imageDir + "/" + FileName(info.Name);
        SavePNG(vtk, window->GetSize(), base + "-vtk.png");
        SavePNG(plain, window->GetSize(), base + "-ours.png");
        SavePNG(occluded, window->GetSize(), base + "-occlusion.png");
      }
      occludedErrors = events.Errors;
      warnings += events.Warnings;
    }
    const Comparison c = Compare(plain, vtk);
    // Both at half the sample distance: a difference that sampling explains
    // shrinks.
    ours->DirectionalOcclusionOff();
    ours->SetSampleDistance(0.5 * sampleDistance);
    ray->SetSampleDistance(static_cast<float>(0.5 * sampleDistance));
    const std::vector<float> oursFine = picture();
    volume->SetMapper(ray);
    const double fineRMSE = Compare(oursFine, picture()).RMSE;
    const bool matching = Matching.count(info.Name) > 0;
    std::string status = matching ? "matching" : "differs";
    if (errors + occludedErrors > 0)
    {
      status = "FAILED: errors";
      ++failures;
    }
    else if (!supported)
    {
      status = "FAILED: IsRenderSupported 0";
      ++failures;
    }
    else if (matching && !(c.RMSE < MatchingBound))
    {
      status = "FAILED: RMSE over " + Fixed(MatchingBound, 2);
      ++failures;
    }
    row << "| " << info.Name << " | " << s.Width << "x" << s.Height << " | " << Fixed(c.RMSE, 4)
        << " | " << Fixed(fineRMSE, 4) << " | " << Fixed(c.Max, 3) << " | "
        << Fixed(100.0 * c.Off, 1) << "% | " << errors << " | " << warnings << " | "
        << occludedErrors << " | " << Fixed(Mean(vtk), 3) << " / " << Fixed(Mean(plain), 3) << " | "
        << status << " |\n";
    std::cout << row.str() << std::flush;
    table << row.str();
    if (!GroupName(info.Name).empty())
    {
      group.Name = GroupName(info.Name);
      ++group.Parts;
      group.Width = s.Width;
      group.Height = s.Height;
      group.SquareSum += c.RMSE * c.RMSE;
      group.FineSquareSum += fineRMSE * fineRMSE;
      group.Max = std::max(group.Max, c.Max);
      group.Off += c.Off;
      group.MeanVTK += Mean(vtk);
      group.MeanOurs += Mean(plain);
      group.Errors += errors;
      group.Warnings += warnings;
      group.OccludedErrors += occludedErrors;
    }

    ray->ReleaseGraphicsResources(window);
    ours->ReleaseGraphicsResources(window);
    renderer->RemoveAllViewProps();
    window->RemoveRenderer(renderer);
  }

  closeGroup(std::string());
  if (!tableFile.empty())
  {
    std::ofstream out(tableFile);
    out << table.str();
    if (!out)
    {
      std::cerr << "ERROR: cannot write " << tableFile << "\n";
      return EXIT_FAILURE;
    }
  }
  if (failures > 0)
  {
    std::cerr << "ERROR: " << failures << " scene(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
