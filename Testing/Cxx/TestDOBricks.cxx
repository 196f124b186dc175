// Large volumes are split into bricks without seams: the brick grid is the
// smallest that fits the limits; a volume rendered in bricks (memory limit)
// matches the one-texture picture; a volume longer than GL_MAX_3D_TEXTURE_SIZE
// renders with no step at the brick boundary; a volume that would need too
// many bricks is refused with an error and nothing drawn.
#include "dovrTestScene.h"

#include "vtkDOVolumeTexture.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

namespace
{
int CheckGrid(const int dims[3], int side, double bytes, bool possible, int bricks)
{
  vtkDOVolumeTexture::BrickGrid grid;
  const bool ok = vtkDOVolumeTexture::ComputeBrickGrid(dims, side, bytes, grid);
  std::cout << "grid for " << dims[0] << "x" << dims[1] << "x" << dims[2] << " (side " << side
            << ", " << bytes << " bytes): " << (ok ? "" : "impossible ") << grid.Counts[0] << "x"
            << grid.Counts[1] << "x" << grid.Counts[2] << "\n";
  if (ok != possible || (ok && grid.GetNumberOfBricks() != bricks))
  {
    std::cerr << "ERROR: expected " << (possible ? std::to_string(bricks) : "no") << " bricks\n";
    return 1;
  }
  for (int a = 0; ok && a < 3; ++a)
  {
    // Every voxel is covered, and no brick is over the side limit.
    if (grid.Counts[a] * grid.Step[a] < dims[a] - 1 || grid.Step[a] + 1 > side)
    {
      std::cerr << "ERROR: axis " << a << " badly split\n";
      return 1;
    }
  }
  return 0;
}
}

int TestDOBricks(int, char*[])
{
  int failures = 0;
  const int cube[3] = { 96, 96, 96 };
  failures += CheckGrid(cube, 2048, 512.0 * 1048576, true, 1);
  failures += CheckGrid(cube, 2048, 1048576, true, 4);
  failures += CheckGrid(cube, 64, 1e12, true, 8);
  const int bar[3] = { 5000, 8, 8 };
  failures += CheckGrid(bar, 2048, 1e12, true, 3);
  const int big[3] = { 1024, 1024, 512 };
  failures += CheckGrid(big, 16384, 512.0 * 1048576, true, 5);
  failures += CheckGrid(big, 16384, 1048576, false, 0);

  // Shaded, occluded ball: one texture against a 2x2x2 grid of bricks.
  auto ball = dovrTest::MakeBall(96);
  {
    dovrTest::Scene scene(ball, 96, 96);
    dovrTest::ApplyWhite(scene.Property, 1.0, 0.6);
    scene.Property->ShadeOn();
    scene.FrontView(1.2);
    for (int mode : { vtkDirectionalOcclusionVolumeMapper::DISK_BLUR,
           vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES })
    {
      scene.Mapper->SetOcclusionMode(mode);
      scene.Mapper->SetBrickMemoryLimit(512);
      const std::vector<float> whole = scene.RenderFloat();
      const int wholeBricks = scene.Mapper->GetLastRenderStatistics().Bricks;
      scene.Mapper->SetBrickMemoryLimit(1);
      const std::vector<float> bricked = scene.RenderFloat();
      const int bricks = scene.Mapper->GetLastRenderStatistics().Bricks;
      const double difference = dovrTest::MaxDifference(whole, bricked);
      std::cout << "mode " << mode << ": " << wholeBricks << " brick(s) vs " << bricks
                << ", largest difference " << difference << ", mean " << dovrTest::Mean(whole)
                << "\n";
      if (wholeBricks != 1 || bricks != 4 || dovrTest::Mean(whole) < 0.02 || difference > 1e-4)
      {
        std::cerr << "ERROR: the bricked volume does not render like the whole one\n";
        ++failures;
      }
    }
  }

  // A bar longer than the largest 3D texture: constant along x, a disc in
  // (y, z). Seen from the side in parallel projection every column in the
  // middle renders alike, bricks or not.
  dovrTest::SharedWindow()->Render();
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(dovrTest::SharedWindow());
  const int longest = vtkTextureObject::GetMaximumTextureSize3D(context);
  const int length = std::min(longest + 2, 20000);
  vtkNew<vtkImageData> rod;
  rod->SetDimensions(length, 9, 9);
  rod->SetSpacing(24.0 / length, 1.0, 1.0);
  rod->AllocateScalars(VTK_FLOAT, 1);
  float* r = static_cast<float*>(rod->GetScalarPointer());
  for (int k = 0; k < 9; ++k)
  {
    for (int j = 0; j < 9; ++j)
    {
      const float v = std::max(0.0f, 1.0f - std::hypot(j - 4.0f, k - 4.0f) / 4.5f);
      std::fill(r, r + length, v);
      r += length;
    }
  }
  {
    dovrTest::Scene scene(rod, 200, 40);
    dovrTest::ApplyWhite(scene.Property, 1.0, 0.8);
    scene.Property->SetScalarOpacityUnitDistance(1.0);
    scene.Mapper->UseJitteringOff();
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(12.0, 4.0, 4.0);
    camera->SetPosition(12.0, -40.0, 4.0);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetParallelScale(5.0);
    scene.Renderer->ResetCameraClippingRange();
    const std::vector<float> f = scene.RenderFloat();
    const int bricks = scene.Mapper->GetLastRenderStatistics().Bricks;
    double worst = 0.0;
    for (int y = 0; y < 40; ++y)
    {
      const float first = f[4 * (y * 200 + 70)];
      for (int x = 70; x < 130; ++x)
      {
        worst = std::max(worst, double(std::abs(f[4 * (y * 200 + x)] - first)));
      }
    }
    for (int x = 0; x < 200; x += 5)
    {
      std::cout << f[4 * (20 * 200 + x)] << " ";
    }
    std::cout << "\n";
    std::cout << "rod of " << length << " voxels (largest 3D texture " << longest << "): " << bricks
              << " bricks, centre " << f[4 * (20 * 200 + 100)]
              << ", largest difference between middle columns " << worst << "\n";
    if (bricks < 2 || f[4 * (20 * 200 + 100)] < 0.1 || worst > 1e-4)
    {
      std::cerr << "ERROR: the rod over the texture limit is not rendered seamlessly\n";
      ++failures;
    }
  }

  // Too many bricks: an error, nothing drawn.
  auto large = dovrTest::MakeBall(160);
  {
    dovrTest::Scene scene(large, 48, 48);
    dovrTest::ApplyWhite(scene.Property);
    scene.FrontView(1.0);
    scene.Mapper->SetBrickMemoryLimit(1);
    dovrTest::ErrorCatcher catcher(scene.Mapper);
    scene.Window->Render();
    std::cout << "160^3 at 1 MiB per brick: " << catcher.Last;
    if (catcher.Count != 1 || catcher.Last.find("bricks") == std::string::npos ||
      scene.Mapper->GetLastRenderStatistics().NumberOfSlices != 0)
    {
      std::cerr << "ERROR: expected one error about bricks and nothing drawn\n";
      ++failures;
    }
    // Raising the limit renders it.
    scene.Mapper->SetBrickMemoryLimit(512);
    scene.Window->Render();
    if (scene.Mapper->GetLastRenderStatistics().NumberOfSlices == 0 || catcher.Count != 1)
    {
      std::cerr << "ERROR: the volume does not render after raising the limit\n";
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
