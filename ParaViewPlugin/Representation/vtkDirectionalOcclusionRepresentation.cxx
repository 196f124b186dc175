#include "vtkDirectionalOcclusionRepresentation.h"

#include "vtkBoundingBox.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutlineSource.h"
#include "vtkPVLODVolume.h"
#include "vtkPVPlane.h"
#include "vtkPVRenderView.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkDirectionalOcclusionRepresentation);

//----------------------------------------------------------------------------
vtkDirectionalOcclusionRepresentation::vtkDirectionalOcclusionRepresentation()
{
  this->VolumeMapper = vtkSmartPointer<vtkDirectionalOcclusionVolumeMapper>::New();
  for (auto& plane : this->MapperPlanes)
  {
    plane = vtkSmartPointer<vtkPlane>::New();
  }
}

//----------------------------------------------------------------------------
vtkDirectionalOcclusionRepresentation::~vtkDirectionalOcclusionRepresentation() = default;

//----------------------------------------------------------------------------
vtkDirectionalOcclusionVolumeMapper*
vtkDirectionalOcclusionRepresentation::GetDirectionalOcclusionMapper()
{
  return static_cast<vtkDirectionalOcclusionVolumeMapper*>(this->VolumeMapper.Get());
}

//----------------------------------------------------------------------------
void vtkDirectionalOcclusionRepresentation::SetConeAngle(double angle)
{
  const bool before = this->SettingsAllowPieces();
  this->GetDirectionalOcclusionMapper()->SetConeAngle(angle);
  this->NotePieceSettings(before);
}

double vtkDirectionalOcclusionRepresentation::GetConeAngle()
{
  return this->GetDirectionalOcclusionMapper()->GetConeAngle();
}

void vtkDirectionalOcclusionRepresentation::SetSampleDistance(double distance)
{
  this->GetDirectionalOcclusionMapper()->SetSampleDistance(distance);
}

double vtkDirectionalOcclusionRepresentation::GetSampleDistance()
{
  return this->GetDirectionalOcclusionMapper()->GetSampleDistance();
}

void vtkDirectionalOcclusionRepresentation::SetKernelSamples(int samples)
{
  this->GetDirectionalOcclusionMapper()->SetKernelSamples(samples);
}

int vtkDirectionalOcclusionRepresentation::GetKernelSamples()
{
  return this->GetDirectionalOcclusionMapper()->GetKernelSamples();
}

void vtkDirectionalOcclusionRepresentation::SetOcclusionMode(int mode)
{
  const bool before = this->SettingsAllowPieces();
  this->GetDirectionalOcclusionMapper()->SetOcclusionMode(mode);
  this->NotePieceSettings(before);
}

int vtkDirectionalOcclusionRepresentation::GetOcclusionMode()
{
  return this->GetDirectionalOcclusionMapper()->GetOcclusionMode();
}

void vtkDirectionalOcclusionRepresentation::SetDirectionalOcclusion(bool on)
{
  const bool before = this->SettingsAllowPieces();
  this->GetDirectionalOcclusionMapper()->SetDirectionalOcclusion(on);
  this->NotePieceSettings(before);
}

bool vtkDirectionalOcclusionRepresentation::GetDirectionalOcclusion()
{
  return this->GetDirectionalOcclusionMapper()->GetDirectionalOcclusion();
}

void vtkDirectionalOcclusionRepresentation::SetShadowingLights(int count)
{
  const bool before = this->SettingsAllowPieces();
  this->GetDirectionalOcclusionMapper()->SetShadowingLights(count);
  this->NotePieceSettings(before);
}

int vtkDirectionalOcclusionRepresentation::GetShadowingLights()
{
  return this->GetDirectionalOcclusionMapper()->GetShadowingLights();
}

void vtkDirectionalOcclusionRepresentation::SetLightConeAngle(double angle)
{
  this->GetDirectionalOcclusionMapper()->SetLightConeAngle(angle);
}

double vtkDirectionalOcclusionRepresentation::GetLightConeAngle()
{
  return this->GetDirectionalOcclusionMapper()->GetLightConeAngle();
}

void vtkDirectionalOcclusionRepresentation::SetBlendMode(int mode)
{
  const bool before = this->SettingsAllowPieces();
  this->Superclass::SetBlendMode(mode);
  this->NotePieceSettings(before);
}

void vtkDirectionalOcclusionRepresentation::SetDistributeVolume(bool on)
{
  if (this->DistributeVolume != on)
  {
    this->DistributeVolume = on;
    this->MarkModified();
  }
}

void vtkDirectionalOcclusionRepresentation::SetTextureMemoryLimit(int mebibytes)
{
  this->GetDirectionalOcclusionMapper()->SetTextureMemoryLimit(mebibytes);
}

int vtkDirectionalOcclusionRepresentation::GetTextureMemoryLimit()
{
  return this->GetDirectionalOcclusionMapper()->GetTextureMemoryLimit();
}

bool vtkDirectionalOcclusionRepresentation::SettingsAllowPieces()
{
  vtkDirectionalOcclusionVolumeMapper* mapper = this->GetDirectionalOcclusionMapper();
  if (mapper->GetBlendMode() != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    return false; // IceT blends the pieces' images "over", not by maximum or sum
  }
  // Plain compositing needs nothing shared; directional occlusion shares
  // the straight lines only, and not the lights' own cones.
  return !mapper->GetDirectionalOcclusion() ||
    (mapper->GetConeAngle() > 0.0 &&
      mapper->GetOcclusionMode() == vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES &&
      mapper->GetShadowingLights() == 0);
}

void vtkDirectionalOcclusionRepresentation::NotePieceSettings(bool before)
{
  if (before != this->SettingsAllowPieces())
  {
    this->MarkModified(); // gather, or stop gathering
  }
}

//----------------------------------------------------------------------------
void vtkDirectionalOcclusionRepresentation::SetClipPlane(int index, vtkImplicitFunction* function)
{
  if (index < 0 || index >= NumberOfClipPlanes)
  {
    vtkErrorMacro("Clip plane index " << index << " is not in [0, " << NumberOfClipPlanes << ").");
    return;
  }
  vtkPlane* plane = vtkPlane::SafeDownCast(function);
  if (function && !plane)
  {
    vtkWarningMacro("Clip plane " << index + 1 << ": a " << function->GetClassName()
                                  << " is not a plane; ignored.");
  }
  this->ClipPlanes[index] = plane;
}

//----------------------------------------------------------------------------
void vtkDirectionalOcclusionRepresentation::SetUseClipPlane(int index, bool use)
{
  if (index < 0 || index >= NumberOfClipPlanes)
  {
    vtkErrorMacro("Clip plane index " << index << " is not in [0, " << NumberOfClipPlanes << ").");
    return;
  }
  this->UseClipPlanes[index] = use;
}

//----------------------------------------------------------------------------
bool vtkDirectionalOcclusionRepresentation::AddToView(vtkView* view)
{
  if (auto* renderView = vtkPVRenderView::SafeDownCast(view))
  {
    renderView->SetUseDepthPeelingForVolumes(false);
  }
  return this->Superclass::AddToView(view);
}

int vtkDirectionalOcclusionRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->HasLocalData = true;
  this->DrawsPiecesApart = false;
  this->LastNumberOfGatheredPieces = 1;
  this->LastGatherTime = 0.0;
  vtkDirectionalOcclusionVolumeMapper* mapper = this->GetDirectionalOcclusionMapper();
  mapper->SetController(nullptr);
  mapper->SetWholeBounds(nullptr);
  mapper->SetPieceExtent(nullptr);
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  // Every data-server rank executes this with its input connected; the
  // client (no input) never has more than one process in its controller.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1 &&
    inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    // Decided alike on every rank: the settings are the same everywhere and
    // the extents are shared.
    vtkImageData* piece = vtkImageData::SafeDownCast(this->Cache);
    int extent[6] = { 0, -1, 0, -1, 0, -1 };
    if (piece)
    {
      piece->GetExtent(extent);
    }
    const bool separate = PiecesSeparate(controller, extent);
    if (this->WantsPiecesApart() && separate)
    {
      this->DrawPiecesApart(controller, vtkImageData::GetData(inputVector[0], 0));
    }
    else
    {
      if (!separate)
      {
        vtkLogF(INFO, "Directional Occlusion: the ranks' pieces overlap; gathering them");
      }
      this->GatherPieces();
    }
  }
  return 1;
}

//----------------------------------------------------------------------------
bool vtkDirectionalOcclusionRepresentation::WantsPiecesApart()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 && this->DistributeVolume &&
    this->SettingsAllowPieces();
}

int vtkDirectionalOcclusionRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  if (this->WantsPiecesApart() && !this->UseSeparateOpacityArray)
  {
    for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* info = inputVector[0]->GetInformationObject(i);
      const int ghosts =
        info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
        ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
        : 0;
      info->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), std::max(ghosts, 1));
    }
  }
  return 1;
}

//----------------------------------------------------------------------------
bool vtkDirectionalOcclusionRepresentation::PiecesSeparate(
  vtkMultiProcessController* controller, const int extent[6])
{
  const int size = controller->GetNumberOfProcesses();
  std::vector<int> extents(6 * static_cast<size_t>(size));
  controller->AllGather(extent, extents.data(), 6);
  auto empty = [](const int* e) { return e[0] > e[1] || e[2] > e[3] || e[4] > e[5]; };
  for (int p = 0; p < size; ++p)
  {
    const int* a = &extents[6 * static_cast<size_t>(p)];
    for (int q = p + 1; q < size && !empty(a); ++q)
    {
      const int* b = &extents[6 * static_cast<size_t>(q)];
      bool apart = empty(b);
      for (int axis = 0; axis < 3 && !apart; ++axis)
      {
        apart = a[2 * axis + 1] <= b[2 * axis] || b[2 * axis + 1] <= a[2 * axis];
      }
      if (!apart)
      {
        return false;
      }
    }
  }
  return true;
}

//----------------------------------------------------------------------------
void vtkDirectionalOcclusionRepresentation::DrawPiecesApart(
  vtkMultiProcessController* controller, vtkImageData* input)
{
  vtkDirectionalOcclusionVolumeMapper* mapper = this->GetDirectionalOcclusionMapper();
  vtkImageData* piece = vtkImageData::SafeDownCast(this->Cache);
  mapper->SetPieceExtent(nullptr);
  if (piece && input && piece->GetNumberOfPoints() > 0 && !this->UseSeparateOpacityArray)
  {
    // The superclass cropped the ghost layer off (its extent and bounds are
    // the piece's own, which the ordered compositing takes); the mapper gets
    // it back, told which part is its own.
    int owned[6], ghosted[6];
    piece->GetExtent(owned);
    input->GetExtent(ghosted);
    if (!std::equal(owned, owned + 6, ghosted))
    {
      vtkNew<vtkImageData> withGhosts;
      withGhosts->ShallowCopy(input);
      // The mapper blanks flagged voxels (vtkDOInputAdaptor); these are
      // duplicates of the neighbours' own, drawn by them and read here only.
      withGhosts->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
      withGhosts->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
      mapper->SetInputData(withGhosts);
      mapper->SetPieceExtent(owned);
      this->Cache = withGhosts;
      this->DataSize = withGhosts->GetActualMemorySize();
      piece = withGhosts;
    }
  }
  // The whole image's bounds, so every rank culls the volume alike and
  // takes part in each frame's exchange (vtkDirectionalOcclusionVolumeMapper::SetWholeBounds).
  vtkBoundingBox whole;
  const int* e = this->WholeExtent;
  for (int corner = 0; piece && e[0] <= e[1] && e[2] <= e[3] && e[4] <= e[5] && corner < 8;
       ++corner)
  {
    const double index[3] = { double(e[corner & 1]), double(e[2 + ((corner >> 1) & 1)]),
      double(e[4 + (corner >> 2)]) };
    double x[3];
    piece->TransformContinuousIndexToPhysicalPoint(index, x);
    whole.AddPoint(x);
  }
  double wholeBounds[6];
  whole.GetBounds(wholeBounds);
  mapper->SetController(controller);
  mapper->SetWholeBounds(wholeBounds);
  if (piece && piece->GetNumberOfPoints() == 0)
  {
    // An empty piece still renders (ParaView skips volumes without scalars),
    // so that this rank takes part in the frame: empty arrays of the same names.
    vtkNew<vtkImageData> placeholder;
    placeholder->CopyStructure(piece);
    placeholder->GetPointData()->CopyAllocate(piece->GetPointData(), 0);
    if (!placeholder->GetPointData()->GetScalars() &&
      placeholder->GetPointData()->GetNumberOfArrays() == 0)
    {
      vtkNew<vtkFloatArray> scalars;
      vtkInformation* array = this->GetInputArrayInformation(0);
      scalars->SetName(array && array->Has(vtkDataObject::FIELD_NAME())
          ? array->Get(vtkDataObject::FIELD_NAME())
          : "Scalars");
      placeholder->GetPointData()->SetScalars(scalars);
    }
    this->Cache = placeholder;
    mapper->SetInputData(placeholder);
  }
  this->DrawsPiecesApart = true;
  this->LastNumberOfGatheredPieces = 0;
  const int* x = piece ? piece->GetExtent() : this->WholeExtent;
  const int* own =
    mapper->GetPieceExtent()[0] <= mapper->GetPieceExtent()[1] ? mapper->GetPieceExtent() : x;
  vtkLogF(INFO,
    "Directional Occlusion: rank %d of %d draws its own piece, extent %d-%d %d-%d %d-%d "
    "(with ghosts %d-%d %d-%d %d-%d, %.1f MiB)",
    controller->GetLocalProcessId(), controller->GetNumberOfProcesses(), own[0], own[1], own[2],
    own[3], own[4], own[5], x[0], x[1], x[2], x[3], x[4], x[5], this->DataSize / 1024.0);
}

//----------------------------------------------------------------------------
void vtkDirectionalOcclusionRepresentation::GatherPieces()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int rank = controller->GetLocalProcessId();
  const int size = controller->GetNumberOfProcesses();
  const double start = vtkTimerLog::GetUniversalTime();

  // What this rank holds: its image piece, or an empty image when the input is
  // not one vtkImageData (then the superclass has warned or drawn nothing).
  vtkSmartPointer<vtkImageData> local = vtkImageData::SafeDownCast(this->Cache);
  if (!local)
  {
    local = vtkSmartPointer<vtkImageData>::New();
  }
  // The extents travel on their own, so the merge does not depend on how the
  // communicator marshals an image's extent.
  int extent[6];
  local->GetExtent(extent);
  std::vector<int> extents(6 * static_cast<size_t>(size));
  controller->Gather(extent, extents.data(), 6, 0);
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  controller->Gather(local, received, 0);

  if (rank == 0)
  {
    std::vector<vtkSmartPointer<vtkImageData>> pieces;
    for (int p = 0; p < size; ++p)
    {
      vtkSmartPointer<vtkImageData> piece =
        p == 0 ? local.Get() : vtkImageData::SafeDownCast(received[static_cast<size_t>(p)]);
      if (!piece)
      {
        continue;
      }
      if (p != 0)
      {
        // Put the piece back at the extent it had on its own rank.
        vtkNew<vtkImageData> placed;
        placed->ShallowCopy(piece);
        placed->SetExtent(&extents[6 * static_cast<size_t>(p)]);
        piece = placed;
      }
      pieces.push_back(piece);
    }
    vtkSmartPointer<vtkImageData> merged = MergePieces(pieces);
    this->Cache = merged;
    this->VolumeMapper->SetInputData(merged);
    merged->GetBounds(this->DataBounds);
    this->OutlineSource->SetBounds(this->DataBounds);
    this->OutlineSource->Update();
    this->DataSize = merged->GetActualMemorySize();
    this->HasLocalData = merged->GetNumberOfPoints() > 0;
  }
  else
  {
    vtkNew<vtkImageData> empty;
    this->Cache = empty;
    this->VolumeMapper->SetInputData(empty);
    vtkMath::UninitializeBounds(this->DataBounds);
    this->DataSize = 0;
    this->HasLocalData = false;
  }
  this->LastNumberOfGatheredPieces = size;
  this->LastGatherTime = 1000.0 * (vtkTimerLog::GetUniversalTime() - start);
  vtkLogF(INFO, "Directional Occlusion: gathered %d pieces onto rank 0 in %.1f ms (%.1f MiB here)",
    size, this->LastGatherTime, this->DataSize / 1024.0);
}

//----------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> vtkDirectionalOcclusionRepresentation::MergePieces(
  const std::vector<vtkSmartPointer<vtkImageData>>& pieces)
{
  auto merged = vtkSmartPointer<vtkImageData>::New();
  vtkImageData* reference = nullptr;
  int whole[6] = { 0, -1, 0, -1, 0, -1 };
  for (vtkImageData* piece : pieces)
  {
    const int* e = piece->GetExtent();
    if (e[0] > e[1] || e[2] > e[3] || e[4] > e[5] || !piece->GetPointData())
    {
      continue;
    }
    if (!reference)
    {
      reference = piece;
      std::copy(e, e + 6, whole);
    }
    for (int a = 0; a < 3; ++a)
    {
      whole[2 * a] = std::min(whole[2 * a], e[2 * a]);
      whole[2 * a + 1] = std::max(whole[2 * a + 1], e[2 * a + 1]);
    }
  }
  if (!reference)
  {
    return merged;
  }
  merged->SetExtent(whole);
  merged->SetOrigin(reference->GetOrigin());
  merged->SetSpacing(reference->GetSpacing());
  merged->SetDirectionMatrix(reference->GetDirectionMatrix());
  const vtkIdType nx = whole[1] - whole[0] + 1;
  const vtkIdType ny = whole[3] - whole[2] + 1;
  const vtkIdType nz = whole[5] - whole[4] + 1;

  vtkPointData* referencePD = reference->GetPointData();
  vtkDataArray* referenceScalars = referencePD->GetScalars();
  for (int i = 0; i < referencePD->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* source = referencePD->GetArray(i);
    if (!source || !source->GetName() ||
      std::strcmp(source->GetName(), vtkDataSetAttributes::GhostArrayName()) == 0)
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> target = vtk::TakeSmartPointer(source->NewInstance());
    target->SetName(source->GetName());
    target->SetNumberOfComponents(source->GetNumberOfComponents());
    target->SetNumberOfTuples(nx * ny * nz);
    target->Fill(0.0);
    const int components = source->GetNumberOfComponents();
    bool complete = true;
    for (vtkImageData* piece : pieces)
    {
      const int* e = piece->GetExtent();
      if (e[0] > e[1] || e[2] > e[3] || e[4] > e[5])
      {
        continue;
      }
      vtkDataArray* from = piece->GetPointData()->GetArray(source->GetName());
      if (!from || from->GetNumberOfComponents() != components ||
        from->GetDataType() != source->GetDataType())
      {
        complete = false;
        break;
      }
      const vtkIdType px = e[1] - e[0] + 1;
      const vtkIdType py = e[3] - e[2] + 1;
      const bool raw = from->HasStandardMemoryLayout() && target->HasStandardMemoryLayout();
      const size_t rowBytes = static_cast<size_t>(px * components * from->GetDataTypeSize());
      for (int k = e[4]; k <= e[5]; ++k)
      {
        for (int j = e[2]; j <= e[3]; ++j)
        {
          const vtkIdType fromId = ((k - e[4]) * py + (j - e[2])) * px;
          const vtkIdType toId = ((k - whole[4]) * ny + (j - whole[2])) * nx + (e[0] - whole[0]);
          if (raw)
          {
            std::memcpy(target->GetVoidPointer(toId * components),
              from->GetVoidPointer(fromId * components), rowBytes);
          }
          else
          {
            for (vtkIdType x = 0; x < px; ++x)
            {
              target->SetTuple(toId + x, fromId + x, from);
            }
          }
        }
      }
    }
    if (!complete)
    {
      continue; // an array that some piece lacks is left out, not half filled
    }
    merged->GetPointData()->AddArray(target);
    if (source == referenceScalars)
    {
      merged->GetPointData()->SetActiveScalars(target->GetName());
    }
  }
  return merged;
}

//----------------------------------------------------------------------------
void vtkDirectionalOcclusionRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();

  int mask = 0;
  for (int i = 0; i < NumberOfClipPlanes; ++i)
  {
    vtkPlane* plane = this->ClipPlanes[i];
    if (!this->UseClipPlanes[i] || !plane)
    {
      continue;
    }
    mask |= 1 << i;
    double origin[3], normal[3];
    plane->GetOrigin(origin);
    plane->GetNormal(normal);
    if (auto pvPlane = vtkPVPlane::SafeDownCast(plane))
    {
      // vtkPVPlane shifts its origin along the normal by Offset.
      const double offset = pvPlane->GetOffset();
      const double length = vtkMath::Norm(normal);
      for (int a = 0; a < 3 && length > 0.0; ++a)
      {
        origin[a] += offset * normal[a] / length;
      }
    }
    this->MapperPlanes[i]->SetOrigin(origin);
    this->MapperPlanes[i]->SetNormal(normal);
  }
  // Rebuild the mapper's collection only when the set of planes changes.
  if (mask != this->MapperPlaneMask)
  {
    this->VolumeMapper->RemoveAllClippingPlanes();
    for (int i = 0; i < NumberOfClipPlanes; ++i)
    {
      if (mask & (1 << i))
      {
        this->VolumeMapper->AddClippingPlane(this->MapperPlanes[i]);
      }
    }
    this->MapperPlaneMask = mask;
  }

  if (!this->HasLocalData)
  {
    // This rank's piece went to rank 0 (or it has none): draw nothing here.
    this->Actor->SetVisibility(false);
  }
}

//----------------------------------------------------------------------------
void vtkDirectionalOcclusionRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int i = 0; i < NumberOfClipPlanes; ++i)
  {
    os << indent << "ClipPlane" << i + 1 << ": " << this->ClipPlanes[i].Get()
       << (this->UseClipPlanes[i] ? " (on)" : " (off)") << "\n";
  }
  os << indent << "HasLocalData: " << this->HasLocalData << "\n";
  os << indent << "DistributeVolume: " << this->DistributeVolume << "\n";
  os << indent << "DrawsPiecesApart: " << this->DrawsPiecesApart << "\n";
  os << indent << "LastNumberOfGatheredPieces: " << this->LastNumberOfGatheredPieces << "\n";
  os << indent << "LastGatherTime: " << this->LastGatherTime << " ms\n";
  os << indent << "Mapper:\n";
  this->VolumeMapper->PrintSelf(os, indent.GetNextIndent());
}
