// The renderer's lights in Shade, as vtkGPUVolumeRayCastMapper takes them
// (docs/shading.md), on a soft ball under a parallel camera, occlusion off:
// - a positional light on the viewer's right lights the right half more;
// - a spot light's cone: outside it a sample gets the ambient term only;
// - a light's specular colour tints only the specular term;
// - TwoSidedLighting off: the same material with its scalars inverted (the
//   gradient, so the normal, points the other way) turns dark, while with
//   TwoSidedLighting on it looks as before; ComputeNormalFromOpacity takes the
//   normal from the opacity, the same in both, and brings the picture back;
// - the GPU path agrees with the reference renderer (Accuracy/) under a
//   positional spot light with attenuation, one-sided, normals from opacity.
#include "dovrTestScene.h"

#include "dovrImageMetrics.h"
#include "dovrReferenceRenderer.h"

#include "vtkLight.h"
#include "vtkMath.h"

#include <cmath>

namespace
{
constexpr int Size = 48;
constexpr double Background = 0.1; // red channel of dovrTest::Scene's background

// Mean of channel c over the pixels with x (columns) in [x0, x1) and y in [y0, y1).
double MeanOf(const std::vector<float>& rgb, int c, int x0, int x1, int y0, int y1)
{
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      sum += rgb[3 * (static_cast<size_t>(y) * Size + x) + c];
    }
  }
  return sum / ((x1 - x0) * (y1 - y0));
}

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double d = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    d = std::max(d, std::abs(double(a[i]) - double(b[i])));
  }
  return a.size() == b.size() ? d : 1e9;
}

// The ball's scalars inverted, v -> 1 - v (its opacity function mirrored to match).
vtkSmartPointer<vtkImageData> Inverted(vtkImageData* image)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(image);
  vtkDataArray* s = out->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    s->SetComponent(i, 0, 1.0 - s->GetComponent(i, 0));
  }
  return out;
}

// White, opacity 0.3 per 0.05 at value `at`, 0 at the other end of [0, 1].
void ApplyMaterial(vtkVolumeProperty* p, bool inverted)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0.0, inverted ? 0.3 : 0.0);
  o->AddPoint(1.0, inverted ? 0.0 : 0.3);
  p->SetColor(color);
  p->SetScalarOpacity(o);
  p->SetScalarOpacityUnitDistance(0.05);
  p->SetInterpolationTypeToLinear();
  p->ShadeOn();
  p->SetAmbient(0.1);
  p->SetDiffuse(0.8);
  p->SetSpecular(0.3);
  p->SetSpecularPower(10.0);
}

struct LightScene
{
  dovrTest::Scene Scene;
  double Center[3] = { 0, 0, 0 };
  double Right[3] = { 0, 0, 0 };  // world direction of the viewer's right
  double Toward[3] = { 0, 0, 0 }; // world direction toward the viewer

  LightScene(vtkImageData* image, bool inverted)
    : Scene(image, Size, Size)
  {
    ApplyMaterial(this->Scene.Property, inverted);
    this->Scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
    this->Scene.FrontView(1.0);
    this->Scene.Mapper->DirectionalOcclusionOff();
    this->Scene.Mapper->UseJitteringOff();
    this->Scene.Mapper->PreIntegrationOff();
    image->GetCenter(this->Center);
    vtkCamera* camera = this->Scene.Renderer->GetActiveCamera();
    double forward[3];
    camera->GetDirectionOfProjection(forward);
    vtkMath::Cross(forward, camera->GetViewUp(), this->Right);
    vtkMath::Normalize(this->Right);
    for (int c = 0; c < 3; ++c)
    {
      this->Toward[c] = -forward[c];
    }
  }

  /// A positional scene light at Center + a * Right + b * Toward (world),
  /// aimed at Center, replacing the renderer's lights.
  vtkLight* SetLight(double a, double b, double cone = 180.0)
  {
    this->Scene.Renderer->RemoveAllLights();
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(cone);
    light->SetPosition(this->Center[0] + a * this->Right[0] + b * this->Toward[0],
      this->Center[1] + a * this->Right[1] + b * this->Toward[1],
      this->Center[2] + a * this->Right[2] + b * this->Toward[2]);
    light->SetFocalPoint(this->Center);
    this->Scene.Renderer->AddLight(light);
    return light;
  }
};

constexpr double SliceSpacing = 0.5 / 31; // half a voxel of dovrTest::MakeBall(32)

/// The GPU path's float image of s, slices half a voxel apart.
dovr::ImageRGBA RenderFloat(LightScene& s)
{
  s.Scene.Mapper->SetSampleDistance(SliceSpacing);
  s.Scene.Mapper->CaptureFloatImageOn();
  s.Scene.Window->Render();
  return dovr::FromVTK(s.Scene.Mapper->GetFloatImage());
}

/// The reference's image of s (occlusion off, steps of a quarter slice).
dovr::ImageRGBA RenderReference(LightScene& s, std::string& error)
{
  dovr::ReferenceSettings settings;
  settings.Occlusion = false;
  settings.ViewStep = SliceSpacing / 4;
  return dovr::RenderReferenceCached(
    s.Scene.Renderer, s.Scene.Volume, Size, Size, settings, "reference-cache", &error);
}
}

int TestDOLights(int, char*[])
{
  int failures = 0;
  auto ball = dovrTest::MakeBall(32);
  auto inverted = Inverted(ball);

  // A positional light on the right.
  {
    LightScene s(ball, false);
    s.SetLight(3.0, 0.0);
    const std::vector<float> lit = s.Scene.RenderRGB();
    const double left = MeanOf(lit, 0, 0, Size / 2, 0, Size) - Background;
    const double right = MeanOf(lit, 0, Size / 2, Size, 0, Size) - Background;
    dovrTest::Check(failures, "a light on the right lights the right half more", right > 2.0 * left,
      "left " + std::to_string(left) + ", right " + std::to_string(right));

    // Its specular colour tints the specular term only: red specular, white
    // diffuse; green and blue equal the render without specular.
    s.Scene.Property->SetSpecular(0.0);
    s.Scene.Property->SetSpecular(1.0);
    vtkLight* light = s.SetLight(0.5, 3.0);
    light->SetSpecularColor(1.0, 0.0, 0.0);
    const std::vector<float> redSpecular = s.Scene.RenderRGB();
    s.Scene.Property->SetSpecular(0.0);
    const std::vector<float> plainFront = s.Scene.RenderRGB();
    double greenBlue = 0.0, red = 0.0;
    for (size_t i = 0; i < plainFront.size(); i += 3)
    {
      greenBlue = std::max({ greenBlue, std::abs(double(redSpecular[i + 1] - plainFront[i + 1])),
        std::abs(double(redSpecular[i + 2] - plainFront[i + 2])) });
      red = std::max(red, double(redSpecular[i] - plainFront[i]));
    }
    dovrTest::Check(failures, "a red specular colour adds to red only",
      greenBlue < 2.0 / 255.0 && red > 0.05,
      "green/blue change " + std::to_string(greenBlue) + ", red gain " + std::to_string(red));
  }

  // A spot light 3 units in front whose 5-degree cone (radius 0.26 there) is
  // aimed 0.35 above the ball's centre: the band below the centre is outside.
  {
    LightScene s(ball, false);
    s.Scene.Property->SetAmbient(0.8); // so that the ambient-only band shows
    vtkLight* light = s.SetLight(0.0, 3.0, 5.0);
    double focal[3];
    vtkCamera* camera = s.Scene.Renderer->GetActiveCamera();
    const double* up = camera->GetViewUp();
    for (int c = 0; c < 3; ++c)
    {
      focal[c] = s.Center[c] + 0.35 * up[c];
    }
    light->SetFocalPoint(focal);
    const std::vector<float> spot = s.Scene.RenderRGB();
    s.Scene.Property->SetDiffuse(0.0);
    s.Scene.Property->SetSpecular(0.0);
    const std::vector<float> ambient = s.Scene.RenderRGB();
    // Rows are bottom up; both bands are inside the ball's disk.
    const int x0 = Size / 2 - 5, x1 = Size / 2 + 5;
    const double lowerLit = MeanOf(spot, 0, x0, x1, Size / 2 - 10, Size / 2 - 4);
    const double lowerAmbient = MeanOf(ambient, 0, x0, x1, Size / 2 - 10, Size / 2 - 4);
    const double upperLit = MeanOf(spot, 0, x0, x1, Size / 2 + 4, Size / 2 + 10);
    const double upperAmbient = MeanOf(ambient, 0, x0, x1, Size / 2 + 4, Size / 2 + 10);
    dovrTest::Check(failures, "outside the spot's cone only the ambient term",
      std::abs(lowerLit - lowerAmbient) < 1e-3 && lowerAmbient > Background + 0.01,
      "lower band " + std::to_string(lowerLit) + " vs ambient " + std::to_string(lowerAmbient));
    dovrTest::Check(failures, "inside the spot's cone lit", upperLit > upperAmbient + 0.05,
      "upper band " + std::to_string(upperLit) + " vs ambient " + std::to_string(upperAmbient));
  }

  // Two-sided lighting and normals from the opacity, under the headlight.
  {
    LightScene original(ball, false);
    const std::vector<float> twoSided = original.Scene.RenderRGB();
    LightScene flipped(inverted, true);
    const std::vector<float> flippedTwoSided = flipped.Scene.RenderRGB();
    dovrTest::Check(failures, "two-sided: inverted scalars look the same",
      MaxDifference(twoSided, flippedTwoSided) < 4.0 / 255.0,
      "max difference " + std::to_string(MaxDifference(twoSided, flippedTwoSided)));
    flipped.Scene.Renderer->TwoSidedLightingOff();
    const std::vector<float> flippedOneSided = flipped.Scene.RenderRGB();
    const double before = MeanOf(twoSided, 0, 0, Size, 0, Size) - Background;
    const double after = MeanOf(flippedOneSided, 0, 0, Size, 0, Size) - Background;
    dovrTest::Check(failures, "one-sided: inward normals turn the ball dark", after < 0.4 * before,
      "mean " + std::to_string(after) + " against " + std::to_string(before));
    original.Scene.Renderer->TwoSidedLightingOff();
    original.Scene.Mapper->ComputeNormalFromOpacityOn();
    flipped.Scene.Mapper->ComputeNormalFromOpacityOn();
    const std::vector<float> a = original.Scene.RenderRGB();
    const std::vector<float> b = flipped.Scene.RenderRGB();
    const double mean = MeanOf(b, 0, 0, Size, 0, Size) - Background;
    dovrTest::Check(failures, "normals from opacity: the same for both scalars",
      MaxDifference(a, b) < 2.0 / 255.0 && mean > 0.8 * before,
      "max difference " + std::to_string(MaxDifference(a, b)) + ", mean " + std::to_string(mean));
  }

  // Against the reference: a directional scene light, then a positional spot
  // light with attenuation, one-sided, normals from the opacity.
  for (bool everything : { false, true })
  {
    LightScene s(ball, false);
    vtkLight* light = s.SetLight(1.5, 2.0, everything ? 40.0 : 180.0);
    light->SetPositional(everything);
    if (everything)
    {
      light->SetAttenuationValues(0.5, 0.3, 0.1);
      light->SetExponent(2.0);
      s.Scene.Renderer->TwoSidedLightingOff();
      s.Scene.Mapper->ComputeNormalFromOpacityOn();
    }
    std::string error;
    const dovr::ImageRGBA gpu = RenderFloat(s);
    const dovr::ImageRGBA reference = RenderReference(s, error);
    if (reference.Empty())
    {
      return dovrTest::Fail("no reference: " + error);
    }
    const double rmse = dovr::Compare(gpu, reference).RMSE;
    dovrTest::Check(failures,
      everything ? "spot light, attenuation, one-sided, normals from opacity: GPU = reference"
                 : "directional scene light: GPU = reference",
      rmse < 0.005, "RMSE " + std::to_string(rmse));
  }
  // VTK's default lighting: the renderer's one headlight lights from the
  // camera's position (a point light), which a close perspective camera
  // shows; the reference does the same.
  {
    LightScene s(ball, false);
    vtkCamera* camera = s.Scene.Renderer->GetActiveCamera();
    camera->ParallelProjectionOff();
    camera->SetViewAngle(60.0);
    s.Scene.Renderer->ResetCamera();
    camera->Dolly(1.6);
    s.Scene.Renderer->ResetCameraClippingRange();
    s.Scene.Property->SetSpecular(0.6);
    std::string error;
    const dovr::ImageRGBA gpu = RenderFloat(s);
    const dovr::ImageRGBA reference = RenderReference(s, error);
    if (reference.Empty())
    {
      return dovrTest::Fail("no reference: " + error);
    }
    // The same light as a directional one (a second, black light makes the
    // lighting VTK's general case) must give another picture.
    vtkNew<vtkLight> black;
    black->SetIntensity(0.0);
    s.Scene.Renderer->AddLight(black);
    const dovr::ImageRGBA directional = RenderFloat(s);
    const double rmse = dovr::Compare(gpu, reference).RMSE;
    const double change = dovr::Compare(gpu, directional).RMSE;
    dovrTest::Check(failures, "one headlight, perspective: a point at the camera, GPU = reference",
      rmse < 0.005 && change > 4.0 * rmse,
      "RMSE " + std::to_string(rmse) + ", against it as directional " + std::to_string(change));
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
