// Every VTK scalar type renders the same picture as float, for values every
// type can hold exactly (0 .. 100).
#include "dovrTestScene.h"

int TestDOScalarTypes(int, char*[])
{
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
