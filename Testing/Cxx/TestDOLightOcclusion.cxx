// Occlusion toward the lights (docs/lights.md), on the GPU path: properties
// no baseline can fake, on a block of opaque material (|x| < 0.1) standing in
// faint material, seen down -z in a parallel view:
// - a light from +x darkens the faint material on the -x side (in the block's
//   shadow) against the +x side, and a light from -x swaps the two; both
//   lights casting at once light both sides alike;
// - a switched-off light placed first changes nothing;
// - the casting headlight is the eye cone's picture exactly, and a scene
//   light that nothing changes for keeps its visibility volume;
// - a light behind a slab darkens what lies in front of it (on the viewer's
//   side), and a light in front does not;
// - turning volume and light together about the view axis turns the picture;
// - material clipped away or cropped casts no shadow; bricks, empty-space
//   skipping, early ray termination and a 2D transfer function equal to the
//   1D one change nothing; a second volume's block, or a second component's,
//   shadows the first's;
// - the GPU path agrees with the reference renderer (Accuracy/) for lights
//   along the view and 45 degrees from it in front of and behind the block,
//   and comes closer with a finer visibility volume;
// - lights from the 26 directions of the cube's faces, edges and corners,
//   among them exactly perpendicular to the view and exactly opposite it,
//   give finite pictures, none black, none banded.
#include "dovrTestScene.h"

#include "dovrImageMetrics.h"
#include "dovrReferenceRenderer.h"
#include "vtkDirectionalOcclusionMultiVolume.h"

#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

#include <cmath>

namespace
{
constexpr int Size = 48;
constexpr int N = 33;
constexpr double SliceSpacing = 1.0 / 64;

/// Faint material (0.15) in [-0.5, 0.5]^3 with an opaque block (1) at
/// |x| < 0.1, |y| < 0.4, |z| < 0.4; or, with `slab`, the block at x > 0,
/// z in [-0.1, 0.1] and the faint material only in front of it (z > 0.1).
/// `faintOnly`: without the block. n voxels along each axis.
vtkSmartPointer<vtkImageData> MakeBlock(bool slab = false, bool faintOnly = false, int n = N)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(1.0 / (n - 1), 1.0 / (n - 1), 1.0 / (n - 1));
  image->SetOrigin(-0.5, -0.5, -0.5);
  image->AllocateScalars(VTK_FLOAT, 1);
  float* s = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = -0.5 + i / (n - 1.0), y = -0.5 + j / (n - 1.0), z = -0.5 + k / (n - 1.0);
        float v = 0.15f;
        if (slab)
        {
          v = x > 0.0 && std::abs(z) < 0.1 ? 1.0f : (z > 0.1 ? 0.15f : 0.0f);
        }
        else if (!faintOnly && std::abs(x) < 0.1 && std::abs(y) < 0.4 && std::abs(z) < 0.4)
        {
          v = 1.0f;
        }
        s[(static_cast<size_t>(k) * n + j) * n + i] = v;
      }
    }
  }
  return image;
}

void ApplyBlockMaterial(vtkVolumeProperty* p)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0.0, 0.0);
  o->AddPoint(0.15, 0.05);
  o->AddPoint(0.5, 0.9);
  o->AddPoint(1.0, 0.9);
  p->SetColor(color);
  p->SetScalarOpacity(o);
  p->SetScalarOpacityUnitDistance(0.05);
  p->SetInterpolationTypeToLinear();
  p->ShadeOff();
}

struct BlockScene
{
  dovrTest::Scene Scene;

  explicit BlockScene(vtkImageData* image)
    : Scene(image, Size, Size)
  {
    ApplyBlockMaterial(this->Scene.Property);
    vtkCamera* camera = this->Scene.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetPosition(0.0, 0.0, 5.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(0.5);
    camera->SetClippingRange(1.0, 10.0);
    vtkDirectionalOcclusionVolumeMapper* m = this->Scene.Mapper;
    m->SetSampleDistance(SliceSpacing);
    m->UseJitteringOff();
    m->SetConeAngle(20.0);
    m->SetLightConeAngle(0.0);
    m->SetShadowingLights(1);
  }

  /// A directional scene light toward `toward` (world), replacing the renderer's.
  vtkLight* SetLight(double x, double y, double z)
  {
    this->Scene.Renderer->RemoveAllLights();
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(x, y, z);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    this->Scene.Renderer->AddLight(light);
    return light;
  }

  dovr::ImageRGBA Render()
  {
    this->Scene.Mapper->CaptureFloatImageOn();
    this->Scene.Window->Render();
    return dovr::FromVTK(this->Scene.Mapper->GetFloatImage());
  }
};

/// Red summed over the rows |y| < 0.35 and the columns of world x in (x0, x1).
double Band(const dovr::ImageRGBA& image, double x0, double x1)
{
  double sum = 0.0;
  for (int y = 0; y < Size; ++y)
  {
    const double wy = -0.5 + (y + 0.5) / Size;
    for (int x = 0; x < Size && std::abs(wy) < 0.35; ++x)
    {
      const double wx = -0.5 + (x + 0.5) / Size;
      if (wx > x0 && wx < x1)
      {
        sum += image.At(x, y)[0];
      }
    }
  }
  return sum;
}

double MaxAbs(const dovr::ImageRGBA& a, const dovr::ImageRGBA& b)
{
  return a.Empty() || b.Empty() ? 1e9 : dovr::Compare(a, b).MaxAbs;
}

std::string Sides(double left, double right)
{
  return "left " + std::to_string(left) + ", right " + std::to_string(right);
}
}

int TestDOLightOcclusion(int, char*[])
{
  int failures = 0;
  auto block = MakeBlock();

  // Lit from +x, then from -x.
  double left = 0, right = 0;
  {
    BlockScene s(block);
    s.SetLight(10.0, 0.0, 0.0);
    const dovr::ImageRGBA plusX = s.Render();
    left = Band(plusX, -0.45, -0.15);
    right = Band(plusX, 0.15, 0.45);
    dovrTest::Check(failures, "light from +x: the -x side is in the block's shadow",
      left < 0.5 * right && s.Scene.Mapper->GetLastRenderStatistics().ShadowingLights == 1,
      Sides(left, right));
    s.SetLight(-10.0, 0.0, 0.0);
    const dovr::ImageRGBA minusX = s.Render();
    const double swappedLeft = Band(minusX, -0.45, -0.15);
    const double swappedRight = Band(minusX, 0.15, 0.45);
    dovrTest::Check(failures, "light from -x: the sides swap",
      swappedRight < 0.5 * swappedLeft && std::abs(swappedLeft - right) < 0.03 * right &&
        std::abs(swappedRight - left) < 0.03 * right,
      Sides(swappedLeft, swappedRight) + " against " + Sides(left, right));

    // Two casting lights, from +x and from -x: each side lit by one of them,
    // the sides alike, each brighter than the side in one light's shadow.
    vtkNew<vtkLight> second;
    second->SetLightTypeToSceneLight();
    second->SetPosition(10.0, 0.0, 0.0);
    second->SetFocalPoint(0.0, 0.0, 0.0);
    s.Scene.Renderer->AddLight(second);
    s.Scene.Mapper->SetShadowingLights(2);
    const dovr::ImageRGBA both = s.Render();
    const double bl = Band(both, -0.45, -0.15), br = Band(both, 0.15, 0.45);
    dovrTest::Check(failures, "two casting lights from either side: both sides lit alike",
      s.Scene.Mapper->GetLastRenderStatistics().ShadowingLights == 2 &&
        std::abs(bl - br) < 0.03 * br && bl > 0.9 * (left + right) && bl > 3.0 * left,
      Sides(bl, br) + " against one light's " + Sides(left, right));
    s.Scene.Renderer->RemoveLight(second);
    s.Scene.Mapper->SetShadowingLights(1);

    // A switched-off light first in the list: nothing changes.
    vtkNew<vtkLight> off;
    off->SetSwitch(false);
    off->SetPosition(0.0, 10.0, 0.0);
    s.Scene.Renderer->GetLights()->InsertItem(0, off);
    const dovr::ImageRGBA withOff = s.Render();
    dovrTest::Check(failures, "a switched-off light changes nothing",
      MaxAbs(withOff, minusX) == 0.0, "max difference " + std::to_string(MaxAbs(withOff, minusX)));
  }

  // Material clipped away or cropped casts no shadow: with everything behind
  // the front layer z > 0.42 removed (the block included), the picture is
  // that of the faint material alone, removed alike.
  {
    BlockScene s(block);
    BlockScene faint(MakeBlock(false, true));
    s.SetLight(10.0, 0.0, 0.0);
    faint.SetLight(10.0, 0.0, 0.0);
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.0, 0.0, 0.42);
    plane->SetNormal(0.0, 0.0, 1.0);
    for (BlockScene* scene : { &s, &faint })
    {
      scene->Scene.Mapper->AddClippingPlane(plane);
    }
    const dovr::ImageRGBA clipped = s.Render();
    const dovr::ImageRGBA clippedFaint = faint.Render();
    dovrTest::Check(failures, "clipped away, the block casts no shadow",
      MaxAbs(clipped, clippedFaint) < 1e-5 && Band(clipped, 0.15, 0.45) > 0.0,
      "max difference " + std::to_string(MaxAbs(clipped, clippedFaint)));
    for (BlockScene* scene : { &s, &faint })
    {
      vtkDirectionalOcclusionVolumeMapper* m = scene->Scene.Mapper;
      m->RemoveAllClippingPlanes();
      m->CroppingOn();
      m->SetCroppingRegionPlanes(-1.0, 1.0, -1.0, 1.0, 0.42, 1.0);
      m->SetCroppingRegionFlagsToSubVolume();
    }
    const dovr::ImageRGBA cropped = s.Render();
    const dovr::ImageRGBA croppedFaint = faint.Render();
    dovrTest::Check(failures, "cropped away, the block casts no shadow",
      MaxAbs(cropped, croppedFaint) < 1e-5 && Band(cropped, 0.15, 0.45) > 0.0,
      "max difference " + std::to_string(MaxAbs(cropped, croppedFaint)));
  }

  // Bricks and empty-space skipping leave the picture as it is (a block of
  // 72^3 floats: 1.4 MiB, over a 1 MiB brick limit).
  {
    BlockScene s(MakeBlock(false, false, 72));
    s.SetLight(10.0, 0.0, 3.0);
    const dovr::ImageRGBA whole = s.Render();
    s.Scene.Mapper->SetBrickMemoryLimit(1); // MiB: a grid of bricks
    const dovr::ImageRGBA bricked = s.Render();
    const int bricks = s.Scene.Mapper->GetLastRenderStatistics().Bricks;
    s.Scene.Mapper->SetBrickMemoryLimit(512);
    s.Scene.Mapper->EmptySpaceSkippingOff();
    const dovr::ImageRGBA unskipped = s.Render();
    dovrTest::Check(failures, "bricks and empty-space skipping change nothing",
      bricks > 1 && MaxAbs(bricked, whole) < 1e-4 && MaxAbs(unskipped, whole) < 1e-4,
      std::to_string(bricks) + " bricks: " + std::to_string(MaxAbs(bricked, whole)) +
        "; skipping off: " + std::to_string(MaxAbs(unskipped, whole)));
  }

  // A light fixed in the scene keeps its volume while nothing it depends on
  // changes; a transfer-function change fills it again.
  {
    BlockScene s(block);
    s.SetLight(10.0, 0.0, 3.0);
    s.Render();
    const int first = s.Scene.Mapper->GetLastRenderStatistics().LightLayers;
    s.Scene.Renderer->GetActiveCamera()->Azimuth(20.0);
    s.Render();
    const int again = s.Scene.Mapper->GetLastRenderStatistics().LightLayers;
    s.Scene.Property->GetScalarOpacity()->AddPoint(0.3, 0.2);
    const dovr::ImageRGBA eight = s.Render();
    const int changed = s.Scene.Mapper->GetLastRenderStatistics().LightLayers;
    dovrTest::Check(failures, "a scene light's volume is filled once, again after a change",
      first > 0 && again == 0 && changed == first,
      "layers " + std::to_string(first) + ", then " + std::to_string(again) + ", then " +
        std::to_string(changed));
    // 16 directions and back to 8 (four line-state targets, then two), in a
    // cone of 20 degrees: the picture of 8 again.
    s.Scene.Mapper->SetLightConeAngle(20.0);
    const dovr::ImageRGBA eightSoft = s.Render();
    s.Scene.Mapper->SetLightDirections(16);
    const dovr::ImageRGBA sixteen = s.Render();
    s.Scene.Mapper->SetLightDirections(8);
    const dovr::ImageRGBA back = s.Render();
    dovrTest::Check(failures, "16 light directions, then 8 again: the picture of 8",
      MaxAbs(back, eightSoft) < 1e-6 && MaxAbs(sixteen, eightSoft) > 1e-4 &&
        MaxAbs(eightSoft, eight) > 1e-4,
      "max difference " + std::to_string(MaxAbs(back, eightSoft)) + ", 16 against 8 " +
        std::to_string(MaxAbs(sixteen, eightSoft)));
  }

  // Components, a 2D transfer function and early ray termination with a
  // casting light: the block's shadow stays where it is.
  {
    BlockScene s(block);
    s.SetLight(10.0, 0.0, 0.0);
    const dovr::ImageRGBA oneD = s.Render();
    // The 1D functions as a 2D one (the same at every gradient magnitude).
    double range[2];
    block->GetScalarRange(range);
    const int columns = 256, rows = 4;
    vtkNew<vtkImageData> function;
    function->SetDimensions(columns, rows, 1);
    function->AllocateScalars(VTK_FLOAT, 4);
    vtkPiecewiseFunction* opacity = s.Scene.Property->GetScalarOpacity();
    for (int y = 0; y < rows; ++y)
    {
      for (int x = 0; x < columns; ++x)
      {
        const double v = range[0] + x / (columns - 1.0) * (range[1] - range[0]);
        const float rgba[4] = { 1.0f, 1.0f, 1.0f, static_cast<float>(opacity->GetValue(v)) };
        for (int c = 0; c < 4; ++c)
        {
          function->GetPointData()->GetScalars()->SetComponent(y * columns + x, c, rgba[c]);
        }
      }
    }
    s.Scene.Property->SetTransferFunction2D(function);
    s.Scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    const dovr::ImageRGBA twoD = s.Render();
    s.Scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
    s.Scene.Mapper->EarlyRayTerminationOff();
    const dovr::ImageRGBA unterminated = s.Render();
    const double rmse2D = dovr::Compare(twoD, oneD).RMSE;
    dovrTest::Check(failures, "a 2D transfer function: the same shadow",
      rmse2D < 0.01 && Band(twoD, -0.45, -0.15) < 0.5 * Band(twoD, 0.15, 0.45),
      "RMSE against 1D " + std::to_string(rmse2D));
    dovrTest::Check(failures, "early ray termination off: the same picture",
      MaxAbs(unterminated, oneD) < 3e-3,
      "max difference " + std::to_string(MaxAbs(unterminated, oneD)));

    // Two independent components: faint material in one, the block in the other.
    auto faintPart = MakeBlock(false, true);
    auto blockPart = MakeBlock();
    float* b = static_cast<float*>(blockPart->GetScalarPointer());
    for (vtkIdType i = 0; i < blockPart->GetNumberOfPoints(); ++i)
    {
      b[i] = b[i] > 0.5f ? 1.0f : 0.0f;
    }
    auto two = dovrTest::Interleave({ faintPart, blockPart }, VTK_FLOAT);
    BlockScene c(two);
    for (int k = 0; k < 2; ++k)
    {
      vtkNew<vtkColorTransferFunction> color;
      color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
      color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
      vtkNew<vtkPiecewiseFunction> o;
      o->AddPoint(0.0, 0.0);
      o->AddPoint(k == 0 ? 0.15 : 0.5, k == 0 ? 0.05 : 0.9);
      o->AddPoint(1.0, k == 0 ? 0.05 : 0.9);
      c.Scene.Property->SetColor(k, color);
      c.Scene.Property->SetScalarOpacity(k, o);
      c.Scene.Property->SetScalarOpacityUnitDistance(k, 0.05);
    }
    c.Scene.Property->IndependentComponentsOn();
    c.SetLight(10.0, 0.0, 0.0);
    const dovr::ImageRGBA components = c.Render();
    const double cl = Band(components, -0.45, -0.15), cr = Band(components, 0.15, 0.45);
    dovrTest::Check(failures, "two components: one's block shadows the other's material",
      cl < 0.5 * cr && c.Scene.Mapper->GetLastRenderStatistics().ShadowingLights == 1,
      Sides(cl, cr));
  }

  // The casting headlight is the eye cone's picture, Shade off and on.
  {
    BlockScene s(block);
    for (bool shade : { false, true })
    {
      s.Scene.Property->SetShade(shade);
      s.Scene.Renderer->RemoveAllLights(); // the automatic headlight
      s.Scene.Mapper->SetShadowingLights(0);
      const dovr::ImageRGBA eye = s.Render();
      s.Scene.Mapper->SetShadowingLights(1);
      const dovr::ImageRGBA headlight = s.Render();
      dovrTest::Check(failures,
        shade ? "casting headlight = eye cone (Shade on)" : "casting headlight = eye cone",
        MaxAbs(eye, headlight) == 0.0 && s.Scene.Mapper->GetLastRenderStatistics().LightLayers == 0,
        "max difference " + std::to_string(MaxAbs(eye, headlight)));
    }
  }

  // A light behind a slab (x > 0 at |z| < 0.1) darkens the faint material
  // in front of it; lit from the front, that side is the brighter.
  {
    auto slab = MakeBlock(true);
    BlockScene s(slab);
    s.SetLight(0.0, 0.0, -10.0);
    const dovr::ImageRGBA behind = s.Render();
    const double shadowed = Band(behind, 0.15, 0.45), open = Band(behind, -0.45, -0.15);
    s.SetLight(0.0, 0.0, 10.0);
    const dovr::ImageRGBA front = s.Render();
    const double litSlab = Band(front, 0.15, 0.45), litOpen = Band(front, -0.45, -0.15);
    dovrTest::Check(failures, "a light behind a slab darkens what is in front of it",
      shadowed < 0.3 * open && litSlab > litOpen,
      "behind: " + Sides(open, shadowed) + "; in front: " + Sides(litOpen, litSlab));
  }

  // Turning the volume and its light together about the view axis turns
  // the picture (90 degrees: pixels map to pixels).
  {
    BlockScene s(block);
    s.Scene.Mapper->SetLightConeAngle(15.0);
    s.SetLight(3.0, 1.0, 4.0);
    const dovr::ImageRGBA before = s.Render();
    s.Scene.Volume->RotateZ(90.0);
    s.SetLight(-1.0, 3.0, 4.0); // (3, 1, 4) turned 90 degrees about +z
    const dovr::ImageRGBA after = s.Render();
    double worst = 0.0, sum = 0.0;
    for (int y = 0; y < Size; ++y)
    {
      for (int x = 0; x < Size; ++x)
      {
        // Counterclockwise as seen from the camera (on +z).
        const float* a = before.At(x, y);
        const float* b = after.At(Size - 1 - y, x);
        const double d = std::abs(double(a[0]) - double(b[0]));
        worst = std::max(worst, d);
        sum += d * d;
      }
    }
    const double rmse = std::sqrt(sum / (Size * Size));
    const double mean = Band(before, -0.5, 0.5) / (Size * 0.7 * Size);
    dovrTest::Check(failures, "volume and light turned together: the picture turned",
      rmse < 0.01 && mean > 0.05,
      "RMSE " + std::to_string(rmse) + ", largest " + std::to_string(worst));
  }

  // A second volume's block shadows the first volume's faint material.
  {
    auto faint = MakeBlock();
    auto walls = MakeBlock();
    float* f = static_cast<float*>(faint->GetScalarPointer());
    float* w = static_cast<float*>(walls->GetScalarPointer());
    for (vtkIdType i = 0; i < faint->GetNumberOfPoints(); ++i)
    {
      f[i] = f[i] > 0.5f ? 0.15f : f[i]; // faint only
      w[i] = w[i] > 0.5f ? 1.0f : 0.0f;  // the block only
    }
    BlockScene shape(faint); // its camera, material and mapper settings
    vtkNew<vtkDirectionalOcclusionMultiVolume> multi;
    vtkDirectionalOcclusionVolumeMapper* m = shape.Scene.Mapper;
    multi->SetMapper(m);
    m->SetInputDataObject(0, faint);
    m->SetInputDataObject(1, walls);
    vtkNew<vtkVolume> first, second;
    first->SetProperty(shape.Scene.Property);
    second->SetProperty(shape.Scene.Property);
    multi->SetVolume(first, 0);
    multi->SetVolume(second, 1);
    shape.Scene.Renderer->RemoveVolume(shape.Scene.Volume);
    shape.Scene.Renderer->AddVolume(multi);
    shape.SetLight(10.0, 0.0, 0.0);
    m->CaptureFloatImageOn();
    shape.Scene.Window->Render();
    const dovr::ImageRGBA image = dovr::FromVTK(m->GetFloatImage());
    const double ml = Band(image, -0.45, -0.15), mr = Band(image, 0.15, 0.45);
    dovrTest::Check(failures, "multi-volume: the second volume's block shadows the first",
      ml < 0.5 * mr && std::abs(ml - left) < 0.1 * right,
      Sides(ml, mr) + " against one volume's " + Sides(left, right));
    shape.Scene.Renderer->RemoveVolume(multi);
    shape.Scene.Renderer->AddVolume(shape.Scene.Volume);
  }

  // Against the reference: a light along the view (through its own volume,
  // not the eye cone's), 45 degrees from it in front and behind, soft (cone
  // 20) shadows; a finer visibility volume comes closer.
  for (double x : { 0.0, 1.0, -1.0 })
  {
    const double z = x == 0.0 ? 1.0 : x;
    BlockScene s(block);
    s.Scene.Mapper->SetLightConeAngle(20.0);
    s.SetLight(std::abs(x), 0.0, z);
    dovr::ReferenceSettings settings;
    settings.ConeAngle = 20.0;
    settings.ShadowingLights = 1;
    settings.LightConeAngle = 20.0;
    settings.Directions = 32;
    settings.ViewStep = SliceSpacing / 2;
    settings.ShadowStep = SliceSpacing / 2;
    std::string error;
    const dovr::ImageRGBA reference = dovr::RenderReferenceCached(
      s.Scene.Renderer, s.Scene.Volume, Size, Size, settings, "reference-cache", &error);
    if (reference.Empty())
    {
      return dovrTest::Fail("no reference: " + error);
    }
    double rmse[2];
    for (int fine = 0; fine < 2; ++fine)
    {
      s.Scene.Mapper->SetLightVolumeSampleDistance(fine ? 0.5 : 1.0);
      s.Scene.Mapper->SetLightDirections(fine ? 16 : 8);
      rmse[fine] = dovr::Compare(s.Render(), reference).RMSE;
    }
    dovrTest::Check(failures,
      x == 0.0 ? "light along the view: GPU = reference, closer when finer"
               : (z > 0 ? "light 45 degrees in front: GPU = reference, closer when finer"
                        : "light 45 degrees behind: GPU = reference, closer when finer"),
      rmse[0] < 0.04 && rmse[1] < 0.015 && rmse[1] < 0.8 * rmse[0],
      "RMSE " + std::to_string(rmse[0]) + ", half-voxel volume and 16 directions " +
        std::to_string(rmse[1]));
  }

  // Lights over the whole sphere: the 26 directions of the cube's faces,
  // edges and corners (exactly perpendicular to the view among them, and
  // exactly opposite it), Shade on so that every light also shades.
  {
    BlockScene s(block);
    s.Scene.Property->ShadeOn();
    s.Scene.Mapper->SetLightConeAngle(20.0);
    s.Scene.Renderer->RemoveAllLights();
    const dovr::ImageRGBA eye = s.Render(); // the headlight's picture
    const double eyeMean = Band(eye, -0.5, 0.5);
    int bad = 0;
    std::string worst;
    for (int dx = -1; dx <= 1; ++dx)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dz = -1; dz <= 1; ++dz)
        {
          if (dx == 0 && dy == 0 && dz == 0)
          {
            continue;
          }
          s.SetLight(10.0 * dx, 10.0 * dy, 10.0 * dz);
          const dovr::ImageRGBA image = s.Render();
          bool finite = true;
          double variation = 0.0, eyeVariation = 0.0;
          for (int y = 0; y < Size; ++y)
          {
            for (int x = 0; x < Size; ++x)
            {
              const float* p = image.At(x, y);
              finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]) &&
                std::isfinite(p[2]) && std::isfinite(p[3]);
              if (y > 0)
              {
                variation += std::abs(double(p[0]) - double(image.At(x, y - 1)[0]));
                eyeVariation += std::abs(double(eye.At(x, y)[0]) - double(eye.At(x, y - 1)[0]));
              }
            }
          }
          const double mean = Band(image, -0.5, 0.5);
          // Not black: at least the ambient term's share of the headlight's
          // picture; not banded: rows vary no more than a few times the
          // headlight picture's rows do.
          const bool good = finite && mean > 0.05 * eyeMean && variation < 4.0 * eyeVariation;
          if (!good)
          {
            ++bad;
            worst += " (" + std::to_string(dx) + "," + std::to_string(dy) + "," +
              std::to_string(dz) + "): mean " + std::to_string(mean) + " variation " +
              std::to_string(variation) + " vs " + std::to_string(eyeVariation) +
              (finite ? "" : " NaN");
          }
        }
      }
    }
    dovrTest::Check(failures, "lights from 26 directions: finite, lit, not banded", bad == 0,
      std::to_string(bad) + " bad:" + worst);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
