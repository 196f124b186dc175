// A 2D transfer function (TF_2D) on the CT head: scalar along x, gradient
// magnitude along y. Soft tissue is seen only where its gradient is high (the
// skin's surface, a thin shell), bone at every gradient, so the face becomes
// an outline over the skull.
#include "dovrTestScene.h"

#include "vtkRegressionTestImage.h"

int TestDOTransferFunction2D(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  double range[2];
  head->GetScalarRange(range);
  const int columns = 256, rows = 64;
  vtkNew<vtkImageData> function;
  function->SetDimensions(columns, rows, 1);
  function->AllocateScalars(VTK_FLOAT, 4);
  vtkDataArray* v = function->GetPointData()->GetScalars();
  for (int y = 0; y < rows; ++y)
  {
    // Gradient magnitude in the scalar range per voxel, 0 to 1 over the rows.
    const double gradient = y / (rows - 1.0);
    for (int x = 0; x < columns; ++x)
    {
      const double hu = range[0] + x / (columns - 1.0) * (range[1] - range[0]);
      double rgba[4] = { 0.0, 0.0, 0.0, 0.0 };
      if (hu > -600.0 && hu < 0.0 && gradient > 0.02)
      {
        rgba[0] = 0.9;
        rgba[1] = 0.55;
        rgba[2] = 0.45;
        rgba[3] = 0.06;
      }
      else if (hu > 300.0)
      {
        rgba[0] = rgba[1] = 0.95;
        rgba[2] = 0.85;
        rgba[3] = std::min(0.9, (hu - 300.0) / 400.0);
      }
      const vtkIdType id = static_cast<vtkIdType>(y) * columns + x;
      for (int c = 0; c < 4; ++c)
      {
        v->SetComponent(id, c, rgba[c]);
      }
    }
  }
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.Property->SetTransferFunction2D(function);
  scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  scene.FrontView();
  const std::vector<float> twoD = scene.RenderRGB();
  scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  const std::vector<float> oneD = scene.RenderRGB();
  if (dovrTest::MaxDifference(twoD, oneD) < 0.05)
  {
    return dovrTest::Fail("the 2D function drew what the 1D one does");
  }
  scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  scene.Window->Render();
  const int retVal = vtkRegressionTestImage(scene.Window);
  return retVal == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
