#include "vtkDirectionalOcclusionVolumeMapper.h"

#include "vtkBoundingBox.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkDOBlendParameters.h"
#include "vtkDOConeKernel.h"
#include "vtkDODistributedOcclusion.h"
#include "vtkDOEmptySpaceGrid.h"
#include "vtkDOInputAdaptor.h"
#include "vtkDOLabelMap.h"
#include "vtkDOOcclusionBuffers.h"
#include "vtkDORenderToImage.h"
#include "vtkDOShaderPrograms.h"
#include "vtkDOSliceGeometry.h"
#include "vtkDOSweep.h"
#include "vtkDOTransferFunctionTables.h"
#include "vtkDOUploadProgress.h"
#include "vtkDOVolumeInput.h"
#include "vtkDOVolumeTexture.h"
#include "vtkDataArray.h"
#include "vtkDirectionalOcclusionMultiVolume.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

static_assert(vtkDOLimits::CompositeBlend == vtkVolumeMapper::COMPOSITE_BLEND &&
    vtkDOLimits::MaximumIntensityBlend == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND &&
    vtkDOLimits::MinimumIntensityBlend == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND &&
    vtkDOLimits::AverageIntensityBlend == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND &&
    vtkDOLimits::AdditiveBlend == vtkVolumeMapper::ADDITIVE_BLEND &&
    vtkDOLimits::IsoSurfaceBlend == vtkVolumeMapper::ISOSURFACE_BLEND,
  "vtkDOLimits' blend modes follow vtkVolumeMapper's");

vtkStandardNewMacro(vtkDirectionalOcclusionVolumeMapper);

namespace
{
const char* BlendModeName(int mode)
{
  static const char* const names[] = { "composite", "maximum intensity", "minimum intensity",
    "average intensity", "additive", "isosurface", "slice" };
  return mode >= 0 && mode < 7 ? names[mode] : "unknown";
}

// Whether `prop` is being drawn inside the dual depth peeling of volumes
// (vtkRenderer::UseDepthPeelingForVolumes with translucent geometry): that
// pass draws volumes once per peel into its own targets and expects the
// GPU ray caster's shader hooks, so a slice sweep there would be garbage.
bool InsideVolumePeeling(vtkProp* prop)
{
  vtkInformation* keys = prop->GetPropertyKeys();
  if (!keys || !keys->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return false;
  }
  const int passes = keys->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < passes; ++i)
  {
    vtkObjectBase* pass = keys->Get(vtkOpenGLRenderPass::RenderPasses(), i);
    if (pass && pass->IsA("vtkDualDepthPeelingPass"))
    {
      return true;
    }
  }
  return false;
}
}

vtkDirectionalOcclusionVolumeMapper::vtkDirectionalOcclusionVolumeMapper()
  : BlendParameters(std::make_unique<vtkDOBlendParameters>())
{
  // Port 0 for a single volume; more for vtkDirectionalOcclusionMultiVolume.
  this->SetNumberOfInputPorts(MaximumNumberOfVolumes);
}

vtkDirectionalOcclusionVolumeMapper::~vtkDirectionalOcclusionVolumeMapper()
{
  // Frees the OpenGL objects while the window that made them is alive.
  if (this->Context)
  {
    this->ReleaseGraphicsResources(this->Context);
  }
}

void vtkDirectionalOcclusionVolumeMapper::WatchContext(vtkOpenGLRenderWindow* context)
{
  // VTK's own mappers register a vtkOpenGLResourceFreeCallback with the
  // window; that header is not part of the installed SDK (Debian's
  // paraview-dev), so the mapper keeps a weak pointer to the window and
  // frees its objects when the window is about to be deleted (its context
  // still exists then), when the mapper is deleted first, or when it moves
  // to another window.
  if (this->Context == context)
  {
    return;
  }
  if (this->Context)
  {
    this->ReleaseGraphicsResources(this->Context);
  }
  this->Context = context;
  vtkNew<vtkCallbackCommand> onDelete;
  onDelete->SetClientData(this);
  onDelete->SetCallback(
    [](vtkObject* caller, unsigned long, void* mapper, void*)
    {
      static_cast<vtkDirectionalOcclusionVolumeMapper*>(mapper)->ReleaseGraphicsResources(
        static_cast<vtkWindow*>(caller));
    });
  this->ContextObserver = context->AddObserver(vtkCommand::DeleteEvent, onDelete);
}

vtkImageData* vtkDirectionalOcclusionVolumeMapper::GetFloatImage()
{
  return this->FloatImage;
}

void vtkDirectionalOcclusionVolumeMapper::SetDepthImageScalarType(int type)
{
  if (type != VTK_FLOAT && type != VTK_UNSIGNED_CHAR && type != VTK_UNSIGNED_SHORT)
  {
    vtkErrorMacro("Depth image scalar type "
      << type
      << " is not VTK_FLOAT, VTK_UNSIGNED_CHAR or "
         "VTK_UNSIGNED_SHORT; it stays "
      << vtkImageScalarTypeNameMacro(this->DepthImageScalarType) << ".");
    return;
  }
  if (this->DepthImageScalarType != type)
  {
    this->DepthImageScalarType = type;
    this->Modified();
  }
}

void vtkDirectionalOcclusionVolumeMapper::SetDepthImageScalarTypeToUnsignedChar()
{
  this->SetDepthImageScalarType(VTK_UNSIGNED_CHAR);
}

void vtkDirectionalOcclusionVolumeMapper::SetDepthImageScalarTypeToUnsignedShort()
{
  this->SetDepthImageScalarType(VTK_UNSIGNED_SHORT);
}

void vtkDirectionalOcclusionVolumeMapper::SetDepthImageScalarTypeToFloat()
{
  this->SetDepthImageScalarType(VTK_FLOAT);
}

void vtkDirectionalOcclusionVolumeMapper::GetColorImage(vtkImageData* image)
{
  if (!image)
  {
    vtkErrorMacro("GetColorImage needs an image to fill, not nullptr.");
    return;
  }
  if (!this->HasImages)
  {
    vtkErrorMacro("No colour image: render with RenderToImage on first.");
    return;
  }
  image->DeepCopy(this->ColorImage);
}

void vtkDirectionalOcclusionVolumeMapper::GetDepthImage(vtkImageData* image)
{
  if (!image)
  {
    vtkErrorMacro("GetDepthImage needs an image to fill, not nullptr.");
    return;
  }
  if (!this->HasImages)
  {
    vtkErrorMacro("No depth image: render with RenderToImage on first.");
    return;
  }
  image->DeepCopy(this->DepthImage);
}

void vtkDirectionalOcclusionVolumeMapper::MakeImages(vtkRenderer* ren, int target)
{
  const int width = this->Buffers->GetWidth();
  const int height = this->Buffers->GetHeight();
  std::vector<float> rgba, hits, entries;
  vtkOpenGLState* state = this->Context->GetState();
  int packAlignment = 4;
  state->vtkglGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
  this->Buffers->ReadEye(target, rgba);
  this->Buffers->ReadFirstHit(target, hits);
  if (this->ClampDepthToBackface)
  {
    std::vector<float> scene;
    this->Buffers->ReadSceneDepth(scene);
    std::vector<vtkDORenderToImage::Box> boxes;
    for (size_t port = 0; port < this->Inputs.size(); ++port)
    {
      vtkImageData* image =
        vtkImageData::SafeDownCast(this->GetInputDataObject(static_cast<int>(port), 0));
      vtkDORenderToImage::Box box;
      image->GetBounds(box.Bounds.data());
      box.DataToWorld = this->Inputs[port]->GetVolume()->GetMatrix();
      boxes.push_back(box);
    }
    vtkMatrix4x4* worldToNdc = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      ren->GetTiledAspectRatio(), -1.0, 1.0);
    entries = vtkDORenderToImage::EntryDepths(worldToNdc, width, height, boxes,
      this->ClippingPlanes, this->Statistics.SampleDistance, scene);
  }
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
  vtkDORenderToImage::MakeColorImage(rgba, width, height, this->ColorImage);
  vtkDORenderToImage::MakeDepthImage(
    hits, entries, width, height, this->DepthImageScalarType, this->DepthImage);
  this->HasImages = true;
}

int vtkDirectionalOcclusionVolumeMapper::LineDirections() const
{
  if (this->OcclusionMode != STRAIGHT_LINES)
  {
    return 0;
  }
  const int perTarget = vtkDOLimits::LineDirectionsPerTarget;
  return std::min(vtkDOLimits::MaximumNumberOfLineDirections,
    (this->KernelSamples + perTarget - 1) / perTarget * perTarget);
}

int vtkDirectionalOcclusionVolumeMapper::OcclusionStride() const
{
  // The draw buffers: the state targets, then one per slice.
  const int stateTargets = this->OcclusionMode == STRAIGHT_LINES
    ? this->LineDirections() / vtkDOLimits::LineDirectionsPerTarget
    : 1;
  return std::max(1,
    std::min(
      this->SlicesPerOcclusionUpdate, vtkDOLimits::MaximumNumberOfDrawBuffers - stateTargets));
}

int vtkDirectionalOcclusionVolumeMapper::StackDepth(const int size[2], int factor) const
{
  // Layers of the visibility stack: SlicesPerPass, within the budget (R32F,
  // RG32F with a near field), a multiple of the occlusion update's slices.
  const int stride = this->OcclusionStride();
  const double layerBytes = (this->FrameNearField > 0 ? 8.0 : 4.0) *
    ((size[0] + factor - 1) / factor) * double((size[1] + factor - 1) / factor);
  const int budget =
    static_cast<int>(vtkDOLimits::VisibilityStackBudgetBytes / std::max(layerBytes, 1.0));
  const int layers = std::max(stride, std::min(this->SlicesPerPass, budget));
  return (layers + stride - 1) / stride * stride;
}

bool vtkDirectionalOcclusionVolumeMapper::UpdateResources(
  vtkOpenGLRenderWindow* context, const int size[2], int occlusionFactor)
{
  // Each piece re-does its work only when what it depends on changed.
  const double brickLimit = this->BrickMemoryLimit * 1024.0 * 1024.0;
  // ProgressEvent over an upload, ended on return; the extinction volume is
  // rebuilt with it where UsesPrefilteredExtinction will be true (as far as
  // it is known before the tables are).
  vtkDOUploadProgress progress(this);
  const bool extinction = this->PrefilterOcclusionExtinction && this->RunsOcclusionPasses() &&
    this->BlendMode == COMPOSITE_BLEND && this->FrameOcclusionFactor > 1 &&
    !(this->PreIntegration && this->Inputs.size() == 1);
  for (vtkDOVolumeInput* input : this->Inputs)
  {
    progress.AddWork(input->GetUploadWork(brickLimit, extinction));
  }
  const double needed = this->VolumeTextureBytes();
  const double mebibyte = 1024.0 * 1024.0;
  if (this->TextureMemoryLimit > 0 && needed > this->TextureMemoryLimit * mebibyte)
  {
    vtkErrorMacro("The volume needs " << needed / mebibyte
                                      << " MiB of texture memory, over this process's "
                                         "TextureMemoryLimit of "
                                      << this->TextureMemoryLimit
                                      << " MiB: split it over more processes (SetController, "
                                         "ParaView with more MPI ranks) or raise the limit.");
    return false;
  }
  this->Statistics.VolumeTextureBytes = needed;
  progress.Begin();
  for (vtkDOVolumeInput* input : this->Inputs)
  {
    std::string error;
    if (!input->Update(context, brickLimit, input == this->Inputs.front(), error, &progress))
    {
      if (!error.empty())
      {
        vtkErrorMacro(<< error);
      }
      return false;
    }
  }
  for (size_t v = this->Inputs.size(); v < this->VolumeInputs.size(); ++v)
  {
    if (this->VolumeInputs[v]->GetTexture()->GetNumberOfBricks() > 0)
    {
      this->VolumeInputs[v]->ReleaseGraphicsResources(context);
    }
  }
  if (this->UsesPrefilteredExtinction())
  {
    for (vtkDOVolumeInput* input : this->Inputs)
    {
      if (!input->UpdateExtinction(context, &progress))
      {
        return false;
      }
    }
  }
  const int lines = this->LineDirections();
  return this->Buffers->Allocate(context, size[0], size[1], this->RunsOcclusionPasses(),
    occlusionFactor, this->StackDepth(size, occlusionFactor),
    std::max(1, lines / vtkDOLimits::LineDirectionsPerTarget),
    lines > 0 ? vtkDOLimits::LineDirectionsPerTarget : 1, this->FrameNearField > 0 ? 2 : 1,
    this->RenderToImage != 0);
}

double vtkDirectionalOcclusionVolumeMapper::VolumeTextureBytes() const
{
  double bytes = 0.0;
  for (const vtkDOVolumeInput* input : this->Inputs)
  {
    vtkImageData* image = input->GetImage();
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    if (scalars)
    {
      bytes += sizeof(float) * static_cast<double>(image->GetNumberOfPoints()) *
        std::min(4, scalars->GetNumberOfComponents());
    }
  }
  return bytes;
}

namespace
{
// Copies six values, or the empty range (lo = 0, hi = -1 or lo = 1, hi = -1)
// for nullptr; whether anything changed.
template<typename T>
bool SetSix(T* target, const T* values, T emptyLow)
{
  bool changed = false;
  for (int i = 0; i < 6; ++i)
  {
    const T v = values ? values[i] : (i % 2 ? T(-1) : emptyLow);
    changed = changed || v != target[i];
    target[i] = v;
  }
  return changed;
}
}

void vtkDirectionalOcclusionVolumeMapper::SetPieceExtent(const int extent[6])
{
  if (SetSix(this->PieceExtent, extent, 0))
  {
    this->Modified();
  }
}

bool vtkDirectionalOcclusionVolumeMapper::HasPieceExtent()
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image || this->PieceExtent[0] > this->PieceExtent[1] ||
    this->PieceExtent[2] > this->PieceExtent[3] || this->PieceExtent[4] > this->PieceExtent[5])
  {
    return false;
  }
  const int* e = image->GetExtent();
  for (int a = 0; a < 3; ++a)
  {
    if (this->PieceExtent[2 * a] < e[2 * a] || this->PieceExtent[2 * a + 1] > e[2 * a + 1])
    {
      return false; // not inside this input: ignored
    }
  }
  return true;
}

void vtkDirectionalOcclusionVolumeMapper::PieceWorldBounds(vtkVolume* vol, double bounds[6])
{
  // The owned extent's corners, through the image's placement and the volume's matrix.
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  const int* e = this->HasPieceExtent() ? this->PieceExtent : image->GetExtent();
  vtkBoundingBox box;
  for (int corner = 0; corner < 8; ++corner)
  {
    double p[4] = { 0.0, 0.0, 0.0, 1.0 };
    image->TransformIndexToPhysicalPoint(
      e[corner & 1], e[2 + ((corner >> 1) & 1)], e[4 + (corner >> 2)], p);
    vol->GetMatrix()->MultiplyPoint(p, p);
    box.AddPoint(p);
  }
  box.GetBounds(bounds);
}

void vtkDirectionalOcclusionVolumeMapper::SetWholeBounds(const double bounds[6])
{
  if (SetSix(this->WholeBounds, bounds, 1.0))
  {
    this->Modified();
  }
}

double* vtkDirectionalOcclusionVolumeMapper::GetBounds()
{
  if (this->Shared->IsActive() && this->WholeBounds[0] <= this->WholeBounds[1])
  {
    std::copy(this->WholeBounds, this->WholeBounds + 6, this->Bounds);
    return this->Bounds;
  }
  return this->Superclass::GetBounds();
}

void vtkDirectionalOcclusionVolumeMapper::SetController(vtkMultiProcessController* controller)
{
  if (this->Shared->GetController() != controller)
  {
    this->Shared->SetController(controller);
    this->Modified();
  }
}

vtkMultiProcessController* vtkDirectionalOcclusionVolumeMapper::GetController()
{
  return this->Shared->GetController();
}

bool vtkDirectionalOcclusionVolumeMapper::SharesOcclusion() const
{
  return this->Shared->IsActive() && this->BlendMode == COMPOSITE_BLEND &&
    this->RunsOcclusionPasses() && this->LineDirections() > 0 && this->ShadowingLights == 0;
}

bool vtkDirectionalOcclusionVolumeMapper::UsesPreIntegration() const
{
  return this->PreIntegration && this->BlendMode == COMPOSITE_BLEND && this->Inputs.size() == 1 &&
    this->Inputs.front()->GetTables()->SupportsPreintegration() &&
    !this->Inputs.front()->UsesLabelMap();
}

bool vtkDirectionalOcclusionVolumeMapper::UsesPrefilteredExtinction() const
{
  // Every volume of the frame alike, and only when the occlusion is coarse.
  if (!this->PrefilterOcclusionExtinction || !this->RunsOcclusionPasses() ||
    this->BlendMode != COMPOSITE_BLEND || this->FrameOcclusionFactor < 2 ||
    this->UsesPreIntegration())
  {
    return false;
  }
  const double limit = this->BrickMemoryLimit * 1024.0 * 1024.0;
  return std::all_of(this->Inputs.begin(), this->Inputs.end(),
    [&](const vtkDOVolumeInput* input)
    { return input->SupportsPrefilteredExtinction(this->Context, limit); });
}

int vtkDirectionalOcclusionVolumeMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkDirectionalOcclusionVolumeMapper::SetMaskInput(vtkImageData* mask)
{
  if (this->MaskInput != mask)
  {
    this->MaskInput = mask;
    this->Modified();
  }
}

vtkImageData* vtkDirectionalOcclusionVolumeMapper::GetMaskInput()
{
  return this->MaskInput;
}

int vtkDirectionalOcclusionVolumeMapper::IsRenderSupported(
  vtkRenderWindow* window, vtkVolumeProperty* vtkNotUsed(property))
{
  return vtkOpenGLRenderWindow::SafeDownCast(window) ? 1 : 0;
}

bool vtkDirectionalOcclusionVolumeMapper::GetBoundsFromPort(int port, double bounds[6])
{
  if (port < 0 || port >= this->GetNumberOfInputPorts() ||
    this->GetNumberOfInputConnections(port) == 0)
  {
    return false;
  }
  if (vtkAlgorithm* producer = this->GetInputAlgorithm(port, 0))
  {
    producer->UpdateInformation();
    producer->Update();
  }
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(port, 0));
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return false;
  }
  image->GetBounds(bounds);
  return true;
}

bool vtkDirectionalOcclusionVolumeMapper::CollectVolumes(vtkVolume* vol)
{
  this->Inputs.clear();
  auto* multi = vtkDirectionalOcclusionMultiVolume::SafeDownCast(vol);
  const int count = multi ? multi->GetNumberOfVolumes() : 1;
  if (count == 0)
  {
    vtkErrorMacro("The multi-volume has no volume on port 0 (SetVolume(volume, 0)).");
    return false;
  }
  for (int port = 0; port < count; ++port)
  {
    const bool connected = this->GetNumberOfInputConnections(port) > 0;
    if (connected)
    {
      if (vtkAlgorithm* producer = this->GetInputAlgorithm(port, 0))
      {
        producer->Update();
      }
    }
    vtkImageData* input =
      connected ? vtkImageData::SafeDownCast(this->GetInputDataObject(port, 0)) : nullptr;
    vtkVolume* member = multi ? multi->GetVolume(port) : vol;
    if (!this->ValidateInput(input, member, port))
    {
      return false;
    }
    int cellFlag = 0;
    vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
      input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
    // Cell scalars and ghost arrays become point scalars to sample.
    vtkDOInputAdaptor* adaptor = this->Adaptors[port];
    std::string error;
    // A binary mask blanks voxels; a label map is sampled by the shaders.
    const bool labelMap = port == 0 && this->MaskInput && this->MaskType == LABEL_MAP_MASK;
    vtkImageData* mask = port == 0 && !labelMap ? this->MaskInput.Get() : nullptr;
    if (!adaptor->Update(input, scalars, cellFlag != 0, mask, error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
    if (labelMap && !this->ValidateLabelMap(adaptor->GetImage(), adaptor->GetScalars(), member))
    {
      return false;
    }
    this->VolumeInputs[port]->SetInput(port, adaptor->GetImage(), adaptor->GetScalars(), member);
    this->VolumeInputs[port]->SetLabelMap(
      labelMap ? this->MaskInput.Get() : nullptr, this->MaskBlendFactor);
    this->Inputs.push_back(this->VolumeInputs[port]);
  }
  return true;
}

bool vtkDirectionalOcclusionVolumeMapper::ValidateInput(
  vtkImageData* input, vtkVolume* vol, int port)
{
  const std::string on = port > 0 ? " on port " + std::to_string(port) : std::string();
  if (!input)
  {
    vtkDataObject* given =
      this->GetNumberOfInputConnections(port) > 0 ? this->GetInputDataObject(port, 0) : nullptr;
    if (given)
    {
      vtkErrorMacro("The input" << on << " is a " << given->GetClassName()
                                << "; this mapper renders vtkImageData only.");
    }
    else
    {
      vtkErrorMacro("No input" << on << ": connect a vtkImageData.");
    }
    return false;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (input->GetNumberOfPoints() == 0 || dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro("The input image" << on << " is empty or flat (" << dims[0] << "x" << dims[1]
                                    << "x" << dims[2] << "); at least 2 points per axis needed.");
    return false;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("The input" << on << " has no scalars to render.");
    return false;
  }
  const vtkIdType expected = cellFlag ? input->GetNumberOfCells() : input->GetNumberOfPoints();
  if (scalars->GetNumberOfTuples() != expected)
  {
    vtkErrorMacro("The input scalars" << on << " have " << scalars->GetNumberOfTuples()
                                      << " tuples for " << expected
                                      << (cellFlag ? " cells." : " points."));
    return false;
  }
  const int components = scalars->GetNumberOfComponents();
  vtkVolumeProperty* property = vol->GetProperty();
  if (components > 4)
  {
    vtkErrorMacro("The input scalars" << on << " have " << components
                                      << " components; this mapper renders 1 to 4.");
    return false;
  }
  if (components > 1 && !property->GetIndependentComponents() && components != 2 && components != 4)
  {
    vtkErrorMacro("The input scalars"
      << on << " have " << components
      << " components: with IndependentComponents off, 2 (colour, opacity) or 4 (RGB, opacity) "
         "are needed.");
    return false;
  }
  if (this->BlendMode < COMPOSITE_BLEND || this->BlendMode > SLICE_BLEND)
  {
    vtkErrorMacro("Blend mode " << this->BlendMode
                                << " is not one of vtkVolumeMapper's (composite 0 to slice 6).");
    return false;
  }
  if (this->BlendMode != COMPOSITE_BLEND && port > 0)
  {
    vtkErrorMacro("Only the composite blend mode renders several volumes; the blend mode is "
      << BlendModeName(this->BlendMode) << ".");
    return false;
  }
  if (this->BlendMode != COMPOSITE_BLEND &&
    property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    vtkErrorMacro("2D transfer functions are used with the composite blend mode only; the blend "
                  "mode is "
      << BlendModeName(this->BlendMode) << ".");
    return false;
  }
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D && components != 1)
  {
    vtkErrorMacro("2D transfer functions need single-component input; the input"
      << on << " has " << components << " components.");
    return false;
  }
  return true;
}

bool vtkDirectionalOcclusionVolumeMapper::ValidateLabelMap(
  vtkImageData* image, vtkDataArray* scalars, vtkVolume* vol)
{
  vtkVolumeProperty* property = vol->GetProperty();
  if (this->MaskBlendFactor <= 0.0f || !vtkDOLabelMap::HasLabelFunctions(property))
  {
    return true; // the label map changes nothing (as VTK's with a factor of 0)
  }
  int dims[3], maskDims[3];
  image->GetDimensions(dims);
  this->MaskInput->GetDimensions(maskDims);
  vtkDataArray* labels = this->MaskInput->GetPointData()->GetScalars();
  std::string why;
  if (!labels || !std::equal(dims, dims + 3, maskDims))
  {
    why = "point scalars on the volume's grid (" + std::to_string(dims[0]) + "x" +
      std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " values)";
  }
  else if (scalars->GetNumberOfComponents() != 1)
  {
    why = "single-component input (it has " + std::to_string(scalars->GetNumberOfComponents()) +
      " components)";
  }
  else if (this->BlendMode != COMPOSITE_BLEND)
  {
    why = std::string("the composite blend mode (it is ") + BlendModeName(this->BlendMode) + ")";
  }
  else if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    why = "1D transfer functions";
  }
  if (!why.empty())
  {
    vtkErrorMacro(
      "A label-map mask needs " << why << "; use SetMaskTypeToBinary for a binary mask.");
    return false;
  }
  return true;
}

double vtkDirectionalOcclusionVolumeMapper::ComputeSampleDistance() const
{
  // Smallest world length of one voxel step along any axis of any volume.
  double smallest = VTK_DOUBLE_MAX;
  for (const vtkDOVolumeInput* input : this->Inputs)
  {
    smallest = std::min(smallest, input->SmallestVoxelStep());
  }
  return smallest > 0.0 && smallest < VTK_DOUBLE_MAX ? smallest : 1.0;
}

void vtkDirectionalOcclusionVolumeMapper::ChooseOcclusionResolution(
  vtkRenderer* ren, vtkVolume* vol, const int size[2], double sampleDistance)
{
  this->FrameOcclusionFactor = 1;
  this->FrameNearField = 0;
  if (!this->RunsOcclusionPasses())
  {
    this->Statistics.OcclusionImageSampleDistance = 1;
    this->Statistics.NearFieldSlices = 0;
    return;
  }
  // Pixels per world unit at the volume's centre.
  vtkCamera* camera = ren->GetActiveCamera();
  double pixelsPerUnit = 0.0;
  const double extent = camera->GetUseHorizontalViewAngle() ? size[0] : size[1];
  if (camera->GetParallelProjection())
  {
    pixelsPerUnit = size[1] / (2.0 * std::max(camera->GetParallelScale(), 1e-300));
  }
  else
  {
    double centre[3], position[3], direction[3];
    // A shared frame picks at the pieces' joint centre, alike on every process.
    const double* c = this->HasSharedCentre ? this->SharedCentre : vol->GetCenter();
    std::copy(c, c + 3, centre);
    camera->GetPosition(position);
    camera->GetDirectionOfProjection(direction);
    double depth = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      depth += (centre[a] - position[a]) * direction[a];
    }
    if (!(depth > 0.0))
    {
      depth = camera->GetDistance();
    }
    const double halfAngle = vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0;
    pixelsPerUnit = extent / (2.0 * depth * std::max(std::tan(halfAngle), 1e-12));
  }
  int f = this->OcclusionImageSampleDistance;
  if (f == 0)
  {
    const double texel =
      vtkDOLimits::AutomaticOcclusionTexelVoxels * this->ComputeSampleDistance() * pixelsPerUnit;
    f = std::isfinite(texel) ? std::min(8, std::max(1, static_cast<int>(std::lround(texel)))) : 4;
  }
  int near = this->NearFieldSlices;
  if (near < 0)
  {
    // As many slabs as one occlusion texel is wide; none at full resolution.
    const double slabs = f / std::max(pixelsPerUnit * sampleDistance, 1e-300);
    near = f > 1 && std::isfinite(slabs)
      ? std::min(vtkDOLimits::MaximumNearFieldSlices, static_cast<int>(std::ceil(slabs)))
      : 0;
  }
  if (this->BlendMode != COMPOSITE_BLEND)
  {
    near = 0; // the eye pass's near field is the composite's
  }
  // Whole occlusion updates, at most four.
  const int stride = this->OcclusionStride();
  near = near > 0 ? std::min(4, (near + stride - 1) / stride) * stride : 0;
  this->FrameOcclusionFactor = f;
  this->FrameNearField = near;
  this->Statistics.OcclusionImageSampleDistance = f;
  this->Statistics.NearFieldSlices = near;
}

bool vtkDirectionalOcclusionVolumeMapper::TrimsToContent() const
{
  // Additive draws an opaque (possibly black) grey wherever a ray crosses
  // the volume, and the projections count transparent samples.
  return this->EmptySpaceSkipping &&
    (this->BlendMode == COMPOSITE_BLEND || this->BlendMode == ISOSURFACE_BLEND ||
      this->BlendMode == SLICE_BLEND);
}

bool vtkDirectionalOcclusionVolumeMapper::OccludesInBlendMode() const
{
  return this->BlendMode == COMPOSITE_BLEND || this->BlendMode == ISOSURFACE_BLEND;
}

bool vtkDirectionalOcclusionVolumeMapper::RunsOcclusionPasses() const
{
  // ConeAngle 0 is the transmittance toward the viewer along the pixel's own
  // ray, which the eye pass already has: no occlusion passes. The model
  // defines the occlusion for the composite blend mode; isosurfaces, as
  // surfaces that let 1 - opacity through, occlude too.
  return this->DirectionalOcclusion && this->ConeAngle > 0.0 && this->OccludesInBlendMode();
}

double vtkDirectionalOcclusionVolumeMapper::ComputeLODFactor(vtkVolume* vol) const
{
  // Spread the slices while the window wants interactive rates and the last
  // frame was slower than its share of the time.
  const double allocated = vol->GetAllocatedRenderTime();
  if (!this->AutoAdjustSampleDistances || allocated <= 0.0 || allocated >= 1.0)
  {
    return 1.0;
  }
  double lod = this->Statistics.LODFactor;
  if (this->LastRenderSeconds > 0.0)
  {
    lod *= std::sqrt(this->LastRenderSeconds / allocated);
  }
  return std::min(this->MaximumLODFactor, std::max(1.0, lod));
}

bool vtkDirectionalOcclusionVolumeMapper::VolumesAligned() const
{
  return std::all_of(this->Inputs.begin() + 1, this->Inputs.end(),
    [this](const vtkDOVolumeInput* input) { return input->AlignedWith(this->Inputs.front()); });
}

bool vtkDirectionalOcclusionVolumeMapper::ComputeFrameBox(
  bool occupied, std::array<double, 6>& box) const
{
  // Every volume's voxel box (or the box of its occupied blocks), mapped into
  // the first volume's texture space.
  box = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  bool any = false;
  for (const vtkDOVolumeInput* input : this->Inputs)
  {
    any = input->GrowFrameBox(this->Inputs.front(), occupied, box) || any;
  }
  return any;
}

bool vtkDirectionalOcclusionVolumeMapper::LayOutSlices(vtkRenderer* ren, const int size[2],
  double sampleDistance, int occlusionFactor, vtkDOSliceGeometry* geometry)
{
  // Several volumes: the slices cover the box around all of them, in the
  // first one's texture coordinates (the frame).
  std::array<double, 6>& contentBox = this->FrameContentBox;
  const bool hasContent = this->ComputeFrameBox(true, contentBox);
  this->HasFrameContentBox = hasContent && this->TrimsToContent();
  if (this->Inputs.size() > 1)
  {
    std::array<double, 6> frameBox;
    this->ComputeFrameBox(false, frameBox);
    geometry->SetFrameBox(frameBox.data());
  }
  else if (this->HasPieceExtent())
  {
    // Only the owned part is sampled; the ghost layer around it is read by
    // the interpolation and the gradients.
    vtkImageData* image = this->Inputs.front()->GetImage();
    const int* e = image->GetExtent();
    double owned[6];
    for (int a = 0; a < 3; ++a)
    {
      const double n = e[2 * a + 1] - e[2 * a] + 1;
      owned[a] = (this->PieceExtent[2 * a] - e[2 * a] + 0.5) / n;
      owned[a + 3] = (this->PieceExtent[2 * a + 1] - e[2 * a] + 0.5) / n;
    }
    geometry->SetFrameBox(owned);
  }
  if (this->TightSlicing)
  {
    geometry->SetCuts(this->ClippingPlanes, this->Cropping ? this->CroppingRegionPlanes : nullptr,
      this->CroppingRegionFlags);
  }
  vtkDOVolumeInput* frame = this->Inputs.front();
  const bool visible = (hasContent || !this->TrimsToContent()) &&
    geometry->Update(frame->GetImage(), frame->GetVolume()->GetMatrix(), ren->GetActiveCamera(),
      ren->GetTiledAspectRatio(), size, sampleDistance, this->MaximumNumberOfSlices,
      occlusionFactor, this->TrimsToContent() ? contentBox.data() : nullptr,
      this->RunsOcclusionPasses() ? this->OcclusionStride() : 1);
  for (vtkDOVolumeInput* input : this->Inputs)
  {
    this->Statistics.EmptyBlocks += input->GetEmptySpace()->GetNumberOfEmptyBlocks();
    this->Statistics.Blocks += input->GetEmptySpace()->GetNumberOfBlocks();
  }
  if (visible && geometry->GetSliceSpacing() > sampleDistance * 1.000001 && !this->WarnedSliceLimit)
  {
    vtkWarningMacro("MaximumNumberOfSlices (" << this->MaximumNumberOfSlices
                                              << ") reached: slices spread to "
                                              << geometry->GetSliceSpacing() << " apart.");
    this->WarnedSliceLimit = true;
  }
  return visible;
}

void vtkDirectionalOcclusionVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  // How long this render takes: TimeToDraw, and the next one's level of detail.
  struct Stopwatch
  {
    vtkDirectionalOcclusionVolumeMapper* Mapper;
    std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
    ~Stopwatch()
    {
      this->Mapper->FinishStatistics(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count());
    }
  } stopwatch{ this };

  // Per-frame fields start over; the level of detail (the next one is
  // computed from it) and the count of compiles carry on.
  vtkDORenderStatistics next;
  next.LODFactor = this->Statistics.LODFactor;
  next.TotalProgramsCompiled = this->Statistics.TotalProgramsCompiled;
  this->Statistics = next;
  // A shared frame is collective: whatever ends this render early still
  // takes part in the frame's exchange, with nothing.
  const bool shared = this->SharesOcclusion();
  struct Participation
  {
    vtkDODistributedOcclusion* Shared;
    bool Active;
    ~Participation()
    {
      if (this->Active)
      {
        this->Shared->Abstain();
      }
    }
  } participation{ this->Shared, shared };
  this->HasSharedCentre = false;
  if (shared)
  {
    this->Shared->BeginFrame();
    this->Statistics.SharingProcesses = this->Shared->GetController()->GetNumberOfProcesses();
    vtkDataSet* piece = this->GetInput();
    if (!piece || piece->GetNumberOfPoints() == 0)
    {
      return; // no piece here: the others draw theirs
    }
  }
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!context)
  {
    vtkErrorMacro("This mapper needs an OpenGL render window.");
    return;
  }
  if (!this->CollectVolumes(vol))
  {
    return;
  }
  if (InsideVolumePeeling(vol))
  {
    if (!this->WarnedVolumePeeling)
    {
      vtkWarningMacro("The renderer peels volumes with translucent geometry "
                      "(UseDepthPeelingForVolumes), which this mapper cannot take part in: the "
                      "volume is not drawn. Turn UseDepthPeelingForVolumes off to draw it after "
                      "the translucent geometry.");
      this->WarnedVolumePeeling = true;
    }
    return;
  }
  this->WarnedVolumePeeling = false;
  this->WatchContext(context);
  context->MakeCurrent();

  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  double lod = this->ComputeLODFactor(vol);
  if (shared)
  {
    vtkDODistributedOcclusion::Facts facts;
    facts.Valid = true;
    facts.LODFactor = lod;
    if (this->HasPieceExtent())
    {
      std::copy(this->PieceExtent, this->PieceExtent + 6, facts.Extent);
    }
    else
    {
      vtkImageData::SafeDownCast(this->GetInput())->GetExtent(facts.Extent);
    }
    this->PieceWorldBounds(vol, facts.Bounds);
    if (this->Shared->ShareFacts(facts))
    {
      lod = this->Shared->GetLODFactor();
      double joint[6];
      this->HasSharedCentre = this->Shared->GetJointBounds(joint);
      for (int a = 0; a < 3; ++a)
      {
        this->SharedCentre[a] = 0.5 * (joint[2 * a] + joint[2 * a + 1]);
      }
    }
  }
  this->Statistics.LODFactor = lod;
  const double sampleDistance =
    lod * (this->SampleDistance > 0.0 ? this->SampleDistance : this->ComputeSampleDistance());
  this->Statistics.SampleDistance = sampleDistance;

  this->ChooseOcclusionResolution(ren, vol, size, sampleDistance);
  const int occlusionFactor = this->FrameOcclusionFactor;
  if (!this->UpdateResources(context, size, occlusionFactor))
  {
    return;
  }
  vtkNew<vtkDOSliceGeometry> geometry;
  const bool visible = this->LayOutSlices(ren, size, sampleDistance, occlusionFactor, geometry);

  vtkOpenGLState* state = context->GetState();
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
  vtkOpenGLState::ScopedglColorMask colorMaskSaver(state);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(state, GL_SCISSOR_TEST);

  if (!this->Buffers->CaptureSceneDepth(origin[0], origin[1]) && !this->WarnedDepthCopy)
  {
    vtkWarningMacro("Could not copy the scene's depth buffer; the volume ignores opaque geometry.");
    this->WarnedDepthCopy = true;
  }

  state->PushFramebufferBindings();
  this->Buffers->Clear();
  int finalTarget = 0;
  if (visible)
  {
    finalTarget = shared && this->HasSharedCentre ? this->SharedSweep(ren, vol, geometry)
                                                  : this->Sweep(ren, geometry);
    if (finalTarget < 0)
    {
      state->PopFramebufferBindings();
      return;
    }
  }
  if (this->CaptureFloatImage)
  {
    this->ReadFloatImage(finalTarget);
  }
  if (this->RenderToImage)
  {
    this->MakeImages(ren, finalTarget);
  }
  state->PopFramebufferBindings();

  // RenderToImage leaves the window as it was.
  if (visible && !this->RenderToImage)
  {
    this->Composite(origin, geometry, finalTarget);
  }
}

int vtkDirectionalOcclusionVolumeMapper::SharedSweep(
  vtkRenderer* ren, vtkVolume* vol, vtkDOSliceGeometry* geometry)
{
  // Lines are named where they cross the update at the joint centre's depth.
  vtkCamera* camera = ren->GetActiveCamera();
  double position[3], direction[3];
  camera->GetPosition(position);
  camera->GetDirectionOfProjection(direction);
  double depth = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    depth += (this->SharedCentre[a] - position[a]) * direction[a];
  }
  this->SweepLineReferenceDepth = depth;

  // Where the piece sits, for the front tests: index -> world -> eye.
  vtkDODistributedOcclusion::View view;
  vtkNew<vtkMatrix4x4> indexToEye;
  vtkImageData* piece = vtkImageData::SafeDownCast(this->GetInput());
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), piece->GetIndexToPhysicalMatrix(), indexToEye);
  vtkMatrix4x4::Multiply4x4(camera->GetViewTransformMatrix(), indexToEye, indexToEye);
  std::copy(indexToEye->GetData(), indexToEye->GetData() + 16, view.IndexToEye);
  view.Parallel = camera->GetParallelProjection() != 0;
  // Occlusion texel t (window pixel t f) to the camera's own frame (eye x, y
  // over the depth, or eye x, y with a parallel projection).
  const double f = this->FrameOcclusionFactor;
  const vtkDOSliceGeometry::AffinePatch eye = geometry->GetEyePatch(0, { 0.0, 0.0, f, f });
  const double scale = view.Parallel ? 1.0 : 1.0 / std::max(-eye.Origin.z, 1e-300);
  view.Origin[0] = eye.Origin.x * scale;
  view.Origin[1] = eye.Origin.y * scale;
  view.Scale[0] = eye.U.x * scale;
  view.Scale[1] = eye.V.y * scale;
  view.ReferenceDepth = this->SweepLineReferenceDepth;
  view.NearDepth = geometry->GetSliceDepth(0);
  view.FarDepth = geometry->GetSliceDepth(geometry->GetNumberOfSlices() - 1);
  vtkNew<vtkDOConeKernel> lines;
  lines->SetNumberOfDirections(
    this->LineDirections(), vtkMath::RadiansFromDegrees(this->ConeAngle));
  view.Lateral = lines->GetDirectionOffsets();

  // This piece's own transmittance per line, with nothing in front; not
  // when no other piece has it in front (the last ones in visibility order).
  const auto start = std::chrono::steady_clock::now();
  int own = 0;
  const bool needed = this->Shared->NeededBehind(
    view, this->Buffers->GetOcclusionWidth(), this->Buffers->GetOcclusionHeight());
  if (needed)
  {
    this->SweepOwnLinesOnly = true;
    this->SweepIncomingLines = false;
    own = this->Sweep(ren, geometry);
    this->SweepOwnLinesOnly = false;
  }
  this->Statistics.OwnLinesSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (own < 0)
  {
    return -1;
  }

  vtkDOSweep* sweep = this->SweepPasses;
  const std::array<int, 4>& screen = geometry->GetScreenRect();
  // The screen rectangle has a pixel more on each side than the box's projection.
  this->Shared->SetFootprint({ (screen[0] + 1) / f, (screen[1] + 1) / f,
                               (screen[0] + screen[2] - 1) / f, (screen[1] + screen[3] - 1) / f },
    sweep->GetFirstShifts());
  const bool exchanged =
    this->Shared->ExchangeLines(this->Context, this->Buffers, sweep->GetStateBuffer(),
      needed && sweep->GetStateWritten(), sweep->GetCoarseRect(), sweep->GetStateShifts(), view);
  vtkDORenderStatistics& stats = this->Statistics;
  stats.PiecesInFront = this->Shared->GetPiecesInFront();
  stats.ExchangeBytesSent = this->Shared->GetBytesSent();
  stats.ExchangeBytesReceived = this->Shared->GetBytesReceived();
  stats.ExchangeMessages = this->Shared->GetMessages();
  stats.ExchangeSeconds = this->Shared->GetExchangeSeconds();
  stats.CommunicationSeconds = this->Shared->GetCommunicationSeconds();

  // The piece drawn with the pieces in front.
  this->Buffers->Clear();
  this->SweepIncomingLines = exchanged;
  const int result = this->Sweep(ren, geometry);
  this->SweepIncomingLines = false;
  return result;
}

int vtkDirectionalOcclusionVolumeMapper::Sweep(vtkRenderer* ren, vtkDOSliceGeometry* geometry)
{
  vtkDOSweep::Settings s;
  std::string error;
  vtkDOVolumeInput* first = this->Inputs.front();
  vtkDOVolumeTexture* texture = first->GetTexture();
  const std::array<const double*, 4> ranges = { texture->GetScalarRange(0),
    texture->GetScalarRange(1), texture->GetScalarRange(2), texture->GetScalarRange(3) };
  if (!this->BlendParameters->Update(this->BlendMode, first->GetVolume()->GetProperty(),
        first->GetFeatures().Components, ranges, this->AverageIPScalarRange, error))
  {
    vtkErrorMacro(<< error);
    return -1;
  }
  if (this->BlendMode == ISOSURFACE_BLEND && this->BlendParameters->GetIsoValues().empty())
  {
    if (!this->WarnedNoIsoValues)
    {
      vtkWarningMacro("The isosurface blend mode has no iso-surface values "
                      "(vtkVolumeProperty::GetIsoSurfaceValues()->SetValue): nothing is drawn.");
      this->WarnedNoIsoValues = true;
    }
    return 0; // the cleared eye buffer
  }
  const bool composite = this->BlendMode == COMPOSITE_BLEND;
  const bool iso = this->BlendMode == ISOSURFACE_BLEND;
  s.Blend = this->BlendParameters.get();
  s.Occlusion = this->RunsOcclusionPasses();
  s.DirectionalOcclusion = this->DirectionalOcclusion && this->OccludesInBlendMode();
  s.ConeAngle = vtkMath::RadiansFromDegrees(this->ConeAngle);
  static_assert(vtkDOLimits::MaximumNumberOfLights == 6, "ShadowingLights' range in the header");
  s.ShadowingLights = this->ShadowingLights;
  s.LightConeAngle = vtkMath::RadiansFromDegrees(this->LightConeAngle);
  s.LightDirections = (this->LightDirections + vtkDOLimits::LineDirectionsPerTarget - 1) /
    vtkDOLimits::LineDirectionsPerTarget * vtkDOLimits::LineDirectionsPerTarget;
  // Interactive level of detail coarsens the lights' volumes as it spreads
  // the slices: a camera light's is filled again every frame the camera moves.
  s.LightVolumeSampleDistance =
    std::min(8.0, this->LightVolumeSampleDistance * std::max(1.0, this->Statistics.LODFactor));
  s.ContentBox = this->HasFrameContentBox ? this->FrameContentBox.data() : nullptr;
  // Interactive level of detail: half the disk's taps.
  s.KernelTaps = this->Statistics.LODFactor > 1.0
    ? std::min(this->KernelSamples, std::max(4, this->KernelSamples / 2))
    : this->KernelSamples;
  s.LineDirections = this->LineDirections();
  s.OcclusionStride = this->OcclusionStride();
  s.OcclusionFactor = this->FrameOcclusionFactor;
  s.PrefilteredExtinction = this->UsesPrefilteredExtinction();
  s.NearField = this->FrameNearField;
  s.Preintegration = this->UsesPreIntegration();
  // An intensity projection needs every sample of the ray.
  s.EarlyRayTermination = this->EarlyRayTermination && (composite || iso);
  // With (nearly) no empty block, the per-sample block test only costs.
  // Several volumes on different grids keep only the slices cut to their
  // occupied blocks: the grids do not line up, so rays cannot jump, and
  // testing every sample against every grid cost more than it saved (2
  // rotated heads). On one grid and placement (a segmentation of the CT's
  // grid) they share the blocks: rays jump where no volume has anything.
  s.AlignedVolumes = this->Inputs.size() > 1 && this->VolumesAligned();
  s.OpacityWeightedComponents = this->IndependentComponentMixing == OPACITY_WEIGHTED_MIXING;
  s.NormalFromOpacity = this->ComputeNormalFromOpacity;
  // A transparent sample changes no composite, additive or isosurface
  // result, but does count for the maximum, minimum and average.
  s.EmptySpaceSkipping = this->EmptySpaceSkipping &&
    (composite || iso || this->BlendMode == ADDITIVE_BLEND) &&
    (this->Inputs.size() == 1 || s.AlignedVolumes) &&
    this->Statistics.EmptyBlocks >
      vtkDOLimits::EmptySpaceSkippingMinimumFraction * this->Statistics.Blocks;
  s.Jitter = this->UseJittering;
  s.ClippingPlanes = this->ClippingPlanes;
  s.Cropping = this->Cropping != 0;
  s.CroppingPlanes = this->CroppingRegionPlanes;
  s.CroppingFlags = this->CroppingRegionFlags;
  s.TextureUnits = this->Context->GetTextureUnitManager()->GetNumberOfTextureUnits();
  s.FirstHit = this->RenderToImage != 0;
  // The slices some occupied block reaches: the others need no straight-line
  // occlusion update and, in groups, no eye pass.
  std::vector<unsigned char> occupied;
  if (this->TrimsToContent())
  {
    std::vector<std::array<double, 6>> boxes;
    for (const vtkDOVolumeInput* input : this->Inputs)
    {
      input->AddOccupiedBlockBoxes(this->Inputs.front(), boxes);
    }
    occupied = geometry->SlicesReached(boxes);
    s.OccupiedSlices = &occupied;
  }
  s.OcclusionOnly = this->SweepOwnLinesOnly;
  s.LineReferenceDepth = this->SweepLineReferenceDepth;
  s.IncomingLines = this->SweepIncomingLines ? this->Shared->GetIncomingTextures() : nullptr;
  return this->SweepPasses->Run(
    ren, this->Context, geometry, this->Inputs, this->Buffers, this->Programs, s, this->Statistics);
}

void vtkDirectionalOcclusionVolumeMapper::ReadFloatImage(int target)
{
  const int width = this->Buffers->GetWidth();
  const int height = this->Buffers->GetHeight();
  this->FloatImage->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> pixels;
  pixels->SetName("RGBA");
  pixels->SetNumberOfComponents(4);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);

  vtkOpenGLState* state = this->Context->GetState();
  this->Buffers->GetEyeFramebuffer(target)->Bind(GL_READ_FRAMEBUFFER);
  this->Buffers->GetEyeFramebuffer(target)->ActivateReadBuffer(0);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels->GetPointer(0));
  this->FloatImage->GetPointData()->SetScalars(pixels);
}

void vtkDirectionalOcclusionVolumeMapper::Composite(
  const int origin[2], vtkDOSliceGeometry* geometry, int target)
{
  vtkOpenGLState* state = this->Context->GetState();
  vtkDOShaderPrograms::Quad* quad = this->Programs->BindCompositeProgram(this->Context);
  if (!quad)
  {
    return;
  }
  vtkShaderProgram* program = vtkDOShaderPrograms::GetProgram(quad);
  vtkTextureObject* eye = this->Buffers->GetEyeTexture(target);
  eye->Activate();
  program->SetUniformi("eyeBuffer", eye->GetTextureUnit());
  const std::array<int, 4>& rect = geometry->GetScreenRect();
  const float w = static_cast<float>(this->Buffers->GetWidth());
  const float h = static_cast<float>(this->Buffers->GetHeight());
  const float rectangle[4] = { rect[0] / w, rect[1] / h, rect[2] / w, rect[3] / h };
  program->SetUniform4f("rectangle", rectangle);

  // Premultiplied colour over what is there: C + (1 - A) * background.
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglViewport(origin[0] + rect[0], origin[1] + rect[1], rect[2], rect[3]);
  vtkDOShaderPrograms::Draw(quad);
  eye->Deactivate();
}

void vtkDirectionalOcclusionVolumeMapper::FinishStatistics(double seconds)
{
  vtkDORenderStatistics& s = this->Statistics;
  s.Seconds = seconds;
  s.Bricks = this->VolumeInputs[0]->GetTexture()->GetNumberOfBricks();
  s.TotalVolumeUploads = 0;
  s.TotalTableBuilds = 0;
  for (const auto& input : this->VolumeInputs)
  {
    s.TotalVolumeUploads += input->GetNumberOfUploads();
    s.TotalTableBuilds += input->GetNumberOfTableBuilds();
  }
  if (s.TotalVolumeUploads != this->LoggedVolumeUploads)
  {
    // The memory each MPI rank holds (docs/distributed.md); one process
    // says it at verbosity 1 only (-v 1), to keep applications' output clean.
    vtkVLogF(this->Shared->IsActive() ? vtkLogger::VERBOSITY_INFO : vtkLogger::VERBOSITY_1,
      "Directional occlusion: uploaded %.0f bytes of volume texture", s.VolumeTextureBytes);
  }
  this->LoggedVolumeUploads = s.TotalVolumeUploads;
  if (s.SharingProcesses > 0 && s.OwnLinesSeconds > 0.0)
  {
    vtkLogF(INFO,
      "Directional occlusion: shared frame of %d processes: %d pieces in front, sent %.0f bytes, "
      "received %.0f bytes, %d messages, exchange %.2f ms (in collectives %.2f ms), own lines "
      "%.2f ms, frame %.2f ms",
      s.SharingProcesses, s.PiecesInFront, s.ExchangeBytesSent, s.ExchangeBytesReceived,
      s.ExchangeMessages, 1000.0 * s.ExchangeSeconds, 1000.0 * s.CommunicationSeconds,
      1000.0 * s.OwnLinesSeconds, 1000.0 * seconds);
  }
  s.ProgramsCompiled = this->Programs->GetNumberOfCompiles() - s.TotalProgramsCompiled;
  s.TotalProgramsCompiled = this->Programs->GetNumberOfCompiles();
  s.CachedPrograms = this->Programs->GetNumberOfPrograms();
  this->LastRenderSeconds = seconds;
  this->TimeToDraw = seconds;
}

void vtkDirectionalOcclusionVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Context && this->ContextObserver)
  {
    this->Context->RemoveObserver(this->ContextObserver);
  }
  this->ContextObserver = 0;
  for (auto& input : this->VolumeInputs)
  {
    input->ReleaseGraphicsResources(window);
  }
  this->Buffers->ReleaseGraphicsResources(window);
  this->Shared->ReleaseGraphicsResources(window);
  this->Programs->ReleaseGraphicsResources(window);
  this->SweepPasses->ReleaseGraphicsResources(window);
  this->Context = nullptr;
}

void vtkDirectionalOcclusionVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ConeAngle: " << this->ConeAngle << "\n";
  os << indent << "ShadowingLights: " << this->ShadowingLights << "\n";
  os << indent << "LightConeAngle: " << this->LightConeAngle << "\n";
  os << indent << "LightDirections: " << this->LightDirections << "\n";
  os << indent << "LightVolumeSampleDistance: " << this->LightVolumeSampleDistance << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "KernelSamples: " << this->KernelSamples << "\n";
  os << indent << "MaximumNumberOfSlices: " << this->MaximumNumberOfSlices << "\n";
  os << indent << "OcclusionImageSampleDistance: " << this->OcclusionImageSampleDistance << "\n";
  os << indent << "PrefilterOcclusionExtinction: " << this->PrefilterOcclusionExtinction << "\n";
  os << indent << "NearFieldSlices: " << this->NearFieldSlices << "\n";
  os << indent << "PreIntegration: " << this->PreIntegration << "\n";
  os << indent << "SlicesPerPass: " << this->SlicesPerPass << "\n";
  os << indent << "SlicesPerOcclusionUpdate: " << this->SlicesPerOcclusionUpdate << "\n";
  os << indent << "OcclusionMode: "
     << (this->OcclusionMode == STRAIGHT_LINES ? "STRAIGHT_LINES" : "DISK_BLUR") << "\n";
  os << indent << "DirectionalOcclusion: " << this->DirectionalOcclusion << "\n";
  os << indent << "UseJittering: " << this->UseJittering << "\n";
  os << indent << "CaptureFloatImage: " << this->CaptureFloatImage << "\n";
  os << indent << "RenderToImage: " << this->RenderToImage << "\n";
  os << indent
     << "DepthImageScalarType: " << vtkImageScalarTypeNameMacro(this->DepthImageScalarType) << "\n";
  os << indent << "ClampDepthToBackface: " << this->ClampDepthToBackface << "\n";
  os << indent << "BrickMemoryLimit: " << this->BrickMemoryLimit << " MiB\n";
  os << indent << "TextureMemoryLimit: " << this->TextureMemoryLimit << " MiB (0: none)\n";
  os << indent << "Controller: " << this->Shared->GetController() << "\n";
  os << indent << "PieceExtent: (" << this->PieceExtent[0] << ", " << this->PieceExtent[1] << ", "
     << this->PieceExtent[2] << ", " << this->PieceExtent[3] << ", " << this->PieceExtent[4] << ", "
     << this->PieceExtent[5] << ")\n";
  os << indent << "WholeBounds: (" << this->WholeBounds[0] << ", " << this->WholeBounds[1] << ", "
     << this->WholeBounds[2] << ", " << this->WholeBounds[3] << ", " << this->WholeBounds[4] << ", "
     << this->WholeBounds[5] << ")\n";
  os << indent << "SharesOcclusion: " << this->SharesOcclusion() << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "TightSlicing: " << this->TightSlicing << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "MaximumLODFactor: " << this->MaximumLODFactor << "\n";
  os << indent << "MaskInput: " << this->MaskInput.Get() << "\n";
  os << indent << "MaskType: " << (this->MaskType == BINARY_MASK ? "BINARY_MASK" : "LABEL_MAP_MASK")
     << "\n";
  os << indent << "MaskBlendFactor: " << this->MaskBlendFactor << "\n";
  os << indent << "IndependentComponentMixing: "
     << (this->IndependentComponentMixing == OPACITY_WEIGHTED_MIXING ? "opacity-weighted"
                                                                     : "extinction")
     << "\n";
  os << indent << "GlobalIlluminationReach: " << this->GlobalIlluminationReach
     << " (accepted, unused)\n";
  os << indent << "VolumetricScatteringBlending: " << this->VolumetricScatteringBlending
     << " (accepted, unused)\n";
  os << indent << "VolumesOfLastFrame: " << this->Inputs.size() << "\n";
  const vtkDORenderStatistics& s = this->Statistics;
  os << indent << "LastRenderStatistics:\n";
  const vtkIndent next = indent.GetNextIndent();
  os << next << "NumberOfSlices: " << s.NumberOfSlices << "\n";
  os << next << "SampleDistance: " << s.SampleDistance << "\n";
  os << next << "LODFactor: " << s.LODFactor << "\n";
  os << next << "EyePasses: " << s.EyePasses << "\n";
  os << next << "OcclusionPasses: " << s.OcclusionPasses << "\n";
  os << next << "PixelSlices: " << s.PixelSlices << "\n";
  os << next << "SkippedSlices: " << s.SkippedSlices << "\n";
  os << next << "EmptyBlocks: " << s.EmptyBlocks << " of " << s.Blocks << "\n";
  os << next << "Bricks: " << s.Bricks << "\n";
  os << next << "ProgramsCompiled: " << s.ProgramsCompiled << " (" << s.CachedPrograms
     << " cached, " << s.TotalProgramsCompiled << " in all)\n";
  os << next << "Seconds: " << s.Seconds << "\n";
  os << next << "TotalVolumeUploads: " << s.TotalVolumeUploads << "\n";
  os << next << "TotalTableBuilds: " << s.TotalTableBuilds << "\n";
}
