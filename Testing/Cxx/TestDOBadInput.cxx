// Bad input gives one clear error and draws nothing; it never crashes.
#include "dovrTestScene.h"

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

  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(8, 8, 8);
  failures += Expect("no scalars", noScalars, "no point scalars");

  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
