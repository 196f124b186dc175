// RenderToImage, as vtkGPUVolumeRayCastMapper has it, on an opaque ball
// (surface at r = 0.35) in a box [-0.5, 0.5]^3, in an odd-sized window:
// - GetColorImage / GetDepthImage before any such render, or with nullptr,
//   are errors that leave the image alone;
// - with RenderToImage on the window keeps its background, and no OpenGL
//   error is left;
// - the images have the viewport's extent, origin 0, spacing 1; the colour
//   image (4 unsigned chars) is the on-screen picture over a white
//   background, alpha the float capture's opacity; occlusion on and off;
// - the depth image holds the window depth of the ball's surface where a
//   ray meets it (against the analytic sphere and VTK's mapper's depth
//   image), 1 elsewhere; ClampDepthToBackface fills the rest of the box's
//   projection, where VTK's does, and changes no pixel of the ball;
// - directional occlusion does not move the depth; DepthImageScalarType
//   unsigned char / short scale it to their range; another type is refused.
#include "dovrTestScene.h"

#include "vtkMatrix4x4.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkUnsignedCharArray.h"

#include <array>

namespace
{
int failures = 0;

void Check(const char* what, bool ok, const std::string& detail)
{
  dovrTest::Check(failures, what, ok, detail);
}

using dovrTest::Number;

std::vector<double> Values(vtkImageData* image, int component = 0)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  std::vector<double> out;
  if (!a)
  {
    return out;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    out.push_back(a->GetComponent(i, component));
  }
  return out;
}

// The eye distance of window depth d for the camera's clipping range.
double EyeDistance(double d, const double range[2])
{
  const double n = range[0], f = range[1];
  return 2.0 * f * n / ((f + n) - (2.0 * d - 1.0) * (f - n));
}

// Per pixel, the window depth where the ray meets the sphere of radius r
// about the origin, 2 where it misses.
std::vector<double> SphereDepths(vtkRenderer* ren, int width, int height, double r)
{
  vtkMatrix4x4* m = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    ren->GetTiledAspectRatio(), -1.0, 1.0);
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(m, inverse);
  std::vector<double> depths;
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double x = 2.0 * (i + 0.5) / width - 1.0, y = 2.0 * (j + 0.5) / height - 1.0;
      double a[4] = { x, y, -1.0, 1.0 }, b[4] = { x, y, 1.0, 1.0 };
      inverse->MultiplyPoint(a, a);
      inverse->MultiplyPoint(b, b);
      double d[3], o[3];
      for (int c = 0; c < 3; ++c)
      {
        o[c] = a[c] / a[3];
        d[c] = b[c] / b[3] - o[c];
      }
      // |o + t d| = r
      const double qa = vtkMath::Dot(d, d), qb = 2.0 * vtkMath::Dot(o, d),
                   qc = vtkMath::Dot(o, o) - r * r;
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc < 0.0)
      {
        depths.push_back(2.0);
        continue;
      }
      const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
      double p[4] = { o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2], 1.0 };
      m->MultiplyPoint(p, p);
      depths.push_back(0.5 * p[2] / p[3] + 0.5);
    }
  }
  return depths;
}
}

int TestDORenderToImage(int, char*[])
{
  const int width = 101, height = 87;
  auto ball = dovrTest::MakeBall(48);
  dovrTest::Scene scene(ball, width, height);
  vtkDirectionalOcclusionVolumeMapper* m = scene.Mapper;
  m->UseJitteringOff();
  const double sampleDistance = 1.0 / 47.0;
  m->SetSampleDistance(sampleDistance);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.9, 0.5, 0.2);
  color->AddRGBPoint(1.0, 0.3, 0.6, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.5, 0.0);
  opacity->AddPoint(1.0, 0.8);
  scene.Property->SetColor(color);
  scene.Property->SetScalarOpacity(opacity);
  scene.Property->SetScalarOpacityUnitDistance(0.05);
  scene.Property->SetInterpolationTypeToLinear();
  scene.Property->ShadeOn();
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.3, -1.0, 0.4);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.Renderer->ResetCamera();
  camera->Zoom(1.2);
  scene.Renderer->ResetCameraClippingRange();

  // Errors before any RenderToImage render, and with nullptr.
  {
    dovrTest::ErrorCatcher errors(m);
    vtkNew<vtkImageData> image;
    image->SetDimensions(3, 3, 1);
    m->GetColorImage(image);
    m->GetDepthImage(image);
    m->GetColorImage(nullptr);
    m->GetDepthImage(nullptr);
    Check("images before a RenderToImage render, and nullptr, are errors", errors.Count == 4,
      std::to_string(errors.Count) + " errors, last \"" + errors.Last + "\"");
    Check("the image is left alone", image->GetDimensions()[0] == 3, "");
    m->SetDepthImageScalarType(VTK_DOUBLE);
    Check("a depth image type other than float, unsigned char or short is refused",
      errors.Count == 5 && m->GetDepthImageScalarType() == VTK_FLOAT,
      "type " + std::to_string(m->GetDepthImageScalarType()));
  }

  // The on-screen pictures over white, and the float capture's opacity.
  scene.Renderer->SetBackground(1.0, 1.0, 1.0);
  const std::vector<float> onScreenOccluded = scene.RenderRGB();
  const std::vector<float> floatOccluded = scene.RenderFloat();
  m->CaptureFloatImageOff();
  m->DirectionalOcclusionOff();
  const std::vector<float> onScreen = scene.RenderRGB();

  // RenderToImage: the window keeps its background.
  const double background[3] = { 0.2, 0.3, 0.4 };
  scene.Renderer->SetBackground(background[0], background[1], background[2]);
  m->RenderToImageOn();
  const std::vector<float> window = scene.RenderRGB();
  double offBackground = 0.0;
  for (size_t i = 0; i < window.size(); ++i)
  {
    offBackground = std::max(offBackground, std::abs(window[i] - background[i % 3]));
  }
  Check("RenderToImage draws nothing into the window", offBackground < 1.5 / 255.0,
    "largest difference from the background " + Number(offBackground));
  Check("no OpenGL error", dovrTest::CountGLErrors(scene.Window) == 0, "");

  vtkNew<vtkImageData> colorImage, depthImage;
  m->GetColorImage(colorImage);
  m->GetDepthImage(depthImage);
  const int* cd = colorImage->GetDimensions();
  const int* dd = depthImage->GetDimensions();
  const double* origin = depthImage->GetOrigin();
  const double* spacing = depthImage->GetSpacing();
  Check("the images have the viewport's extent, origin 0 and spacing 1",
    cd[0] == width && cd[1] == height && cd[2] == 1 && dd[0] == width && dd[1] == height &&
      dd[2] == 1 && colorImage->GetExtent()[0] == 0 && origin[0] == 0.0 && origin[1] == 0.0 &&
      spacing[0] == 1.0 && spacing[1] == 1.0,
    std::to_string(cd[0]) + "x" + std::to_string(cd[1]) + ", " + std::to_string(dd[0]) + "x" +
      std::to_string(dd[1]));
  Check("the colour image is RGBA unsigned char, the depth image one float",
    colorImage->GetScalarType() == VTK_UNSIGNED_CHAR &&
      colorImage->GetNumberOfScalarComponents() == 4 && depthImage->GetScalarType() == VTK_FLOAT &&
      depthImage->GetNumberOfScalarComponents() == 1,
    std::string(colorImage->GetScalarTypeAsString()) + ", " + depthImage->GetScalarTypeAsString());

  auto rgbOf = [](vtkImageData* image)
  {
    std::vector<float> rgb;
    vtkDataArray* a = image->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        rgb.push_back(static_cast<float>(a->GetComponent(i, c) / 255.0));
      }
    }
    return rgb;
  };
  const std::vector<float> imageRGB = rgbOf(colorImage);
  Check("the colour image is the on-screen picture over white",
    dovrTest::MaxDifference(imageRGB, onScreen) < 2.5 / 255.0,
    "largest difference " + Number(dovrTest::MaxDifference(imageRGB, onScreen)) + ", RMSE " +
      Number(dovrTest::RMSE(imageRGB, onScreen)));
  const std::vector<double> depths = Values(depthImage);

  // Occlusion on: the colour follows, the depth does not move.
  m->DirectionalOcclusionOn();
  scene.Window->Render();
  vtkNew<vtkImageData> colorOccluded, depthOccluded;
  m->GetColorImage(colorOccluded);
  m->GetDepthImage(depthOccluded);
  const std::vector<float> occludedRGB = rgbOf(colorOccluded);
  Check("with occlusion on too",
    dovrTest::MaxDifference(occludedRGB, onScreenOccluded) < 2.5 / 255.0,
    "largest difference " + Number(dovrTest::MaxDifference(occludedRGB, onScreenOccluded)));
  Check("occlusion darkens the colour image",
    dovrTest::Mean(occludedRGB) < dovrTest::Mean(imageRGB) - 0.002,
    "means " + Number(dovrTest::Mean(occludedRGB)) + " < " + Number(dovrTest::Mean(imageRGB)));
  const std::vector<double> alpha = Values(colorOccluded, 3);
  double alphaOff = 0.0;
  for (size_t p = 0; p < alpha.size(); ++p)
  {
    alphaOff = std::max(alphaOff, std::abs(alpha[p] - 255.0 * floatOccluded[4 * p + 3]));
  }
  Check("alpha is the volume's opacity", alphaOff <= 1.0, "largest difference " + Number(alphaOff));
  const std::vector<double> occludedDepths = Values(depthOccluded);
  double moved = occludedDepths.size() == depths.size() ? 0.0 : 1e9;
  for (size_t p = 0; p < depths.size() && p < occludedDepths.size(); ++p)
  {
    moved = std::max(moved, std::abs(occludedDepths[p] - depths[p]));
  }
  Check("occlusion does not move the depth", moved < 1e-5,
    "largest difference " + std::to_string(moved));
  m->DirectionalOcclusionOff();

  // The depth against the analytic sphere.
  const std::vector<double> sphere = SphereDepths(scene.Renderer, width, height, 0.35);
  double range[2];
  camera->GetClippingRange(range);
  int onBall = 0, missed = 0, stray = 0, far = 0;
  double worst = 0.0;
  for (size_t p = 0; p < depths.size(); ++p)
  {
    if (sphere[p] <= 1.0)
    {
      ++onBall;
      if (depths[p] >= 1.0)
      {
        ++missed;
        continue;
      }
      const double error = std::abs(EyeDistance(depths[p], range) - EyeDistance(sphere[p], range));
      worst = std::max(worst, error);
      far += error > 1.5 * sampleDistance ? 1 : 0;
    }
    else if (depths[p] != 1.0)
    {
      ++stray;
    }
  }
  Check("the depth image covers the ball", onBall > 1000 && missed < onBall / 50,
    std::to_string(missed) + " of " + std::to_string(onBall) + " ball pixels at 1");
  Check("the depth is the ball's surface", far < onBall / 50,
    std::to_string(far) + " pixels more than 1.5 sample distances off (largest " + Number(worst) +
      ", sample distance " + Number(sampleDistance) + ")");
  Check("1 off the ball (ClampDepthToBackface off)", stray < onBall / 50,
    std::to_string(stray) + " pixels other than 1");

  // VTK's mapper on the same scene.
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> ray;
  ray->SetInputData(ball);
  ray->AutoAdjustSampleDistancesOff();
  ray->LockSampleDistanceToInputSpacingOff();
  ray->SetSampleDistance(static_cast<float>(sampleDistance));
  ray->UseJitteringOff();
  ray->RenderToImageOn();
  auto vtkDepths = [&](bool clamp)
  {
    ray->SetClampDepthToBackface(clamp);
    return scene.With(ray,
      [&]
      {
        scene.Window->Render();
        vtkNew<vtkImageData> image;
        ray->GetDepthImage(image);
        return Values(image);
      });
  };
  // Pixels where one image has a depth below 1 and the other not, and the
  // largest eye distance between the two where both have one.
  auto compare = [&](const std::vector<double>& ours, const std::vector<double>& theirs,
                   int& disagree, int& both, int& off)
  {
    disagree = both = off = 0;
    for (size_t p = 0; p < ours.size() && p < theirs.size(); ++p)
    {
      if ((ours[p] < 1.0) != (theirs[p] < 1.0))
      {
        ++disagree;
      }
      else if (ours[p] < 1.0)
      {
        ++both;
        const double e = std::abs(EyeDistance(ours[p], range) - EyeDistance(theirs[p], range));
        off += e > 2.0 * sampleDistance ? 1 : 0;
      }
    }
  };
  int disagree = 0, both = 0, off = 0;
  const std::vector<double> vtkPlain = vtkDepths(false);
  compare(depths, vtkPlain, disagree, both, off);
  Check("VTK's depth image: the same pixels have a depth", disagree < both / 50,
    std::to_string(disagree) + " differ, " + std::to_string(both) + " agree");
  Check("VTK's depth image: the same depths", off < both / 50,
    std::to_string(off) + " pixels more than 2 sample distances apart");

  // ClampDepthToBackface: the rest of the box's projection, as VTK's.
  m->ClampDepthToBackfaceOn();
  scene.Window->Render();
  vtkNew<vtkImageData> clampedImage;
  m->GetDepthImage(clampedImage);
  const std::vector<double> clamped = Values(clampedImage);
  const std::vector<double> vtkClamped = vtkDepths(true);
  int changedOnBall = 0, filled = 0;
  for (size_t p = 0; p < clamped.size(); ++p)
  {
    changedOnBall += depths[p] < 1.0 && clamped[p] != depths[p] ? 1 : 0;
    filled += depths[p] >= 1.0 && clamped[p] < 1.0 ? 1 : 0;
  }
  Check("ClampDepthToBackface keeps the ball's depths", changedOnBall == 0,
    std::to_string(changedOnBall) + " changed");
  Check("ClampDepthToBackface fills the box around the ball", filled > onBall / 4,
    std::to_string(filled) + " pixels filled");
  compare(clamped, vtkClamped, disagree, both, off);
  Check("ClampDepthToBackface: the pixels of VTK's", disagree < both / 50,
    std::to_string(disagree) + " differ, " + std::to_string(both) + " agree");
  Check("ClampDepthToBackface: the depths of VTK's", off < both / 50,
    std::to_string(off) + " pixels more than 2 sample distances apart");

  // Depth image types.
  m->SetDepthImageScalarTypeToUnsignedChar();
  scene.Window->Render();
  vtkNew<vtkImageData> bytes;
  m->GetDepthImage(bytes);
  m->SetDepthImageScalarTypeToUnsignedShort();
  scene.Window->Render();
  vtkNew<vtkImageData> shorts;
  m->GetDepthImage(shorts);
  const std::vector<double> b = Values(bytes), s = Values(shorts);
  double byteOff = 0.0, shortOff = 0.0;
  for (size_t p = 0; p < clamped.size() && p < b.size() && p < s.size(); ++p)
  {
    byteOff = std::max(byteOff, std::abs(b[p] - 255.0 * clamped[p]));
    shortOff = std::max(shortOff, std::abs(s[p] - 65535.0 * clamped[p]));
  }
  Check("unsigned char depths: 255 times the float's",
    bytes->GetScalarType() == VTK_UNSIGNED_CHAR && b.size() == clamped.size() && byteOff <= 0.5,
    "largest difference " + Number(byteOff));
  Check("unsigned short depths: 65535 times the float's",
    shorts->GetScalarType() == VTK_UNSIGNED_SHORT && s.size() == clamped.size() && shortOff <= 0.5,
    "largest difference " + Number(shortOff));

  // Off again: drawn into the window as before.
  m->RenderToImageOff();
  m->ClampDepthToBackfaceOff();
  scene.Renderer->SetBackground(1.0, 1.0, 1.0);
  const std::vector<float> again = scene.RenderRGB();
  Check("RenderToImage off draws into the window again",
    dovrTest::MaxDifference(again, onScreen) < 1.5 / 255.0,
    "largest difference " + Number(dovrTest::MaxDifference(again, onScreen)));
  ray->ReleaseGraphicsResources(scene.Window);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
