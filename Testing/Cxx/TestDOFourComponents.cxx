// Four dependent components (IndependentComponents off): RGB given directly
// (unsigned char, a colour cube over the volume: red along x, green along y,
// blue along z) and opacity from the fourth component (the CT head scaled to
// 0..255) through the scalar opacity function.
#include "dovrTestScene.h"


int TestDOFourComponents(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkImageData> rgba;
  rgba->CopyStructure(head);
  rgba->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  int dims[3];
  head->GetDimensions(dims);
  vtkDataArray* ct = head->GetPointData()->GetScalars();
  vtkDataArray* out = rgba->GetPointData()->GetScalars();
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const vtkIdType id = (static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i;
        out->SetComponent(id, 0, 55.0 + 200.0 * i / (dims[0] - 1));
        out->SetComponent(id, 1, 55.0 + 200.0 * j / (dims[1] - 1));
        out->SetComponent(id, 2, 55.0 + 200.0 * k / (dims[2] - 1));
        const double hu = std::min(3071.0, std::max(-1024.0, ct->GetComponent(id, 0)));
        out->SetComponent(id, 3, std::round((hu + 1024.0) * 255.0 / 4095.0));
      }
    }
  }
  dovrTest::Scene scene(rgba);
  scene.Property->IndependentComponentsOff();
  vtkNew<vtkPiecewiseFunction> opacity;
  // Skin at -500..-200 HU and bone from 300 HU, in the 0..255 scale.
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(30.0, 0.0);
  opacity->AddPoint(38.0, 0.12);
  opacity->AddPoint(52.0, 0.12);
  opacity->AddPoint(62.0, 0.0);
  opacity->AddPoint(80.0, 0.0);
  opacity->AddPoint(95.0, 0.8);
  opacity->AddPoint(255.0, 0.95);
  scene.Property->SetScalarOpacity(opacity);
  scene.Property->SetScalarOpacityUnitDistance(1.0);
  scene.Property->SetInterpolationTypeToLinear();
  return dovrTest::CompareFrontViewWithBaseline(scene, argc, argv);
}
