// Every VTK scalar type renders the same picture as float, for values every
// type can hold exactly (0 .. 100); and over each type's full range (signed
// char, unsigned int, long long, double from -DBL_MAX to DBL_MAX included),
// with the transfer functions stretched alike, the picture of the same ball
// as float in [0, 1], to the type's own quantisation. (The functions' points
// must lie less than DBL_MAX apart: VTK cannot evaluate wider ones.)
#include "dovrTestScene.h"

#include <limits>

namespace
{
template<typename T>
void Limits(double& low, double& high)
{
  low = static_cast<double>(std::numeric_limits<T>::lowest());
  high = static_cast<double>(std::numeric_limits<T>::max());
}

// The ends exactly (a double of 2^63 does not fit a long long).
template<typename T>
void SetEnd(vtkDataArray* array, vtkIdType i, bool high)
{
  static_cast<T*>(array->GetVoidPointer(0))[i] =
    high ? std::numeric_limits<T>::max() : std::numeric_limits<T>::lowest();
}

// t in [0, 1] -> the type's range, without overflow.
double Stretch(double t, double low, double high)
{
  return 2.0 * (0.5 * low + t * (0.5 * high - 0.5 * low));
}

void StretchedTransferFunctions(vtkVolumeProperty* property, double low, double high)
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  // VTK's own evaluation of a function whose first and last points are
  // further apart than the largest double goes wrong, so the points span half
  // of the range; the data still spans all of it.
  for (double t : { 0.25, 0.4, 0.6, 0.75 })
  {
    const double x = Stretch(t, low, high);
    color->AddRGBPoint(x, t, 1.0 - 0.5 * t, 0.5);
    opacity->AddPoint(x, 0.5 * t * t);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.05);
  property->SetInterpolationTypeToLinear();
}

int FullRanges()
{
  int failures = 0;
  const int types[] = { VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT, VTK_INT,
    VTK_UNSIGNED_INT, VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG, VTK_FLOAT, VTK_DOUBLE };
  auto values = dovrTest::MakeBall(24, VTK_DOUBLE, 1.0);
  vtkDataArray* v = values->GetPointData()->GetScalars();
  v->SetComponent(0, 0, 0.0); // the ball spans exactly [0, 1]
  v->SetComponent(1, 0, 1.0);
  std::vector<float> reference;
  {
    dovrTest::Scene scene(values, 64, 64);
    StretchedTransferFunctions(scene.Property, 0.0, 1.0);
    scene.Mapper->UseJitteringOff();
    scene.FrontView(1.0);
    reference = scene.RenderFloat();
  }
  for (int type : types)
  {
    double low = 0.0, high = 1.0;
    switch (type)
    {
      vtkTemplateMacro(Limits<VTK_TT>(low, high));
    }
    auto ball = vtkSmartPointer<vtkImageData>::New();
    ball->CopyStructure(values);
    ball->AllocateScalars(type, 1);
    vtkDataArray* s = ball->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    {
      const double t = v->GetComponent(i, 0);
      const double x = Stretch(t, low, high);
      if (t <= 0.0 || t >= 1.0)
      {
        switch (type)
        {
          vtkTemplateMacro(SetEnd<VTK_TT>(s, i, t >= 1.0));
        }
      }
      else
      {
        s->SetComponent(i, 0, x); // integers round
      }
    }
    dovrTest::Scene scene(ball, 64, 64);
    StretchedTransferFunctions(scene.Property, low, high);
    scene.Mapper->UseJitteringOff();
    scene.FrontView(1.0);
    const std::vector<float> f = scene.RenderFloat();
    const double difference = dovrTest::MaxDifference(f, reference);
    // One step of an 8-bit type moves the opacity by up to ~1/256 of its slope.
    const double tolerance = high - low < 300.0 ? 2e-2 : 1e-3;
    std::cout << vtkImageScalarTypeNameMacro(type) << " over [" << low << ", " << high
              << "]: largest difference " << difference << " (tolerance " << tolerance << ")\n";
    if (!(difference <= tolerance) || dovrTest::Mean(f) < 0.01)
    {
      std::cerr << "ERROR: the full range of " << vtkImageScalarTypeNameMacro(type)
                << " does not render like float\n";
      ++failures;
    }
  }
  return failures;
}
}

int TestDOScalarTypes(int, char*[])
{
  if (FullRanges() != 0)
  {
    return EXIT_FAILURE;
  }
  const int types[] = { VTK_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT,
    VTK_INT, VTK_UNSIGNED_INT, VTK_LONG, VTK_UNSIGNED_LONG, VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG,
    VTK_FLOAT, VTK_DOUBLE };
  // Whole numbers in 0 .. 100, the same in every type.
  auto values = dovrTest::MakeBall(24, VTK_DOUBLE, 100.0);
  vtkDataArray* v = values->GetPointData()->GetScalars();
  std::vector<float> reference;
  for (int type : types)
  {
    auto ball = vtkSmartPointer<vtkImageData>::New();
    ball->CopyStructure(values);
    ball->AllocateScalars(type, 1);
    vtkDataArray* s = ball->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    {
      s->SetComponent(i, 0, std::round(v->GetComponent(i, 0)));
    }
    // The same range in every type, so the tables match too.
    s->SetComponent(0, 0, 0.0);
    s->SetComponent(1, 0, 100.0);
    dovrTest::Scene scene(ball, 64, 64);
    dovrTest::ApplyWhite(scene.Property, 100.0, 0.3);
    scene.FrontView(1.0);
    const std::vector<float> f = scene.RenderFloat();
    if (dovrTest::Mean(f) <= 0.0)
    {
      return dovrTest::Fail(
        std::string("nothing rendered for type ") + vtkImageScalarTypeNameMacro(type));
    }
    if (reference.empty())
    {
      reference = f;
      continue;
    }
    double worst = 0.0;
    for (size_t i = 0; i < f.size(); ++i)
    {
      worst = std::max(worst, double(std::abs(f[i] - reference[i])));
    }
    if (worst > 1e-5)
    {
      return dovrTest::Fail(std::string("type ") + vtkImageScalarTypeNameMacro(type) +
        " differs from char by " + std::to_string(worst));
    }
  }
  return EXIT_SUCCESS;
}
