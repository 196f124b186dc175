// Multi-component input, 2D transfer functions and overlapping volumes,
// checked by what must come out equal, and by the one thing only a shared
// sweep does: a volume shadowing another.
//   - two dependent components (colour, opacity) equal one component when
//     both are the same data, and draw nothing when the opacity one is zero;
//   - four dependent components (direct RGB, opacity) equal one white component;
//   - independent components: weight 0 drops a component; with extinction
//     mixing two copies at half the extinction each add up to one copy
//     (extinctions add); with VTK's opacity-weighted mixing two equal copies
//     keep one's opacity and double its colour;
//   - a 2D transfer function with the same row at every gradient equals the
//     1D function; rows for low and high gradients pick other samples;
//   - two copies of a volume at half the extinction on ports 0 and 1 of a
//     multi-volume equal one volume, and a transparent second volume reaching
//     far outside the first changes nothing;
//   - odd components (constant, NaN, infinite) render finite values, and so
//     do a camera inside two clipped, cropped volumes and a four-component
//     member beside one with a 2D function;
//   - an opaque plate in front of a ball, in one multi-volume, darkens the
//     ball beside the plate (directional occlusion across volumes), which two
//     separate mappers cannot do.
#include "dovrTestScene.h"
#include "vtkDirectionalOcclusionMultiVolume.h"

#include "vtkPlane.h"
#include "vtkTransform.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace
{
constexpr int Size = 96;

vtkSmartPointer<vtkImageData> Scaled(vtkImageData* image, double factor, int vtkType)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(image);
  out->AllocateScalars(vtkType, 1);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    out->GetPointData()->GetScalars()->SetComponent(
      i, 0, factor * image->GetPointData()->GetScalars()->GetComponent(i, 0));
  }
  return out;
}

// Red to green over [0, 1], opacity ramping to `opacity`, unit distance `unit`.
void ApplyRamp(
  vtkVolumeProperty* property, int component, double opacity, double unit, double valueMax = 1.0)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 0.2, 0.1);
  color->AddRGBPoint(valueMax, 0.2, 1.0, 0.3);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0.0, 0.0);
  o->AddPoint(valueMax, opacity);
  property->SetColor(component, color);
  property->SetScalarOpacity(component, o);
  property->SetScalarOpacityUnitDistance(component, unit);
  property->SetInterpolationTypeToLinear();
}

std::string Describe(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

double MaxAlpha(const std::vector<float>& rgba)
{
  double most = 0.0;
  for (size_t i = 3; i < rgba.size(); i += 4)
  {
    most = std::max(most, double(rgba[i]));
  }
  return most;
}

// A scene rendering `volumes` (images with their properties and matrices)
// through one multi-volume; returns premultiplied RGBA.
struct Member
{
  vtkImageData* Image;
  vtkVolumeProperty* Property;
  vtkMatrix4x4* Matrix;
};

std::vector<float> RenderMulti(const std::vector<Member>& members, vtkCamera* camera,
  const std::function<void(vtkDirectionalOcclusionVolumeMapper*)>& configure = nullptr,
  int* glErrors = nullptr)
{
  dovrTest::Scene scene(members[0].Image, Size, Size);
  scene.Mapper->SetOcclusionImageSampleDistance(1);
  if (configure)
  {
    configure(scene.Mapper);
  }
  vtkNew<vtkDirectionalOcclusionMultiVolume> multi;
  multi->SetMapper(scene.Mapper);
  for (size_t v = 0; v < members.size(); ++v)
  {
    scene.Mapper->SetInputDataObject(static_cast<int>(v), members[v].Image);
    vtkNew<vtkVolume> volume;
    volume->SetProperty(members[v].Property);
    if (members[v].Matrix)
    {
      volume->SetUserMatrix(members[v].Matrix);
    }
    multi->SetVolume(volume, static_cast<int>(v));
  }
  scene.Renderer->RemoveVolume(scene.Volume);
  scene.Renderer->AddVolume(multi);
  scene.Renderer->GetActiveCamera()->DeepCopy(camera);
  scene.Renderer->ResetCameraClippingRange();
  dovrTest::CountGLErrors(scene.Window);
  std::vector<float> image = scene.RenderFloat();
  if (glErrors)
  {
    *glErrors = dovrTest::CountGLErrors(scene.Window);
  }
  return image;
}

bool FiniteUnit(const std::vector<float>& image)
{
  bool ok = !image.empty();
  for (float x : image)
  {
    ok = ok && std::isfinite(x) && x >= -1e-6f && x <= 1.0f + 1e-5f;
  }
  return ok;
}
}

int TestDOComponentsAndVolumes(int, char*[])
{
  int failures = 0;
  vtkSmartPointer<vtkImageData> ball = dovrTest::MakeBall(40);
  vtkNew<vtkImageData> zeros;
  zeros->CopyStructure(ball);
  zeros->AllocateScalars(VTK_FLOAT, 1);
  zeros->GetPointData()->GetScalars()->Fill(0.0);

  // The reference: one component, the ramp.
  vtkNew<vtkCamera> camera;
  std::vector<float> reference;
  {
    dovrTest::Scene scene(ball, Size, Size);
    scene.Mapper->SetOcclusionImageSampleDistance(1);
    // Multi-component input classifies slabs at their middle: so must the
    // one-component picture it is compared with.
    scene.Mapper->PreIntegrationOff();
    ApplyRamp(scene.Property, 0, 0.5, 0.05);
    scene.Renderer->ResetCamera();
    scene.Renderer->GetActiveCamera()->Azimuth(20.0);
    scene.Renderer->GetActiveCamera()->Elevation(15.0);
    camera->DeepCopy(scene.Renderer->GetActiveCamera());
    reference = scene.RenderFloat();
  }
  dovrTest::Check(failures, "reference visible", MaxAlpha(reference) > 0.3,
    "max alpha " + Describe(MaxAlpha(reference)));
  auto render = [&](vtkImageData* image, const std::function<void(vtkVolumeProperty*)>& set,
                  int mixing = vtkDirectionalOcclusionVolumeMapper::EXTINCTION_MIXING)
  {
    dovrTest::Scene scene(image, Size, Size);
    scene.Mapper->SetIndependentComponentMixing(mixing);
    scene.Mapper->SetOcclusionImageSampleDistance(1);
    scene.Mapper->PreIntegrationOff();
    set(scene.Property);
    scene.Renderer->GetActiveCamera()->DeepCopy(camera);
    scene.Renderer->ResetCameraClippingRange();
    return scene.RenderFloat();
  };

  // Dependent components.
  {
    auto same = dovrTest::Interleave({ ball, ball }, VTK_FLOAT);
    auto two = render(same,
      [](vtkVolumeProperty* p)
      {
        p->IndependentComponentsOff();
        ApplyRamp(p, 0, 0.5, 0.05);
      });
    const double d = dovrTest::MaxDifference(two, reference);
    dovrTest::Check(failures, "two dependent components (same data) = one", d < 1e-4,
      "max difference " + Describe(d));
    auto noOpacity = dovrTest::Interleave({ ball, zeros }, VTK_FLOAT);
    auto none = render(noOpacity,
      [](vtkVolumeProperty* p)
      {
        p->IndependentComponentsOff();
        ApplyRamp(p, 0, 0.5, 0.05);
      });
    dovrTest::Check(failures, "opacity from the second component", MaxAlpha(none) < 1e-6,
      "max alpha " + Describe(MaxAlpha(none)));
  }
  {
    // Direct RGB (unsigned char, white) and opacity from the fourth.
    auto ball8 = Scaled(ball, 255.0, VTK_UNSIGNED_CHAR);
    vtkNew<vtkImageData> white;
    white->CopyStructure(ball);
    white->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    white->GetPointData()->GetScalars()->Fill(255.0);
    auto rgba = dovrTest::Interleave({ white, white, white, ball8 }, VTK_UNSIGNED_CHAR);
    auto four = render(rgba,
      [](vtkVolumeProperty* p)
      {
        p->IndependentComponentsOff();
        dovrTest::ApplyWhite(p, 255.0, 0.5);
      });
    auto one = render(ball8, [](vtkVolumeProperty* p) { dovrTest::ApplyWhite(p, 255.0, 0.5); });
    const double d = dovrTest::MaxDifference(four, one);
    dovrTest::Check(failures, "four dependent components (white RGB) = one white", d < 1e-4,
      "max difference " + Describe(d));
  }

  // Independent components.
  {
    auto pair = dovrTest::Interleave({ ball, Scaled(ball, 0.5, VTK_FLOAT) }, VTK_FLOAT);
    auto weightless = render(pair,
      [](vtkVolumeProperty* p)
      {
        ApplyRamp(p, 0, 0.5, 0.05);
        ApplyRamp(p, 1, 0.9, 0.05, 0.5);
        p->SetComponentWeight(1, 0.0);
      });
    double d = dovrTest::MaxDifference(weightless, reference);
    dovrTest::Check(failures, "independent component of weight 0 drops out", d < 1e-4,
      "max difference " + Describe(d));
    auto weighted = render(pair,
      [](vtkVolumeProperty* p)
      {
        ApplyRamp(p, 0, 0.5, 0.05);
        ApplyRamp(p, 1, 0.9, 0.05, 0.5);
      });
    d = dovrTest::MaxDifference(weighted, reference);
    dovrTest::Check(
      failures, "a weighted second component shows", d > 0.02, "max difference " + Describe(d));
    auto copies = dovrTest::Interleave({ ball, ball }, VTK_FLOAT);
    auto halves = render(copies,
      [](vtkVolumeProperty* p)
      {
        ApplyRamp(p, 0, 0.5, 0.05);
        ApplyRamp(p, 1, 0.5, 0.05);
        // Half the optical depth each: 1 - (1 - a)^(1/2) per unit distance.
        for (int c = 0; c < 2; ++c)
        {
          p->SetScalarOpacityUnitDistance(c, 0.1);
        }
      });
    d = dovrTest::MaxDifference(halves, reference);
    dovrTest::Check(failures, "two independent copies at half extinction = one", d < 2e-3,
      "max difference " + Describe(d));

    // vtkGPUVolumeRayCastMapper's mixing (the default): two equal copies keep
    // one copy's opacity, sum(a^2) / sum(a) = a, and add their colours, so
    // every pixel has the reference's alpha and twice its colour (the
    // occlusion follows the opacity, which is unchanged).
    const auto setCopies = [](vtkVolumeProperty* p)
    {
      ApplyRamp(p, 0, 0.5, 0.05);
      ApplyRamp(p, 1, 0.5, 0.05);
    };
    auto doubled =
      render(copies, setCopies, vtkDirectionalOcclusionVolumeMapper::OPACITY_WEIGHTED_MIXING);
    double alphaDifference = 0.0;
    double colorDifference = 0.0;
    for (size_t i = 0; i < reference.size(); i += 4)
    {
      alphaDifference =
        std::max(alphaDifference, std::abs(double(doubled[i + 3] - reference[i + 3])));
      for (int c = 0; c < 3; ++c)
      {
        colorDifference =
          std::max(colorDifference, std::abs(double(doubled[i + c] - 2.0f * reference[i + c])));
      }
    }
    dovrTest::Check(failures, "opacity-weighted: two equal copies keep one's opacity",
      alphaDifference < 2e-3, "max alpha difference " + Describe(alphaDifference));
    dovrTest::Check(failures, "opacity-weighted: two equal copies add their colours",
      colorDifference < 4e-3, "max difference from twice the colour " + Describe(colorDifference));
    {
      dovrTest::Scene scene(copies, Size, Size);
      dovrTest::Check(failures, "opacity-weighted mixing is the default",
        scene.Mapper->GetIndependentComponentMixing() ==
          vtkDirectionalOcclusionVolumeMapper::OPACITY_WEIGHTED_MIXING,
        "mixing " + std::to_string(scene.Mapper->GetIndependentComponentMixing()));
    }
    auto weightlessVTK = render(
      pair,
      [](vtkVolumeProperty* p)
      {
        ApplyRamp(p, 0, 0.5, 0.05);
        ApplyRamp(p, 1, 0.9, 0.05, 0.5);
        p->SetComponentWeight(1, 0.0);
      },
      vtkDirectionalOcclusionVolumeMapper::OPACITY_WEIGHTED_MIXING);
    d = dovrTest::MaxDifference(weightlessVTK, reference);
    dovrTest::Check(failures, "opacity-weighted: a component of weight 0 drops out", d < 1e-4,
      "max difference " + Describe(d));
  }

  // 2D transfer functions.
  {
    double range[2];
    ball->GetScalarRange(range);
    auto table2D = [&range](int rows, const std::function<double(int)>& rowOpacity)
    {
      const int columns = 256;
      auto image = vtkSmartPointer<vtkImageData>::New();
      image->SetDimensions(columns, rows, 1);
      image->AllocateScalars(VTK_FLOAT, 4);
      vtkDataArray* v = image->GetPointData()->GetScalars();
      for (int y = 0; y < rows; ++y)
      {
        for (int x = 0; x < columns; ++x)
        {
          // The ramp at the scalar this column stands for (the data's range).
          const double s = range[0] + x / (columns - 1.0) * (range[1] - range[0]);
          const vtkIdType id = static_cast<vtkIdType>(y) * columns + x;
          v->SetComponent(id, 0, 1.0 + s * (0.2 - 1.0));
          v->SetComponent(id, 1, 0.2 + s * (1.0 - 0.2));
          v->SetComponent(id, 2, 0.1 + s * (0.3 - 0.1));
          v->SetComponent(id, 3, 0.5 * s * rowOpacity(y));
        }
      }
      return image;
    };
    auto flat = table2D(4, [](int) { return 1.0; });
    auto same = render(ball,
      [&](vtkVolumeProperty* p)
      {
        ApplyRamp(p, 0, 0.5, 0.05);
        p->SetTransferFunction2D(flat);
        p->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
      });
    double d = dovrTest::MaxDifference(same, reference);
    dovrTest::Check(
      failures, "2D function with equal rows = 1D", d < 5e-3, "max difference " + Describe(d));
    // The ball's shell has gradients up to ~0.3 per voxel, its core ~0.
    auto low = table2D(64, [](int y) { return y < 2 ? 1.0 : 0.0; });
    auto high = table2D(64, [](int y) { return y >= 4 ? 1.0 : 0.0; });
    auto core = render(ball,
      [&](vtkVolumeProperty* p)
      {
        p->SetTransferFunction2D(low);
        p->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
      });
    auto shell = render(ball,
      [&](vtkVolumeProperty* p)
      {
        p->SetTransferFunction2D(high);
        p->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
      });
    d = dovrTest::MaxDifference(core, shell);
    dovrTest::Check(failures, "gradient rows select other samples",
      d > 0.05 && MaxAlpha(core) > 0.05 && MaxAlpha(shell) > 0.05,
      "max difference " + Describe(d) + ", max alpha " + Describe(MaxAlpha(core)) + " / " +
        Describe(MaxAlpha(shell)));
  }

  // Odd components: one constant, one with NaN and infinities; shaded, with
  // gradient opacity. Finite values in [0, 1], no OpenGL error.
  {
    vtkNew<vtkImageData> odd;
    odd->CopyStructure(ball);
    odd->AllocateScalars(VTK_FLOAT, 1);
    vtkDataArray* v = odd->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < odd->GetNumberOfPoints(); ++i)
    {
      const double b = ball->GetPointData()->GetScalars()->GetComponent(i, 0);
      v->SetComponent(i, 0,
        i % 97 == 0 ? std::numeric_limits<double>::quiet_NaN()
                    : (i % 89 == 0 ? std::numeric_limits<double>::infinity() : b));
    }
    vtkNew<vtkImageData> constant;
    constant->CopyStructure(ball);
    constant->AllocateScalars(VTK_FLOAT, 1);
    constant->GetPointData()->GetScalars()->Fill(0.7);
    auto three = dovrTest::Interleave({ ball, constant, odd }, VTK_FLOAT);
    dovrTest::Scene scene(three, Size, Size);
    for (int c = 0; c < 3; ++c)
    {
      ApplyRamp(scene.Property, c, 0.4, 0.05);
      vtkNew<vtkPiecewiseFunction> gradient;
      gradient->AddPoint(0.0, 0.2);
      gradient->AddPoint(5.0, 1.0);
      scene.Property->SetGradientOpacity(c, gradient);
    }
    scene.Property->ShadeOn();
    scene.Renderer->GetActiveCamera()->DeepCopy(camera);
    scene.Renderer->ResetCameraClippingRange();
    dovrTest::CountGLErrors(scene.Window);
    const std::vector<float> image = scene.RenderFloat();
    const int glErrors = dovrTest::CountGLErrors(scene.Window);
    dovrTest::Check(failures, "odd independent components render finite values in [0, 1]",
      FiniteUnit(image) && glErrors == 0 && MaxAlpha(image) > 0.1,
      "OpenGL errors " + Describe(glErrors) + ", max alpha " + Describe(MaxAlpha(image)));
  }

  // Several volumes in one sweep.
  vtkNew<vtkVolumeProperty> half;
  ApplyRamp(half, 0, 0.5, 0.1);
  {
    auto both = RenderMulti({ { ball, half, nullptr }, { ball, half, nullptr } }, camera);
    const double d = dovrTest::MaxDifference(both, reference);
    dovrTest::Check(failures, "two copies at half extinction in one multi-volume = one", d < 2e-3,
      "max difference " + Describe(d));
  }
  {
    vtkNew<vtkVolumeProperty> full;
    ApplyRamp(full, 0, 0.5, 0.05);
    vtkNew<vtkVolumeProperty> clear;
    ApplyRamp(clear, 0, 0.0, 0.05);
    vtkNew<vtkTransform> far;
    far->Translate(0.4, -0.3, 0.2);
    far->RotateZ(30.0);
    far->Scale(2.0, 2.0, 2.0);
    auto pair =
      RenderMulti({ { ball, full, nullptr }, { zeros, clear, far->GetMatrix() } }, camera);
    const double d = dovrTest::MaxDifference(pair, reference);
    dovrTest::Check(failures, "a transparent second volume changes nothing", d < 1e-3,
      "max difference " + Describe(d));
    // On one grid (rays jump over the blocks empty in both): a transparent
    // first volume, everything in the second.
    auto aligned = RenderMulti({ { zeros, clear, nullptr }, { ball, full, nullptr } }, camera);
    const double e = dovrTest::MaxDifference(aligned, reference);
    dovrTest::Check(failures, "on one grid, a transparent first volume changes nothing", e < 1e-3,
      "max difference " + Describe(e));
  }

  // Hard cases for the shared frame: a camera inside both volumes, clipping
  // planes, cropping, straight lines, a member of four components next to one
  // with a 2D function.
  {
    vtkNew<vtkVolumeProperty> full;
    ApplyRamp(full, 0, 0.5, 0.05);
    vtkNew<vtkTransform> turn;
    turn->RotateX(40.0);
    turn->Scale(1.5, 0.7, 1.2);
    vtkNew<vtkCamera> inside;
    inside->SetPosition(0.05, 0.1, 0.2);
    inside->SetFocalPoint(0.0, 0.0, -1.0);
    inside->SetViewAngle(60.0);
    int errors = 0;
    auto image = RenderMulti(
      { { ball, full, nullptr }, { ball, half, turn->GetMatrix() } }, inside,
      [](vtkDirectionalOcclusionVolumeMapper* m)
      {
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(0.0, 0.0, 0.0);
        plane->SetNormal(0.3, 1.0, 0.2);
        m->AddClippingPlane(plane);
        m->CroppingOn();
        m->SetCroppingRegionPlanes(-0.3, 0.3, -0.3, 0.3, -0.3, 0.3);
        m->SetCroppingRegionFlagsToInvertedCross();
        m->SetOcclusionModeToStraightLines();
      },
      &errors);
    dovrTest::Check(failures, "camera inside two clipped, cropped volumes",
      FiniteUnit(image) && errors == 0 && MaxAlpha(image) > 0.02,
      "OpenGL errors " + Describe(errors) + ", max alpha " + Describe(MaxAlpha(image)));

    auto four = dovrTest::Interleave({ ball, ball, ball, ball }, VTK_FLOAT);
    vtkNew<vtkVolumeProperty> quad;
    for (int c = 0; c < 4; ++c)
    {
      ApplyRamp(quad, c, 0.3, 0.1);
    }
    quad->ShadeOn();
    vtkNew<vtkImageData> flat2D;
    flat2D->SetDimensions(16, 8, 1);
    flat2D->AllocateScalars(VTK_FLOAT, 4);
    flat2D->GetPointData()->GetScalars()->Fill(0.3);
    // Non-finite entries: NaN and infinite colours, NaN and negative opacity.
    flat2D->GetPointData()->GetScalars()->SetComponent(
      17, 0, std::numeric_limits<double>::quiet_NaN());
    flat2D->GetPointData()->GetScalars()->SetComponent(
      18, 1, std::numeric_limits<double>::infinity());
    flat2D->GetPointData()->GetScalars()->SetComponent(
      19, 3, std::numeric_limits<double>::quiet_NaN());
    flat2D->GetPointData()->GetScalars()->SetComponent(20, 3, -5.0);
    vtkNew<vtkVolumeProperty> twoD;
    twoD->SetTransferFunction2D(flat2D);
    twoD->SetTransferFunctionModeTo2D();
    image = RenderMulti(
      { { four, quad, nullptr }, { ball, twoD, turn->GetMatrix() } }, camera, nullptr, &errors);
    dovrTest::Check(failures, "4 components next to a 2D function with non-finite entries",
      FiniteUnit(image) && errors == 0 && MaxAlpha(image) > 0.3,
      "OpenGL errors " + Describe(errors) + ", max alpha " + Describe(MaxAlpha(image)));
  }

  // An opaque plate in front of the right half of a ball (the camera looks
  // down -z): beside the plate, the ball is darker in one multi-volume.
  {
    vtkNew<vtkCamera> front;
    front->SetPosition(0.0, 0.0, 3.0);
    front->SetFocalPoint(0.0, 0.0, 0.0);
    front->SetViewUp(0.0, 1.0, 0.0);
    front->SetViewAngle(30.0);
    vtkNew<vtkImageData> plate;
    plate->SetDimensions(24, 40, 4);
    plate->SetSpacing(0.4 / 23, 1.0 / 39, 0.04 / 3);
    plate->SetOrigin(0.12, -0.5, 0.42);
    plate->AllocateScalars(VTK_FLOAT, 1);
    plate->GetPointData()->GetScalars()->Fill(1.0);
    vtkNew<vtkVolumeProperty> plateProperty;
    dovrTest::ApplyWhite(plateProperty, 1.0, 0.99);
    plateProperty->SetScalarOpacityUnitDistance(0.002);
    vtkNew<vtkVolumeProperty> ballProperty;
    dovrTest::ApplyWhite(ballProperty, 1.0, 0.3);

    auto alone = RenderMulti({ { ball, ballProperty, nullptr } }, front);
    auto plateAlone = RenderMulti({ { plate, plateProperty, nullptr } }, front);
    auto together =
      RenderMulti({ { ball, ballProperty, nullptr }, { plate, plateProperty, nullptr } }, front);
    // Ball pixels the plate does not cover.
    double sumAlone = 0.0, sumTogether = 0.0;
    int count = 0;
    for (size_t i = 0; i < alone.size(); i += 4)
    {
      if (alone[i + 3] > 0.2 && plateAlone[i + 3] < 1e-4)
      {
        sumAlone += alone[i];
        sumTogether += together[i];
        ++count;
      }
    }
    dovrTest::Check(failures, "the plate covers part of the ball only",
      count > 100 && MaxAlpha(plateAlone) > 0.9, Describe(count) + " uncovered ball pixels");
    const double ratio = count ? sumTogether / sumAlone : 1.0;
    dovrTest::Check(failures, "the plate shadows the ball beside it (one sweep)", ratio < 0.97,
      "uncovered ball brightness ratio " + Describe(ratio));

    // The same two volumes with separate mappers: VTK sorts and composites
    // them one after the other, the uncovered ball keeps its brightness.
    dovrTest::Scene scene(ball, Size, Size);
    scene.Mapper->SetOcclusionImageSampleDistance(1);
    scene.Volume->SetProperty(ballProperty);
    vtkNew<vtkDirectionalOcclusionVolumeMapper> plateMapper;
    plateMapper->SetOcclusionImageSampleDistance(1);
    plateMapper->SetInputData(plate);
    vtkNew<vtkVolume> plateVolume;
    plateVolume->SetMapper(plateMapper);
    plateVolume->SetProperty(plateProperty);
    scene.Renderer->AddVolume(plateVolume);
    scene.Renderer->SetBackground(0.0, 0.0, 0.0);
    scene.Renderer->GetActiveCamera()->DeepCopy(front);
    scene.Renderer->ResetCameraClippingRange();
    const std::vector<float> separate = scene.RenderRGB();
    scene.Renderer->RemoveVolume(plateVolume);
    const std::vector<float> ballOnly = scene.RenderRGB();
    double sumSeparate = 0.0, sumOnly = 0.0;
    for (size_t i = 0, p = 0; i < alone.size(); i += 4, p += 3)
    {
      if (alone[i + 3] > 0.2 && plateAlone[i + 3] < 1e-4)
      {
        sumSeparate += separate[p];
        sumOnly += ballOnly[p];
      }
    }
    const double separateRatio = sumOnly > 0.0 ? sumSeparate / sumOnly : 0.0;
    dovrTest::Check(failures, "separate mappers do not shadow across volumes",
      std::abs(separateRatio - 1.0) < 1e-3, "ratio " + Describe(separateRatio));
    plateMapper->ReleaseGraphicsResources(scene.Window);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
