// Two overlapping volumes in one sweep (vtkDirectionalOcclusionMultiVolume):
// the CT head and a "segmentation", a red ball volume of its own grid,
// rotated and scaled by its user matrix, lodged in the face. The ball hides
// the skin behind it and the skin in front veils it; the ball darkens the
// head around it, and the head the ball, by directional occlusion.
#include "dovrTestScene.h"
#include "vtkDirectionalOcclusionMultiVolume.h"

#include "vtkTransform.h"

int TestDOMultiVolume(int argc, char* argv[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  auto ball = dovrTest::MakeBall(32);
  dovrTest::Scene scene(head);
  dovrTest::ApplyCTSkin(scene.Property);
  scene.Mapper->SetInputDataObject(1, ball);

  vtkNew<vtkVolumeProperty> ballProperty;
  vtkNew<vtkColorTransferFunction> red;
  red->AddRGBPoint(0.0, 0.9, 0.1, 0.1);
  red->AddRGBPoint(1.0, 1.0, 0.2, 0.15);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.4, 0.0);
  opacity->AddPoint(0.6, 0.9);
  ballProperty->SetColor(red);
  ballProperty->SetScalarOpacity(opacity);
  ballProperty->SetScalarOpacityUnitDistance(1.0);
  ballProperty->SetInterpolationTypeToLinear();

  double bounds[6];
  head->GetBounds(bounds);
  vtkNew<vtkTransform> place;
  // The ball's grid spans [-0.5, 0.5]^3: 70 mm across, in front of the skull.
  place->Translate(0.5 * (bounds[0] + bounds[1]) + 20.0, bounds[2] + 0.8 * (bounds[3] - bounds[2]),
    0.5 * (bounds[4] + bounds[5]) + 10.0);
  place->RotateZ(30.0);
  place->Scale(70.0, 50.0, 70.0);
  vtkNew<vtkVolume> headVolume;
  headVolume->SetProperty(scene.Property);
  vtkNew<vtkVolume> ballVolume;
  ballVolume->SetProperty(ballProperty);
  ballVolume->SetUserMatrix(place->GetMatrix());
  vtkNew<vtkDirectionalOcclusionMultiVolume> multi;
  multi->SetMapper(scene.Mapper);
  multi->SetVolume(headVolume, 0);
  multi->SetVolume(ballVolume, 1);
  scene.Renderer->RemoveVolume(scene.Volume);
  scene.Renderer->AddVolume(multi);
  return dovrTest::CompareFrontViewWithBaseline(scene, argc, argv);
}
