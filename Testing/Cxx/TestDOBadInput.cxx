// Bad input gives one clear error and draws nothing; it never crashes: poly
// data, a rectilinear grid, components the property cannot classify (five;
// three dependent ones; a 2D transfer function over two), an empty or flat
// image, no scalars, scalars with fewer tuples than the image has points (a
// header that claims more voxels than its data), a multi-volume member
// without data (an empty multi-volume draws nothing).
#include "dovrTestScene.h"
#include "vtkDirectionalOcclusionMultiVolume.h"

#include <functional>

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSphereSource.h"

namespace
{
int Expect(const char* what, vtkImageData* image, const char* words,
  const std::function<void(dovrTest::Scene&)>& configure = nullptr)
{
  dovrTest::Scene scene(image, 48, 48);
  dovrTest::ApplyWhite(scene.Property);
  if (configure)
  {
    configure(scene);
  }
  dovrTest::ErrorCatcher catcher(scene.Mapper);
  scene.Renderer->ResetCamera();
  scene.Window->Render();
  std::cout << what << ": " << catcher.Count << " error(s): " << catcher.Last;
  if (catcher.Count == 0 || catcher.Last.find(words) == std::string::npos)
  {
    std::cerr << "ERROR: " << what << " did not give the expected error '" << words << "'\n";
    return 1;
  }
  if (scene.Mapper->GetLastRenderStatistics().NumberOfSlices != 0)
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
  failures += Expect("three dependent components", rgb, "IndependentComponents off",
    [](dovrTest::Scene& scene) { scene.Property->IndependentComponentsOff(); });
  vtkNew<vtkImageData> five;
  five->SetDimensions(8, 8, 8);
  five->AllocateScalars(VTK_FLOAT, 5);
  failures += Expect("five components", five, "1 to 4");
  vtkNew<vtkImageData> two;
  two->SetDimensions(8, 8, 8);
  two->AllocateScalars(VTK_FLOAT, 2);
  failures += Expect("2D transfer function over two components", two, "single-component",
    [](dovrTest::Scene& scene)
    { scene.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D); });

  // A multi-volume with no member, and one whose second member has no data.
  auto multi = [](int members)
  {
    return [members](dovrTest::Scene& scene)
    {
      vtkNew<vtkDirectionalOcclusionMultiVolume> prop;
      prop->SetMapper(scene.Mapper);
      for (int port = 0; port < members; ++port)
      {
        vtkNew<vtkVolume> member;
        member->SetProperty(scene.Property);
        prop->SetVolume(member, port);
      }
      scene.Renderer->RemoveVolume(scene.Volume);
      scene.Renderer->AddVolume(prop);
    };
  };
  vtkNew<vtkImageData> cube;
  cube->SetDimensions(8, 8, 8);
  cube->AllocateScalars(VTK_FLOAT, 1);
  {
    // An empty multi-volume has no bounds: VTK culls it, nothing is drawn.
    dovrTest::Scene scene(cube, 48, 48);
    multi(0)(scene);
    scene.Window->Render();
    if (scene.Mapper->GetLastRenderStatistics().NumberOfSlices != 0)
    {
      std::cerr << "ERROR: an empty multi-volume drew slices\n";
      ++failures;
    }
  }
  failures += Expect("multi-volume member without data", cube, "No input on port 1", multi(2));

  vtkNew<vtkImageData> empty;
  failures += Expect("empty image", empty, "empty");

  // The extent claims 16^3 points, the scalars hold 8^3: reading them would
  // run past the array.
  vtkNew<vtkImageData> truncated;
  truncated->SetDimensions(16, 16, 16);
  vtkNew<vtkFloatArray> few;
  few->SetNumberOfTuples(8 * 8 * 8);
  few->Fill(0.5f);
  truncated->GetPointData()->SetScalars(few);
  failures += Expect("fewer scalars than points", truncated, "tuples for 4096 points");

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
      scene.Mapper->GetLastRenderStatistics().NumberOfSlices != 0)
    {
      std::cerr << "ERROR: a rectilinear grid did not give one error naming it\n";
      ++failures;
    }
  }

  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(8, 8, 8);
  failures += Expect("no scalars", noScalars, "no scalars to render");

  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
