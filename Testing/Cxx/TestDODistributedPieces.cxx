// The pieces of a distributed frame, on one process (docs/distributed.md):
// - the separating plane and the line test that decide which pieces are in
//   front of a line (vtkDODistributedOcclusion, CPU only);
// - SetPieceExtent draws only the owned part of an input with a ghost layer,
//   as the owned part alone would be drawn;
// - a controller of one process shares nothing: the picture is unchanged.
#include "dovrTestScene.h"

#include "vtkDODistributedOcclusion.h"
#include "vtkDummyController.h"
#include "vtkExtractVOI.h"

#include <cmath>

namespace
{
vtkSmartPointer<vtkImageData> Extract(vtkImageData* image, int y0, int y1)
{
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(image);
  voi->SetVOI(0, 31, y0, y1, 0, 31);
  voi->Update();
  return voi->GetOutput();
}

std::vector<float> Render(vtkImageData* image, const int* pieceExtent, bool controller)
{
  dovrTest::Scene scene(image, 80, 80);
  dovrTest::ApplyWhite(scene.Property, 1.0, 0.3);
  scene.Property->SetScalarOpacityUnitDistance(0.1);
  scene.Mapper->SetSampleDistance(2.0 / 31);
  scene.Mapper->SetPieceExtent(pieceExtent);
  vtkNew<vtkDummyController> one;
  if (controller)
  {
    scene.Mapper->SetController(one);
  }
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, -6, 2);
  camera->SetViewUp(0, 0, 1);
  scene.Renderer->ResetCameraClippingRange();
  return scene.RenderFloat();
}
}

int TestDODistributedPieces(int, char*[])
{
  int failures = 0;
  // Two pieces split at y = 5, seen down -z from z = +50 (eye space = index
  // space shifted by -50 in z).
  vtkDODistributedOcclusion::View view;
  view.IndexToEye[11] = -50.0;
  view.Parallel = true;
  const int below[6] = { 0, 10, 0, 5, 0, 10 };
  const int above[6] = { 0, 10, 5, 10, 0, 10 };
  double normal[3], depth = 0.0;
  const bool apart = vtkDODistributedOcclusion::Separation(below, above, view, normal, depth);
  dovrTest::Check(failures, "pieces sharing a plane are separated", apart,
    "normal " + dovrTest::Number(normal[0]) + " " + dovrTest::Number(normal[1]) + " " +
      dovrTest::Number(normal[2]) + ", face depth " + dovrTest::Number(depth));
  dovrTest::Check(failures, "the normal points toward the other piece",
    apart && std::abs(normal[1] - 1.0) < 1e-12 && std::abs(normal[0]) < 1e-12, "");
  dovrTest::Check(failures, "the face lies at depth 45", std::abs(depth - 45.0) < 1e-9, "");
  const int overlapping[6] = { 0, 10, 3, 8, 0, 10 };
  dovrTest::Check(failures, "overlapping pieces are not separated",
    !vtkDODistributedOcclusion::Separation(below, overlapping, view, normal, depth), "");
  double g0, gm, gn;
  vtkDODistributedOcclusion::Separation(below, above, view, normal, depth);
  const bool perTexel =
    vtkDODistributedOcclusion::LineTest(normal, depth, view, 0.0, 0.3, g0, gm, gn);
  dovrTest::Check(failures, "a line tilted toward +y meets the piece above in front",
    !perTexel && g0 > 0.0, "g0 " + dovrTest::Number(g0));
  vtkDODistributedOcclusion::LineTest(normal, depth, view, 0.0, -0.3, g0, gm, gn);
  dovrTest::Check(failures, "a line tilted toward -y does not", g0 < 0.0, "");
  vtkDODistributedOcclusion::LineTest(normal, depth, view, 0.3, 0.0, g0, gm, gn);
  dovrTest::Check(failures, "a line along the plane does not", !(g0 > 0.0), "");
  // With a perspective camera the answer depends on where the line is on
  // the screen: above the eye (u > 0) a line heads down toward the eye.
  view.Parallel = false;
  view.ReferenceDepth = depth;
  view.Scale[0] = view.Scale[1] = 0.01;
  view.Origin[0] = view.Origin[1] = -0.5;
  vtkDODistributedOcclusion::LineTest(normal, depth, view, 0.0, 0.0, g0, gm, gn);
  dovrTest::Check(failures, "perspective: the test varies over the screen",
    gn < 0.0 && g0 > 0.0 && g0 + gn * 100.0 < 0.0,
    "g0 " + dovrTest::Number(g0) + ", gn " + dovrTest::Number(gn));

  // A ball split at y = 15: the owned half alone, and the owned half of an
  // input with one ghost row, drawn with SetPieceExtent, draw alike; without
  // it the ghost row is drawn too.
  auto ball = dovrTest::MakeBall(32);
  ball->SetSpacing(2.0 / 31, 2.0 / 31, 2.0 / 31);
  ball->SetOrigin(-1, -1, -1);
  auto owned = Extract(ball, 0, 15);
  auto ghosted = Extract(ball, 0, 16);
  const int piece[6] = { 0, 31, 0, 15, 0, 31 };
  const std::vector<float> alone = Render(owned, nullptr, false);
  const std::vector<float> withGhosts = Render(ghosted, piece, false);
  const std::vector<float> ghostsDrawn = Render(ghosted, nullptr, false);
  const double same = dovrTest::MaxDifference(alone, withGhosts);
  const double drawn = dovrTest::MaxDifference(alone, ghostsDrawn);
  std::cout << "owned half vs ghosted input with SetPieceExtent: largest difference " << same
            << "; without SetPieceExtent: " << drawn << "\n";
  dovrTest::Check(failures, "SetPieceExtent draws only the owned part",
    dovrTest::Mean(alone) > 0.0 && same < 2e-3, "largest difference " + dovrTest::Number(same));
  dovrTest::Check(failures, "without it the ghost row is drawn", drawn > 10.0 * same + 1e-3,
    "largest difference " + dovrTest::Number(drawn));

  // One process: nothing to share, the same picture.
  const std::vector<float> whole = Render(ball, nullptr, false);
  const std::vector<float> single = Render(ball, nullptr, true);
  dovrTest::Check(failures, "a controller of one process changes nothing", whole == single,
    "largest difference " + dovrTest::Number(dovrTest::MaxDifference(whole, single)));
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
