// Label-map masks (LABEL_MAP_MASK, vtkVolumeProperty's label functions), on
// a smooth field seen along -z in parallel projection: the left half (x < 0)
// is label 1, the top right quarter label 3, the rest label 0.
// - label 1's region takes label 1's colour; label 0's and label 3's (no
//   function, above the largest labelled 1) are drawn exactly as without the
//   mask; against vtkOpenGLGPUVolumeRayCastMapper with labels 0 and 1, at
//   MaskBlendFactor 1 and 0.5;
// - a label's opacity is per sample at the voxel spacing (VTK's sample
//   distance); the main gradient opacity leaves labelled voxels out, a
//   label's own applies;
// - label 1's opacity function set to 0 in place hides its region; its
//   colour function changed in place re-colours it (the property's MTime
//   does not see either); a function for label 3 added later colours its
//   quarter;
// - MaskBlendFactor 0 ignores the labels;
// - the occlusion passes see the labels: the front half hidden by a label of
//   opacity 0 casts no occlusion on the back half (as the same half cropped
//   away), while visible it does;
// - unsupported combinations (two components, maximum intensity) give one
//   error each and draw nothing.
#include "dovrTestScene.h"

#include "vtkOpenGLGPUVolumeRayCastMapper.h"

namespace
{
int failures = 0;

void Check(const char* what, bool ok, const std::string& detail)
{
  dovrTest::Check(failures, what, ok, detail);
}

using dovrTest::Number;
using dovrTest::RMSE;

constexpr int N = 40;
constexpr int Size = 120;

double Field(double x, double y, double z)
{
  return 0.5 + 0.4 * std::sin(2.0 * x + 0.5) * std::cos(1.5 * y) * std::cos(2.0 * z);
}

vtkSmartPointer<vtkImageData> Grid(int vtkType)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  image->SetOrigin(-1.0, -1.0, -1.0);
  const double h = 2.0 / (N - 1);
  image->SetSpacing(h, h, h);
  image->AllocateScalars(vtkType, 1);
  return image;
}

// Fills `image` with f(x, y, z) at its points.
template<typename F>
void Fill(vtkImageData* image, F f)
{
  vtkDataArray* values = image->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    values->SetComponent(p, 0, f(x[0], x[1], x[2]));
  }
}

// Mean of channel c over the pixels [x0, x1) x [y0, y1) (rows bottom up).
double Mean(const std::vector<float>& rgb, int c, int x0, int x1, int y0, int y1)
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

// The pixels [x0, x1) x [y0, y1) of an image.
std::vector<float> Part(const std::vector<float>& rgb, int x0, int x1, int y0, int y1)
{
  std::vector<float> out;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        out.push_back(rgb[3 * (static_cast<size_t>(y) * Size + x) + c]);
      }
    }
  }
  return out;
}

std::string RGB(const std::vector<float>& rgb, int x0, int x1, int y0, int y1)
{
  return "(" + Number(Mean(rgb, 0, x0, x1, y0, y1)) + ", " + Number(Mean(rgb, 1, x0, x1, y0, y1)) +
    ", " + Number(Mean(rgb, 2, x0, x1, y0, y1)) + ")";
}
}

int TestDOLabelMap(int, char*[])
{
  auto image = Grid(VTK_FLOAT);
  Fill(image, Field);
  // Labels 0, 1 and 3, and the same with 0 and 1 only (VTK's mapper reads
  // labels right only where they run from 0 to the largest labelled one).
  auto labels = Grid(VTK_UNSIGNED_CHAR);
  Fill(labels, [](double x, double y, double) { return x < 0.0 ? 1.0 : (y > 0.0 ? 3.0 : 0.0); });
  auto halves = Grid(VTK_UNSIGNED_CHAR);
  Fill(halves, [](double x, double, double) { return x < 0.0 ? 1.0 : 0.0; });
  // The front half (toward the camera) label 1.
  auto front = Grid(VTK_UNSIGNED_CHAR);
  Fill(front, [](double, double, double z) { return z > 0.0 ? 1.0 : 0.0; });

  dovrTest::Scene scene(image, Size, Size);
  vtkDirectionalOcclusionVolumeMapper* m = scene.Mapper;
  m->DirectionalOcclusionOff();
  m->UseJitteringOff();
  m->AutoAdjustSampleDistancesOff();
  scene.Renderer->SetBackground(0.0, 0.0, 0.0);
  vtkNew<vtkColorTransferFunction> red;
  red->AddRGBPoint(0.0, 1.0, 0.1, 0.1);
  red->AddRGBPoint(1.0, 0.9, 0.2, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.3);
  opacity->AddPoint(1.0, 0.6);
  scene.Property->SetColor(red);
  scene.Property->SetScalarOpacity(opacity);
  scene.Property->SetScalarOpacityUnitDistance(0.5);
  scene.Property->SetInterpolationTypeToLinear();
  vtkNew<vtkColorTransferFunction> green;
  green->AddRGBPoint(0.0, 0.1, 1.0, 0.1);
  green->AddRGBPoint(1.0, 0.2, 0.9, 0.2);
  vtkNew<vtkPiecewiseFunction> labelOpacity; // per sample of one voxel spacing
  labelOpacity->AddPoint(0.0, 0.05);
  labelOpacity->AddPoint(1.0, 0.08);
  scene.Property->SetLabelColor(1, green);
  scene.Property->SetLabelScalarOpacity(1, labelOpacity);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  scene.Renderer->ResetCamera();

  // Pixel boxes of the left half, the bottom right and top right quarters,
  // two pixels off the borders between them.
  const int mid = Size / 2;
  const int left[4] = { 10, mid - 2, 10, Size - 10 };
  const int bottomRight[4] = { mid + 2, Size - 10, 10, mid - 2 };
  const int topRight[4] = { mid + 2, Size - 10, mid + 2, Size - 10 };
  auto part = [](const std::vector<float>& rgb, const int* b)
  { return Part(rgb, b[0], b[1], b[2], b[3]); };
  auto rgbOf = [](const std::vector<float>& rgb, const int* b)
  { return RGB(rgb, b[0], b[1], b[2], b[3]); };
  auto mean = [](const std::vector<float>& rgb, int c, const int* b)
  { return Mean(rgb, c, b[0], b[1], b[2], b[3]); };

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> ray;
  ray->SetInputData(image);
  ray->AutoAdjustSampleDistancesOff();
  ray->LockSampleDistanceToInputSpacingOff();
  ray->SetSampleDistance(static_cast<float>(2.0 / (N - 1)));
  ray->UseJitteringOff();
  ray->SetMaskTypeToLabelMap();
  auto renderRay = [&](vtkImageData* mask)
  {
    ray->SetMaskInput(mask);
    return scene.With(ray, [&] { return scene.RenderRGB(); });
  };

  dovrTest::ErrorCatcher errors(m);
  const std::vector<float> plain = scene.RenderRGB();
  m->SetMaskInput(labels);
  m->SetMaskTypeToLabelMap();
  const std::vector<float> labelled = scene.RenderRGB();
  Check("label 1 takes its colour",
    errors.Count == 0 && mean(labelled, 1, left) > 2.0 * mean(labelled, 0, left) &&
      mean(labelled, 1, left) > 0.1,
    std::to_string(errors.Count) + " errors, left half " + rgbOf(labelled, left));
  Check("labels 0 and 3 (no function) take the main functions",
    RMSE(part(labelled, bottomRight), part(plain, bottomRight)) < 1e-3 &&
      RMSE(part(labelled, topRight), part(plain, topRight)) < 1e-3 &&
      mean(labelled, 0, bottomRight) > 2.0 * mean(labelled, 1, bottomRight),
    "RMSE to the unmasked picture " +
      Number(RMSE(part(labelled, bottomRight), part(plain, bottomRight))) + " and " +
      Number(RMSE(part(labelled, topRight), part(plain, topRight))) + ", bottom right " +
      rgbOf(labelled, bottomRight));

  {
    m->SetMaskInput(halves);
    const std::vector<float> ours = scene.RenderRGB();
    const std::vector<float> vtk = renderRay(halves);
    m->SetMaskBlendFactor(0.5f);
    ray->SetMaskBlendFactor(0.5f);
    const std::vector<float> oursHalf = scene.RenderRGB();
    const std::vector<float> vtkHalf = renderRay(halves);
    m->SetMaskBlendFactor(1.0f);
    ray->SetMaskBlendFactor(1.0f);
    m->SetMaskInput(labels);
    Check("labels as VTK's mapper reads them, blend factor 1 and 0.5",
      RMSE(ours, vtk) < 5e-3 && RMSE(oursHalf, vtkHalf) < 5e-3,
      "RMSE " + Number(RMSE(ours, vtk)) + " and " + Number(RMSE(oursHalf, vtkHalf)));
  }

  // A label's opacity is per sample at the voxel spacing h: with
  // ScalarOpacityUnitDistance h and label 1 everywhere taking the main
  // functions, the labelled picture is the unmasked one. The main gradient
  // opacity does not apply to labelled voxels, the label's does (as VTK's;
  // its magnitude in scalar units per world unit, as the main one's).
  {
    const double h = 2.0 / (N - 1);
    auto ones = Grid(VTK_UNSIGNED_CHAR);
    ones->GetPointData()->GetScalars()->Fill(1.0);
    vtkNew<vtkVolumeProperty> same;
    same->DeepCopy(scene.Property);
    same->SetScalarOpacityUnitDistance(h);
    same->SetLabelColor(1, red);
    vtkNew<vtkPiecewiseFunction> thin; // about half the light through
    thin->AddPoint(0.0, 0.01);
    thin->AddPoint(1.0, 0.03);
    same->SetScalarOpacity(thin);
    same->SetLabelScalarOpacity(1, thin);
    scene.Volume->SetProperty(same);
    m->SetMaskInput(nullptr);
    const std::vector<float> unlabelled = scene.RenderRGB();
    m->SetMaskInput(ones);
    const std::vector<float> all = scene.RenderRGB();
    vtkNew<vtkPiecewiseFunction> steep; // 0 where the field is flat
    steep->AddPoint(0.0, 0.0);
    steep->AddPoint(1.0, 1.0);
    same->SetGradientOpacity(steep);
    const std::vector<float> mainGradientOnly = scene.RenderRGB();
    same->SetLabelGradientOpacity(1, steep);
    const std::vector<float> labelGradient = scene.RenderRGB();
    m->SetMaskInput(nullptr);
    const std::vector<float> mainGradient = scene.RenderRGB();
    scene.Volume->SetProperty(scene.Property);
    m->SetMaskInput(labels);
    Check("a label's opacity is per voxel spacing", RMSE(all, unlabelled) < 2e-3,
      "RMSE " + Number(RMSE(all, unlabelled)));
    Check("the main gradient opacity leaves labels out, the label's applies",
      RMSE(mainGradientOnly, unlabelled) < 2e-3 && RMSE(labelGradient, mainGradient) < 2e-3 &&
        RMSE(mainGradient, unlabelled) > 0.02,
      "RMSE " + Number(RMSE(mainGradientOnly, unlabelled)) + " and " +
        Number(RMSE(labelGradient, mainGradient)) + " (the gradient opacity's effect " +
        Number(RMSE(mainGradient, unlabelled)) + ")");
  }

  // Changed in place: the property's MTime stays, the functions' moves.
  labelOpacity->RemoveAllPoints();
  labelOpacity->AddPoint(0.0, 0.0);
  labelOpacity->AddPoint(1.0, 0.0);
  const std::vector<float> hidden = scene.RenderRGB();
  Check("label opacity 0 hides its region",
    dovrTest::Mean(part(hidden, left)) < 1e-3 &&
      RMSE(part(hidden, bottomRight), part(plain, bottomRight)) < 1e-3,
    "left half " + rgbOf(hidden, left));
  labelOpacity->RemoveAllPoints();
  labelOpacity->AddPoint(0.0, 0.05);
  labelOpacity->AddPoint(1.0, 0.08);
  green->RemoveAllPoints();
  green->AddRGBPoint(0.0, 0.1, 0.1, 1.0);
  const std::vector<float> blue = scene.RenderRGB();
  Check("a label's colour changed in place re-colours it",
    mean(blue, 2, left) > 2.0 * mean(blue, 1, left) && mean(blue, 2, left) > 0.1,
    "left half " + rgbOf(blue, left));

  vtkNew<vtkColorTransferFunction> yellow;
  yellow->AddRGBPoint(0.0, 1.0, 1.0, 0.0);
  scene.Property->SetLabelColor(3, yellow);
  const std::vector<float> three = scene.RenderRGB();
  Check("a new label's function colours its region",
    mean(three, 1, topRight) > 2.0 * mean(three, 2, topRight) &&
      mean(three, 1, topRight) > 0.5 * mean(three, 0, topRight) &&
      RMSE(part(three, bottomRight), part(plain, bottomRight)) < 1e-3,
    "top right " + rgbOf(three, topRight) + ", was " + rgbOf(blue, topRight));
  scene.Property->SetLabelColor(3, nullptr);

  m->SetMaskBlendFactor(0.0f);
  const std::vector<float> ignored = scene.RenderRGB();
  Check("MaskBlendFactor 0 ignores the labels", RMSE(ignored, plain) < 1e-3,
    "RMSE to the unmasked picture " + Number(RMSE(ignored, plain)));
  m->SetMaskBlendFactor(1.0f);
  Check("no errors", errors.Count == 0, std::to_string(errors.Count) + " errors: " + errors.Last);

  // Occlusion: the front half hidden by its label against the same half
  // cropped away, with a wide cone.
  {
    m->DirectionalOcclusionOn();
    m->SetConeAngle(40.0);
    labelOpacity->RemoveAllPoints();
    labelOpacity->AddPoint(0.0, 0.0);
    m->SetMaskInput(front);
    const std::vector<float> hiddenFront = scene.RenderRGB();
    labelOpacity->RemoveAllPoints();
    labelOpacity->AddPoint(0.0, 0.3);
    const std::vector<float> visibleFront = scene.RenderRGB();
    m->SetMaskInput(nullptr);
    m->CroppingOn();
    m->SetCroppingRegionPlanes(-2.0, 2.0, -2.0, 2.0, -2.0, 0.0);
    m->SetCroppingRegionFlagsToSubVolume();
    const std::vector<float> cropped = scene.RenderRGB();
    m->CroppingOff();
    // If the occlusion passes took the hidden half for the main functions'
    // material the back half would be darker than the cropped one.
    Check("the occlusion sees the labels",
      errors.Count == 0 && RMSE(hiddenFront, cropped) < 0.01 &&
        RMSE(visibleFront, cropped) > 0.03 &&
        std::abs(dovrTest::Mean(hiddenFront) - dovrTest::Mean(cropped)) <
          0.02 * dovrTest::Mean(cropped),
      "RMSE to the cropped half " + Number(RMSE(hiddenFront, cropped)) + " (visible " +
        Number(RMSE(visibleFront, cropped)) + "), means " + Number(dovrTest::Mean(hiddenFront)) +
        " / " + Number(dovrTest::Mean(cropped)));
    m->DirectionalOcclusionOff();
    m->SetConeAngle(30.0);
  }

  // Unsupported: one error each, nothing drawn, no crash.
  {
    m->SetMaskInput(labels);
    const int before = errors.Count;
    m->SetBlendModeToMaximumIntensity();
    const std::vector<float> mip = scene.RenderRGB();
    m->SetBlendModeToComposite();
    const int afterMip = errors.Count;
    auto two = Grid(VTK_FLOAT);
    two->AllocateScalars(VTK_FLOAT, 2);
    two->GetPointData()->GetScalars()->Fill(0.5);
    m->SetInputData(two);
    scene.Property->IndependentComponentsOn();
    scene.Window->Render();
    Check("unsupported combinations refused",
      afterMip == before + 1 && errors.Count == afterMip + 1 && dovrTest::Mean(mip) < 1e-3,
      std::to_string(afterMip - before) + " and " + std::to_string(errors.Count - afterMip) +
        " errors: " + errors.Last);
    m->SetInputData(image);
    m->SetMaskInput(nullptr);
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
