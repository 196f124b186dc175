// Bad input gives one clear error and draws nothing; it never crashes: poly
// data, a rectilinear grid, three components, an empty or flat image, no
// scalars.
#include "dovrTestScene.h"

#include "vtkDoubleArray.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSphereSource.h"

namespace
{
int Expect(const char* what, vtkImageData* image, const char* words, int components = 1)
{
  (void)components;
  dovrTest::Scene scene(image, 48, 48);
  dovrTest::ApplyWhite(scene.Property);
  dovrTest::ErrorCatcher catcher(scene.Mapper);
  scene.Renderer->ResetCamera();
  scene.Window->Render();
  std::cout << what << ": " << catcher.Count << " error(s): " << catcher.Last;
  if (catcher.Count == 0 || catcher.Last.find(words) == std::string::npos)
  {
    std::cerr << "ERROR: " << what << " did not give the expected error '" << words << "'\n";
    return 1;
  }
  if (scene.Mapper->GetLastNumberOfSlices() != 0)
  {
    std::cerr << "ERROR: " << what << " still drew slices\n";
    return 1;
  }
  return 0;
}
}

int TestDOBadInput(int, char*[])
{
  int failures = 0;

  vtkNew<vtkImageData> rgb;
  rgb->SetDimensions(8, 8, 8);
  rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  failures += Expect("three components", rgb, "components");

  vtkNew<vtkImageData> empty;
  failures += Expect("empty image", empty, "empty");

  vtkNew<vtkImageData> flat;
  flat->SetDimensions(8, 8, 1);
  flat->AllocateScalars(VTK_FLOAT, 1);
  failures += Expect("flat image", flat, "at least 2 points");

  // Not image data. Poly data is refused by vtkVolumeMapper::SetInputData
  // itself; a rectilinear grid (which vtkVolumeMapper accepts) by this mapper.
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->Update();
    dovrTest::Scene scene(nullptr, 48, 48);
    dovrTest::ApplyWhite(scene.Property);
    dovrTest::ErrorCatcher catcher(scene.Mapper);
    scene.Mapper->SetInputData(static_cast<vtkDataSet*>(sphere->GetOutput()));
    std::cout << "poly data: " << catcher.Count << " error(s): " << catcher.Last << "\n";
    if (catcher.Count != 1 || catcher.Last.find("vtkImageData") == std::string::npos)
    {
      std::cerr << "ERROR: poly data input did not give one error\n";
      ++failures;
    }
  }
  {
    vtkNew<vtkRectilinearGrid> grid;
    grid->SetDimensions(4, 4, 4);
    vtkNew<vtkDoubleArray> coordinates;
    for (double x : { 0.0, 1.0, 3.0, 7.0 })
    {
      coordinates->InsertNextValue(x);
    }
    grid->SetXCoordinates(coordinates);
    grid->SetYCoordinates(coordinates);
    grid->SetZCoordinates(coordinates);
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfTuples(64);
    values->Fill(1.0);
    grid->GetPointData()->SetScalars(values);
    dovrTest::Scene scene(nullptr, 48, 48);
    dovrTest::ApplyWhite(scene.Property);
    scene.Mapper->SetInputData(static_cast<vtkDataSet*>(grid));
    dovrTest::ErrorCatcher catcher(scene.Mapper);
    scene.Renderer->ResetCamera();
    scene.Window->Render();
    std::cout << "rectilinear grid: " << catcher.Count << " error(s): " << catcher.Last;
    if (catcher.Count != 1 || catcher.Last.find("vtkRectilinearGrid") == std::string::npos ||
      scene.Mapper->GetLastNumberOfSlices() != 0)
    {
      std::cerr << "ERROR: a rectilinear grid did not give one error naming it\n";
      ++failures;
    }
  }

  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(8, 8, 8);
  failures += Expect("no scalars", noScalars, "no point scalars");

  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
