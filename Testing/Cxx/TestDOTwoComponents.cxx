// Two dependent components (IndependentComponents off): colour from the
// first (the CT head), opacity from the second (the CT inside a sphere around
// the face, air elsewhere), so the skin shows only inside the sphere, in the
// CT's colours.
#include "dovrTestScene.h"


int TestDOTwoComponents(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkImageData> masked;
  masked->CopyStructure(head);
  masked->AllocateScalars(VTK_SHORT, 1);
  double bounds[6];
  head->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]),
    bounds[2] + 0.8 * (bounds[3] - bounds[2]), 0.5 * (bounds[4] + bounds[5]) };
  const double radius = 0.3 * (bounds[1] - bounds[0]);
  for (vtkIdType i = 0; i < head->GetNumberOfPoints(); ++i)
  {
    double p[3];
    head->GetPoint(i, p);
    const bool inside = vtkMath::Distance2BetweenPoints(p, centre) < radius * radius;
    masked->GetPointData()->GetScalars()->SetComponent(
      i, 0, inside ? head->GetPointData()->GetScalars()->GetComponent(i, 0) : -1024.0);
  }
  auto pair = dovrTest::Interleave({ head, masked }, VTK_SHORT);
  dovrTest::Scene scene(pair);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.Property->IndependentComponentsOff();
  return dovrTest::CompareFrontViewWithBaseline(scene, argc, argv);
}
