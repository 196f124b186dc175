#include "vtkDOVolumeTexture.h"

#include "vtkDOScalarNormalization.h"
#include "vtkDOTextures.h"
#include "vtkDOUploadProgress.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

vtkStandardNewMacro(vtkDOVolumeTexture);

namespace
{
// Copies a box of a volume of `components` interleaved components into
// floats, each normalised to its own range, rows in parallel. Infinities clamp
// to 0 and 1, NaN stays NaN (empty space in the shaders).
template<typename T>
void CopyBox(const T* source, const int dims[3], int components, const std::array<int, 3>& offset,
  const std::array<int, 3>& size, const std::vector<vtkDOScalarNormalization>& normalize,
  float* out)
{
  const vtkIdType rowValues = static_cast<vtkIdType>(size[0]) * components;
  vtkSMPTools::For(0, static_cast<vtkIdType>(size[1]) * size[2],
    [&](vtkIdType firstRow, vtkIdType endRow)
    {
      for (vtkIdType r = firstRow; r < endRow; ++r)
      {
        const vtkIdType k = r / size[1], j = r % size[1];
        const T* row = source +
          ((static_cast<size_t>(offset[2] + k) * dims[1] + offset[1] + j) * dims[0] + offset[0]) *
            components;
        float* o = out + r * rowValues;
        for (vtkIdType i = 0; i < rowValues; ++i)
        {
          const double v = static_cast<double>(row[i]);
          o[i] = std::isnan(v)
            ? std::numeric_limits<float>::quiet_NaN()
            : static_cast<float>(std::min(1.0, std::max(0.0, normalize[i % components](v))));
        }
      }
    });
}

// Range of component `component` over its finite values (NaN and infinities
// left out; min > max when there is none), as vtkDataArray::GetFiniteRange
// gives it, but in blocks of tuples in parallel and with progress between
// them: VTK 9.2's range (ParaView 5.11's build, Sequential SMP backend) takes
// about 30 times as long as this loop.
template<typename T>
void FiniteRange(const T* values, vtkIdType tuples, int components, int component, double range[2],
  vtkDOUploadProgress* progress)
{
  constexpr vtkIdType block = 65536;
  const vtkIdType blocks = (tuples + block - 1) / block;
  std::vector<std::array<T, 2>> ranges(blocks);
  std::vector<char> found(blocks, 0);
  vtkDOUploadProgress::For(progress, blocks,
    vtkDOUploadProgress::RangeCost * static_cast<double>(tuples) / std::max<vtkIdType>(1, blocks),
    [&](vtkIdType first, vtkIdType end)
    {
      for (vtkIdType b = first; b < end; ++b)
      {
        const vtkIdType endTuple = std::min(tuples, (b + 1) * block);
        T lo = T(), hi = T();
        bool any = false;
        for (vtkIdType t = b * block; t < endTuple; ++t)
        {
          const T v = values[t * components + component];
          if constexpr (std::is_floating_point<T>::value)
          {
            if (!std::isfinite(v))
            {
              continue;
            }
          }
          lo = any ? std::min(lo, v) : v;
          hi = any ? std::max(hi, v) : v;
          any = true;
        }
        ranges[b] = { { lo, hi } };
        found[b] = any;
      }
    });
  bool any = false;
  T lo = T(), hi = T();
  for (vtkIdType b = 0; b < blocks; ++b)
  {
    if (found[b])
    {
      lo = any ? std::min(lo, ranges[b][0]) : ranges[b][0];
      hi = any ? std::max(hi, ranges[b][1]) : ranges[b][1];
      any = true;
    }
  }
  range[0] = any ? static_cast<double>(lo) : VTK_DOUBLE_MAX;
  range[1] = any ? static_cast<double>(hi) : VTK_DOUBLE_MIN;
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

bool vtkDOVolumeTexture::NeedsUpload(
  vtkImageData* image, vtkDataArray* scalars, double brickMemoryLimitBytes, bool directColor) const
{
  int dims[3];
  image->GetDimensions(dims);
  return this->Bricks.empty() || !this->Bricks[0].Texture->GetHandle() ||
    scalars != this->UploadedArray || scalars->GetMTime() > this->UploadTime ||
    image->GetMTime() > this->UploadTime || !std::equal(dims, dims + 3, this->UploadedDimensions) ||
    brickMemoryLimitBytes != this->BrickMemoryLimit || directColor != this->DirectColor;
}

bool vtkDOVolumeTexture::Update(vtkOpenGLRenderWindow* context, vtkImageData* image,
  vtkDataArray* scalars, bool linearInterpolation, double brickMemoryLimitBytes, bool directColor,
  std::string& error, vtkDOUploadProgress* progress)
{
  int dims[3];
  image->GetDimensions(dims);
  if (this->NeedsUpload(image, scalars, brickMemoryLimitBytes, directColor) &&
    !this->Upload(context, scalars, dims, linearInterpolation, brickMemoryLimitBytes, directColor,
      error, progress))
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
  std::string& error, vtkDOUploadProgress* progress)
{
  this->ReleaseGraphicsResources(context);
  const int components = std::min(4, std::max(1, scalars->GetNumberOfComponents()));
  if (scalars->GetNumberOfComponents() > 4)
  {
    error = "The scalars have " + std::to_string(scalars->GetNumberOfComponents()) +
      " components; at most 4 are supported.";
    return false;
  }
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(static_cast<void>(sizeof(VTK_TT)));
    default:
      error = std::string("Unsupported scalar type ") + scalars->GetDataTypeAsString() + ".";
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
      switch (scalars->GetDataType())
      {
        vtkTemplateMacro(FiniteRange(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
          scalars->GetNumberOfTuples(), scalars->GetNumberOfComponents(), c, range, progress));
      }
    }
    if (!(range[0] <= range[1]))
    {
      range[0] = 0.0;
      range[1] = 1.0;
    }
    normalisation.emplace_back(range);
  }

  // Each brick is allocated, then filled slab by slab of z-slices: the
  // floats of one slab at a time (UploadChunkBytes, not the whole brick) and
  // progress between slabs.
  void* source = scalars->GetVoidPointer(0);
  std::vector<float> values;
  for (int bz = 0; bz < grid.Counts[2]; ++bz)
  {
    for (int by = 0; by < grid.Counts[1]; ++by)
    {
      for (int bx = 0; bx < grid.Counts[0]; ++bx)
      {
        Brick brick;
        const int b[3] = { bx, by, bz };
        for (int a = 0; a < 3; ++a)
        {
          brick.Offset[a] = b[a] * grid.Step[a];
          brick.Size[a] = std::min(grid.Step[a], dims[a] - 1 - brick.Offset[a]) + 1;
          brick.Size[a] = std::min(brick.Size[a], dims[a]);
        }
        brick.Texture = vtkSmartPointer<vtkTextureObject>::New();
        vtkDOTextures::SetSampling(brick.Texture, context, linear);
        if (!brick.Texture->Allocate3D(
              brick.Size[0], brick.Size[1], brick.Size[2], components, VTK_FLOAT))
        {
          error = "Could not create the 3D texture of the volume (brick of " +
            std::to_string(brick.Size[0]) + "x" + std::to_string(brick.Size[1]) + "x" +
            std::to_string(brick.Size[2]) + "); lower BrickMemoryLimit.";
          this->ReleaseGraphicsResources(context);
          return false;
        }
        const double brickValues =
          static_cast<double>(brick.Size[0]) * brick.Size[1] * brick.Size[2] * components;
        if (progress)
        {
          progress->Advance(vtkDOUploadProgress::AllocationCost * brickValues);
        }
        const size_t sliceValues = static_cast<size_t>(brick.Size[0]) * brick.Size[1] * components;
        const int slab = static_cast<int>(std::min<double>(brick.Size[2],
          std::max(1.0, std::floor(UploadChunkBytes / (sizeof(float) * sliceValues)))));
        values.resize(sliceValues * slab);
        const unsigned int format = brick.Texture->GetFormat(VTK_FLOAT, components, false);
        brick.Texture->Activate();
        vtkOpenGLState* state = context->GetState();
        state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (int z = 0; z < brick.Size[2]; z += slab)
        {
          const std::array<int, 3> offset = { brick.Offset[0], brick.Offset[1],
            brick.Offset[2] + z };
          const std::array<int, 3> size = { brick.Size[0], brick.Size[1],
            std::min(slab, brick.Size[2] - z) };
          switch (scalars->GetDataType())
          {
            vtkTemplateMacro(CopyBox(static_cast<const VTK_TT*>(source), dims, components, offset,
              size, normalisation, values.data()));
          }
          glTexSubImage3D(
            GL_TEXTURE_3D, 0, 0, 0, z, size[0], size[1], size[2], format, GL_FLOAT, values.data());
          if (progress)
          {
            progress->Advance(vtkDOUploadProgress::TextureCost * components *
              (static_cast<double>(size[0]) * size[1] * size[2]));
          }
        }
        brick.Texture->Deactivate();
        vtkDOTextures::SendParameters(brick.Texture);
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
