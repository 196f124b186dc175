// vtkDOSliceGeometry alone, without OpenGL: slices span the box's depth,
// the screen rectangle holds the projected box, a camera inside the box
// gets the whole viewport and slices that start at the near plane, and the
// slice patches map back onto the pixels they were made for.
#include "vtkCamera.h"
#include "vtkDOSliceGeometry.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <cmath>
#include <iostream>

namespace
{
int Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::cerr << "ERROR: " << what << "\n";
  }
  return ok ? 0 : 1;
}
}

int TestDOSliceGeometry(int, char*[])
{
  int failures = 0;
  vtkNew<vtkImageData> image;
  image->SetDimensions(11, 21, 31); // box [0, 10] x [0, 20] x [0, 30] with spacing 1
  vtkNew<vtkMatrix4x4> identity;
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(5, 10, 15);
  camera->SetPosition(5, 10, 115); // 100 in front of the box centre, looking down -z
  camera->SetViewAngle(30);
  camera->SetClippingRange(50, 200);
  const int viewport[2] = { 200, 100 };

  vtkNew<vtkDOSliceGeometry> g;
  failures += Check(g->Update(image, identity, camera, 2.0, viewport, 0.5, 4096), "visible box");
  // Depth of the box: 85 .. 115 (voxel centres 0 .. 30 on z), so 60 slices of 0.5.
  failures += Check(g->GetNumberOfSlices() == 60, "slice count from depth / spacing");
  failures += Check(std::abs(g->GetSliceDepth(0) - 85.25) < 1e-9, "first slice half a step in");
  const auto& rect = g->GetScreenRect();
  failures +=
    Check(rect[0] > 0 && rect[1] > 0 && rect[0] + rect[2] < 200 && rect[1] + rect[3] < 100,
      "rectangle inside the viewport for a box fully in view");

  // The eye patch of a slice must project back onto the rectangle's corners.
  const vtkDOSliceGeometry::AffinePatch eye = g->GetEyePatch(10);
  vtkMatrix4x4* p = camera->GetProjectionTransformMatrix(2.0, -1, 1);
  auto ndcX = [&](const vtkDOSliceGeometry::Vec3& e)
  {
    const double in[4] = { e.x, e.y, e.z, 1.0 };
    double out[4];
    p->MultiplyPoint(in, out);
    return out[0] / out[3];
  };
  const double expected = 2.0 * rect[0] / 200 - 1.0;
  failures += Check(std::abs(ndcX(eye.Origin) - expected) < 1e-9, "patch origin at the rectangle");
  failures +=
    Check(std::abs(ndcX(eye.Origin + eye.U) - (2.0 * (rect[0] + rect[2]) / 200 - 1.0)) < 1e-9,
      "patch U spans the rectangle");
  failures += Check(std::abs(eye.Origin.z + g->GetSliceDepth(10)) < 1e-9, "patch at slice depth");

  // Texture coordinates of voxel centres: the box is [0.5/n, 1 - 0.5/n].
  failures += Check(std::abs(g->GetTextureBoxMin().y - 0.5 / 21) < 1e-12, "box min in texture");

  // A sample distance so small it would exceed the slice budget gets spread.
  g->Update(image, identity, camera, 2.0, viewport, 1e-4, 100);
  failures += Check(g->GetNumberOfSlices() == 100, "MaximumNumberOfSlices honoured");

  // Camera inside the box: whole viewport, slices from the near plane on.
  camera->SetPosition(5, 10, 20);
  camera->SetFocalPoint(5, 10, 0);
  camera->SetClippingRange(0.1, 100);
  failures += Check(g->Update(image, identity, camera, 2.0, viewport, 0.5, 4096), "inside");
  const auto& full = g->GetScreenRect();
  failures += Check(full[0] == 0 && full[1] == 0 && full[2] == 200 && full[3] == 100,
    "camera inside: the whole viewport");
  failures += Check(g->GetSliceDepth(0) >= 0.1, "camera inside: slices start at the near plane");
  failures += Check(std::abs(g->GetSliceDepth(g->GetNumberOfSlices() - 1) - 20.0) < 0.5,
    "camera inside: slices end at the far face");

  // Nothing in view: the box behind the camera.
  camera->SetPosition(5, 10, -100);
  camera->SetFocalPoint(5, 10, -200);
  failures += Check(!g->Update(image, identity, camera, 2.0, viewport, 0.5, 4096), "behind");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
