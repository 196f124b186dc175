#include "vtkDOInputAdaptor.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkDOInputAdaptor);

namespace
{
// Per voxel of an n[0] x n[1] x n[2] grid, whether the mask is non-zero
// there or at a neighbour (its 3^3 block), so that an interpolated mask value
// there can be above 0: the mask, then a one-voxel dilation along each axis.
std::vector<unsigned char> KeptByMask(vtkDataArray* mask, const int n[3])
{
  const vtkIdType count = static_cast<vtkIdType>(n[0]) * n[1] * n[2];
  std::vector<unsigned char> kept(count), next(count);
  for (vtkIdType v = 0; v < count; ++v)
  {
    kept[v] = mask->GetComponent(v, 0) != 0.0 ? 1 : 0;
  }
  const vtkIdType strides[3] = { 1, n[0], static_cast<vtkIdType>(n[0]) * n[1] };
  for (int a = 0; a < 3; ++a)
  {
    for (vtkIdType v = 0; v < count; ++v)
    {
      const int index = static_cast<int>((v / strides[a]) % n[a]);
      next[v] = kept[v] | (index > 0 ? kept[v - strides[a]] : 0) |
        (index + 1 < n[a] ? kept[v + strides[a]] : 0);
    }
    kept.swap(next);
  }
  return kept;
}
}

vtkDOInputAdaptor::vtkDOInputAdaptor() = default;
vtkDOInputAdaptor::~vtkDOInputAdaptor() = default;

vtkMTimeType vtkDOInputAdaptor::SourceTime(
  vtkImageData* input, vtkDataArray* scalars, vtkImageData* mask)
{
  vtkMTimeType time = std::max(input->GetMTime(), scalars->GetMTime());
  if (mask)
  {
    time = std::max(time, mask->GetMTime());
    if (vtkDataArray* values = mask->GetPointData()->GetScalars())
    {
      time = std::max(time, values->GetMTime());
    }
  }
  if (vtkUnsignedCharArray* ghosts = input->GetPointGhostArray())
  {
    time = std::max(time, ghosts->GetMTime());
  }
  if (vtkUnsignedCharArray* ghosts = input->GetCellGhostArray())
  {
    time = std::max(time, ghosts->GetMTime());
  }
  return time;
}

bool vtkDOInputAdaptor::Update(
  vtkImageData* input, vtkDataArray* scalars, bool cellData, vtkImageData* mask, std::string& error)
{
  vtkUnsignedCharArray* pointGhosts = input->GetPointGhostArray();
  vtkUnsignedCharArray* cellGhosts = input->GetCellGhostArray();
  vtkDataArray* maskValues = mask ? mask->GetPointData()->GetScalars() : nullptr;
  if (mask)
  {
    int maskDims[3], dims[3];
    mask->GetDimensions(maskDims);
    input->GetDimensions(dims);
    for (int a = 0; a < 3; ++a)
    {
      dims[a] -= cellData ? 1 : 0;
    }
    if (!maskValues || !std::equal(dims, dims + 3, maskDims))
    {
      error = "The mask input needs point scalars on the volume's grid (" +
        std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
        " values); it has " +
        (maskValues ? std::to_string(maskDims[0]) + "x" + std::to_string(maskDims[1]) + "x" +
              std::to_string(maskDims[2])
                    : std::string("no scalars")) +
        ".";
      return false;
    }
  }
  if (!cellData && !pointGhosts && !cellGhosts && !mask)
  {
    this->Image = input;
    this->Scalars = scalars;
    this->Blanked = false;
    this->BlankedScalars = nullptr;
    this->LastInput = nullptr;
    this->LastMask = nullptr;
    return true;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (cellData && (dims[0] < 3 || dims[1] < 3 || dims[2] < 3))
  {
    error = "Cell scalars need at least 2 cells along each axis; the input has " +
      std::to_string(dims[0] - 1) + "x" + std::to_string(dims[1] - 1) + "x" +
      std::to_string(dims[2] - 1) + ".";
    return false;
  }
  if (input == this->LastInput && scalars == this->LastScalars && cellData == this->LastCellData &&
    mask == this->LastMask && SourceTime(input, scalars, mask) <= this->BuildTime)
  {
    return true; // unchanged since it was adapted
  }

  // The grid: the input's, or its cells' centres.
  vtkImageData* adapted = this->Adapted;
  adapted->Initialize();
  int n[3] = { dims[0], dims[1], dims[2] };
  if (cellData)
  {
    const int* extent = input->GetExtent();
    double origin[3];
    input->TransformContinuousIndexToPhysicalPoint(
      extent[0] + 0.5, extent[2] + 0.5, extent[4] + 0.5, origin);
    for (int& v : n)
    {
      --v;
    }
    adapted->SetExtent(0, n[0] - 1, 0, n[1] - 1, 0, n[2] - 1);
    adapted->SetOrigin(origin);
    adapted->SetSpacing(input->GetSpacing());
    adapted->SetDirectionMatrix(input->GetDirectionMatrix());
  }
  else
  {
    adapted->CopyStructure(input);
  }

  // The values: the array itself, or a copy with NaN where a ghost flag is
  // set on the voxel's point or on the cell it is the first corner of (the
  // last layer of points takes the last cells' flags), as VTK 9.2's blanking.
  vtkDataArray* values = scalars;
  this->Blanked = false;
  if (pointGhosts || cellGhosts || mask)
  {
    vtkSmartPointer<vtkDataArray> copy;
    if (scalars->GetDataType() == VTK_DOUBLE)
    {
      copy = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else
    {
      copy = vtkSmartPointer<vtkFloatArray>::New();
    }
    const int components = scalars->GetNumberOfComponents();
    copy->SetName(scalars->GetName());
    copy->SetNumberOfComponents(components);
    copy->SetNumberOfTuples(static_cast<vtkIdType>(n[0]) * n[1] * n[2]);
    const unsigned char* pointFlags = pointGhosts ? pointGhosts->GetPointer(0) : nullptr;
    const unsigned char* cellFlags = cellGhosts ? cellGhosts->GetPointer(0) : nullptr;
    const int cells[3] = { dims[0] - 1, dims[1] - 1, dims[2] - 1 };
    const std::vector<unsigned char> keptByMask =
      maskValues ? KeptByMask(maskValues, n) : std::vector<unsigned char>();
    std::atomic<bool> anyBlank(false);
    vtkSMPTools::For(0, static_cast<vtkIdType>(n[1]) * n[2],
      [&](vtkIdType firstRow, vtkIdType endRow)
      {
        bool blankSeen = false;
        for (vtkIdType row = firstRow; row < endRow; ++row)
        {
          const int j = static_cast<int>(row % n[1]), k = static_cast<int>(row / n[1]);
          for (int i = 0; i < n[0]; ++i)
          {
            // The voxel's point and the cell it starts, on the input's grids.
            const vtkIdType point = (static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i;
            const vtkIdType cell = (static_cast<vtkIdType>(std::min(k, cells[2] - 1)) * cells[1] +
                                     std::min(j, cells[1] - 1)) *
                cells[0] +
              std::min(i, cells[0] - 1);
            const vtkIdType out = (static_cast<vtkIdType>(k) * n[1] + j) * n[0] + i;
            const bool blank = (pointFlags && pointFlags[point] != 0) ||
              (cellFlags && cellFlags[cell] != 0) || (!keptByMask.empty() && !keptByMask[out]);
            const vtkIdType in = cellData ? cell : point;
            for (int c = 0; c < components; ++c)
            {
              copy->SetComponent(out, c,
                blank ? std::numeric_limits<double>::quiet_NaN() : scalars->GetComponent(in, c));
            }
            blankSeen = blankSeen || blank;
          }
        }
        if (blankSeen)
        {
          anyBlank = true;
        }
      });
    this->Blanked = anyBlank;
    this->BlankedScalars = copy;
    values = copy;
  }
  else
  {
    this->BlankedScalars = nullptr;
  }
  adapted->GetPointData()->SetScalars(values);
  adapted->Modified();
  this->Image = adapted;
  this->Scalars = values;
  this->LastInput = input;
  this->LastScalars = scalars;
  this->LastCellData = cellData;
  this->LastMask = mask;
  this->BuildTime = SourceTime(input, scalars, mask);
  return true;
}

void vtkDOInputAdaptor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Adapted: " << (this->Image && this->Image == this->Adapted.Get()) << "\n";
  os << indent << "Blanked: " << this->Blanked << "\n";
}
