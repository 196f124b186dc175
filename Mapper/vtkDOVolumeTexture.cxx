#include "vtkDOVolumeTexture.h"

#include "vtkDOScalarNormalization.h"
#include "vtkDOTextures.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkDOVolumeTexture);

namespace
{
// Copies one brick of a volume of `components` interleaved components into
// floats, each normalised to its own range. Infinities clamp to 0 and 1, NaN
// stays NaN (empty space in the shaders).
template<typename T>
void CopyBrick(const T* source, const int dims[3], int components, const std::array<int, 3>& offset,
  const std::array<int, 3>& size, const std::vector<vtkDOScalarNormalization>& normalize,
  float* out)
{
  for (int k = 0; k < size[2]; ++k)
  {
    for (int j = 0; j < size[1]; ++j)
    {
      const T* row = source +
        ((static_cast<size_t>(offset[2] + k) * dims[1] + offset[1] + j) * dims[0] + offset[0]) *
          components;
      for (int i = 0; i < size[0] * components; ++i)
      {
        const double v = static_cast<double>(row[i]);
        *out++ = std::isnan(v)
          ? std::numeric_limits<float>::quiet_NaN()
          : static_cast<float>(std::min(1.0, std::max(0.0, normalize[i % components](v))));
      }
    }
  }
}

// Range that direct colour components are normalised over: the type's for
// integers (0..255 for unsigned char), [0, 1] for floating point.
void DirectColorRange(vtkDataArray* scalars, double range[2])
{
  const int type = scalars->GetDataType();
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    range[0] = 0.0;
    range[1] = 1.0;
    return;
  }
  range[0] = std::max(0.0, scalars->GetDataTypeMin());
  range[1] = scalars->GetDataTypeMax();
}
}

vtkDOVolumeTexture::~vtkDOVolumeTexture() = default;

bool vtkDOVolumeTexture::ComputeBrickGrid(
  const int dims[3], int maxSide, double maxBytes, BrickGrid& grid)
{
  // Brick b along an axis covers voxels [b * step, (b + 1) * step]: step + 1
  // voxels, the last shared with the next brick. Few grids are possible, so
  // all are tried: the fewest bricks win, then the smallest brick.
  bool found = false;
  double bestBytes = 0.0;
  const int most = MaximumNumberOfBricks;
  for (int nx = 1; nx <= most; ++nx)
  {
    for (int ny = 1; nx * ny <= most; ++ny)
    {
      for (int nz = 1; nx * ny * nz <= most; ++nz)
      {
        const int n[3] = { nx, ny, nz };
        BrickGrid g;
        double bytes = 4.0;
        bool fits = true;
        for (int a = 0; a < 3; ++a)
        {
          const int intervals = std::max(1, dims[a] - 1);
          g.Step[a] = (intervals + n[a] - 1) / n[a];
          g.Counts[a] = (intervals + g.Step[a] - 1) / g.Step[a];
          const int side = std::min(g.Step[a] + 1, dims[a]);
          fits = fits && side <= maxSide && g.Counts[a] == n[a];
          bytes *= side;
        }
        if (!fits || bytes > maxBytes)
        {
          continue;
        }
        const int count = g.GetNumberOfBricks();
        if (!found || count < grid.GetNumberOfBricks() ||
          (count == grid.GetNumberOfBricks() && bytes < bestBytes))
        {
          grid = g;
          bestBytes = bytes;
          found = true;
        }
      }
    }
  }
  return found;
}

bool vtkDOVolumeTexture::Update(vtkOpenGLRenderWindow* context, vtkImageData* image,
  vtkDataArray* scalars, bool linearInterpolation, double brickMemoryLimitBytes, bool directColor,
  std::string& error)
{
  int dims[3];
  image->GetDimensions(dims);
  const bool changed = this->Bricks.empty() || !this->Bricks[0].Texture->GetHandle() ||
    scalars != this->UploadedArray || scalars->GetMTime() > this->UploadTime ||
    image->GetMTime() > this->UploadTime || !std::equal(dims, dims + 3, this->UploadedDimensions) ||
    brickMemoryLimitBytes != this->BrickMemoryLimit || directColor != this->DirectColor;
  if (changed &&
    !this->Upload(
      context, scalars, dims, linearInterpolation, brickMemoryLimitBytes, directColor, error))
  {
    return false;
  }
  for (Brick& brick : this->Bricks)
  {
    if (brick.Texture->GetLinearMagnification() != linearInterpolation)
    {
      vtkDOTextures::SetSampling(brick.Texture, context, linearInterpolation);
      vtkDOTextures::SendParameters(brick.Texture);
    }
  }
  return true;
}

bool vtkDOVolumeTexture::Upload(vtkOpenGLRenderWindow* context, vtkDataArray* scalars,
  const int dims[3], bool linear, double brickMemoryLimitBytes, bool directColor,
  std::string& error)
{
  this->ReleaseGraphicsResources(context);
  const int components = std::min(4, std::max(1, scalars->GetNumberOfComponents()));
  if (scalars->GetNumberOfComponents() > 4)
  {
    error = "The scalars have " + std::to_string(scalars->GetNumberOfComponents()) +
      " components; at most 4 are supported.";
    return false;
  }
  const int maxSide = vtkTextureObject::GetMaximumTextureSize3D(context);
  BrickGrid grid;
  if (!ComputeBrickGrid(
        dims, maxSide > 0 ? maxSide : 2048, brickMemoryLimitBytes / components, grid))
  {
    std::ostringstream message;
    message << "Volume of " << dims[0] << "x" << dims[1] << "x" << dims[2]
            << " voxels needs more than " << MaximumNumberOfBricks << " bricks of at most "
            << maxSide << " voxels per side and " << brickMemoryLimitBytes / (1024.0 * 1024.0)
            << " MiB each; raise BrickMemoryLimit or resample the volume.";
    error = message.str();
    return false;
  }

  // The transfer functions span the finite values; infinities are clamped
  // to them and NaN stays NaN, which the shaders treat as empty space.
  std::vector<vtkDOScalarNormalization> normalisation;
  for (int c = 0; c < components; ++c)
  {
    double* range = this->ScalarRanges[c].data();
    if (directColor && c < 3)
    {
      DirectColorRange(scalars, range);
    }
    else
    {
      scalars->GetFiniteRange(range, c);
    }
    if (!(range[0] <= range[1]))
    {
      range[0] = 0.0;
      range[1] = 1.0;
    }
    normalisation.emplace_back(range);
  }

  std::vector<float> values;
  for (int bz = 0; bz < grid.Counts[2]; ++bz)
  {
    for (int by = 0; by < grid.Counts[1]; ++by)
    {
      for (int bx = 0; bx < grid.Counts[0]; ++bx)
      {
        Brick brick;
        const int b[3] = { bx, by, bz };
        size_t count = 1;
        for (int a = 0; a < 3; ++a)
        {
          brick.Offset[a] = b[a] * grid.Step[a];
          brick.Size[a] = std::min(grid.Step[a], dims[a] - 1 - brick.Offset[a]) + 1;
          brick.Size[a] = std::min(brick.Size[a], dims[a]);
          count *= static_cast<size_t>(brick.Size[a]);
        }
        values.resize(count * components);
        void* source = scalars->GetVoidPointer(0);
        switch (scalars->GetDataType())
        {
          vtkTemplateMacro(CopyBrick(static_cast<const VTK_TT*>(source), dims, components,
            brick.Offset, brick.Size, normalisation, values.data()));
          default:
            error = std::string("Unsupported scalar type ") + scalars->GetDataTypeAsString() + ".";
            this->ReleaseGraphicsResources(context);
            return false;
        }
        brick.Texture = vtkSmartPointer<vtkTextureObject>::New();
        if (!vtkDOTextures::Create3D(brick.Texture, context, brick.Size.data(), components,
              VTK_FLOAT, values.data(), linear))
        {
          error = "Could not create the 3D texture of the volume (brick of " +
            std::to_string(brick.Size[0]) + "x" + std::to_string(brick.Size[1]) + "x" +
            std::to_string(brick.Size[2]) + "); lower BrickMemoryLimit.";
          this->ReleaseGraphicsResources(context);
          return false;
        }
        this->Bricks.push_back(brick);
      }
    }
  }
  this->Grid = grid;
  this->BrickMemoryLimit = brickMemoryLimitBytes;
  this->UploadedArray = scalars;
  this->NumberOfComponents = components;
  this->DirectColor = directColor;
  std::copy(dims, dims + 3, this->UploadedDimensions);
  this->UploadTime.Modified();
  ++this->UploadCount;
  return true;
}

vtkTextureObject* vtkDOVolumeTexture::GetTexture(int brick)
{
  return brick >= 0 && brick < this->GetNumberOfBricks() ? this->Bricks[brick].Texture.Get()
                                                         : nullptr;
}

void vtkDOVolumeTexture::GetBrickTransform(int brick, float scale[3], float shift[3]) const
{
  // Voxel coordinate v = p * dims - 1/2; in the brick (v - offset + 1/2) / size.
  const Brick& b = this->Bricks[brick];
  for (int a = 0; a < 3; ++a)
  {
    scale[a] = static_cast<float>(double(this->UploadedDimensions[a]) / b.Size[a]);
    shift[a] = static_cast<float>(-double(b.Offset[a]) / b.Size[a]);
  }
}

void vtkDOVolumeTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  for (Brick& brick : this->Bricks)
  {
    brick.Texture->ReleaseGraphicsResources(window);
  }
  this->Bricks.clear();
  this->UploadedArray = nullptr;
}

void vtkDOVolumeTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int c = 0; c < this->NumberOfComponents; ++c)
  {
    os << indent << "ScalarRange " << c << ": " << this->ScalarRanges[c][0] << " "
       << this->ScalarRanges[c][1] << "\n";
  }
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "DirectColor: " << this->DirectColor << "\n";
  os << indent << "UploadCount: " << this->UploadCount << "\n";
  os << indent << "UploadedDimensions: " << this->UploadedDimensions[0] << " "
     << this->UploadedDimensions[1] << " " << this->UploadedDimensions[2] << "\n";
  os << indent << "Bricks: " << this->Grid.Counts[0] << " x " << this->Grid.Counts[1] << " x "
     << this->Grid.Counts[2] << ", step " << this->Grid.Step[0] << " " << this->Grid.Step[1] << " "
     << this->Grid.Step[2] << "\n";
  os << indent << "BrickMemoryLimit: " << this->BrickMemoryLimit << " bytes\n";
}
