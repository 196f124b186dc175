#include "vtkDirectionalOcclusionVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkDOConeKernel.h"
#include "vtkDOEmptySpaceGrid.h"
#include "vtkDOExtinctionVolume.h"
#include "vtkDOOcclusionBuffers.h"
#include "vtkDOShaderPrograms.h"
#include "vtkDOSliceGeometry.h"
#include "vtkDOTransferFunctionTables.h"
#include "vtkDOVolumeTexture.h"
#include "vtkDataArray.h"
#include "vtkDirectionalOcclusionMultiVolume.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkDirectionalOcclusionVolumeMapper);

namespace
{
void SetVec3(vtkShaderProgram* program, const char* name, const glm::dvec3& v)
{
  const float f[3] = { static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z) };
  program->SetUniform3f(name, f);
}

void SetMat3(vtkShaderProgram* program, const char* name, const glm::dmat3& m)
{
  // glm is column-major, as GLSL expects.
  float f[9];
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      f[3 * c + r] = static_cast<float>(m[c][r]);
    }
  }
  program->SetUniformMatrix3x3(name, f);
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

// Texture coordinates of image `from` (placed by `fromMatrix`) to those of `to`.
glm::dmat4 TextureToTexture(
  vtkImageData* from, vtkMatrix4x4* fromMatrix, vtkImageData* to, vtkMatrix4x4* toMatrix)
{
  return glm::inverse(vtkDOSliceGeometry::TextureToWorld(to, toMatrix)) *
    vtkDOSliceGeometry::TextureToWorld(from, fromMatrix);
}
}

vtkDirectionalOcclusionVolumeMapper::vtkDirectionalOcclusionVolumeMapper()
{
  // Port 0 for a single volume; more for vtkDirectionalOcclusionMultiVolume.
  this->SetNumberOfInputPorts(MaximumNumberOfVolumes);
}

vtkDirectionalOcclusionVolumeMapper::~vtkDirectionalOcclusionVolumeMapper() = default;

vtkImageData* vtkDirectionalOcclusionVolumeMapper::GetFloatImage()
{
  return this->FloatImage;
}

int vtkDirectionalOcclusionVolumeMapper::LineDirections() const
{
  if (this->OcclusionMode != STRAIGHT_LINES)
  {
    return 0;
  }
  return std::min(16, (this->KernelSamples + 3) / 4 * 4);
}

int vtkDirectionalOcclusionVolumeMapper::OcclusionStride() const
{
  // Eight colour attachments: the state targets, then one per slice.
  const int stateTargets = this->OcclusionMode == STRAIGHT_LINES ? this->LineDirections() / 4 : 1;
  return std::max(1, std::min(this->SlicesPerOcclusionUpdate, 8 - stateTargets));
}

int vtkDirectionalOcclusionVolumeMapper::StackDepth(const int size[2], int factor) const
{
  // Layers of the visibility stack: SlicesPerPass, at most 64 MiB of R32F,
  // a multiple of the occlusion update's slices.
  const int stride = this->OcclusionStride();
  const double layerBytes =
    4.0 * ((size[0] + factor - 1) / factor) * double((size[1] + factor - 1) / factor);
  const int budget = static_cast<int>(64.0 * 1024 * 1024 / std::max(layerBytes, 1.0));
  const int layers = std::max(stride, std::min(this->SlicesPerPass, budget));
  return (layers + stride - 1) / stride * stride;
}

bool vtkDirectionalOcclusionVolumeMapper::UpdateResources(
  vtkOpenGLRenderWindow* context, const int size[2], int occlusionFactor)
{
  // Each piece re-does its work only when what it depends on changed.
  const int count = static_cast<int>(this->FrameVolumes.size());
  for (int v = 0; v < count; ++v)
  {
    const FrameVolume& frame = this->FrameVolumes[v];
    vtkVolumeProperty* property = frame.Volume->GetProperty();
    const bool directColor =
      !property->GetIndependentComponents() && frame.Scalars->GetNumberOfComponents() == 4;
    std::string error;
    if (!this->VolumeTextures[v]->Update(context, frame.Image, frame.Scalars,
          property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION,
          this->BrickMemoryLimit * 1024.0 * 1024.0, directColor, error))
    {
      vtkErrorMacro(<< (v > 0 ? "Volume on port " + std::to_string(v) + ": " : "") << error);
      return false;
    }
    if (v > 0 && this->VolumeTextures[v]->GetNumberOfBricks() > 1)
    {
      vtkErrorMacro("The volume on port " << v << " needs "
                                          << this->VolumeTextures[v]->GetNumberOfBricks()
                                          << " bricks; only the first volume may be split: raise "
                                             "BrickMemoryLimit or resample it.");
      return false;
    }
    if (!this->TableSets[v]->Update(context, property, this->VolumeTextures[v]))
    {
      return false;
    }
  }
  for (int v = count; v < MaximumNumberOfVolumes; ++v)
  {
    if (this->VolumeTextures[v]->GetNumberOfBricks() > 0)
    {
      this->VolumeTextures[v]->ReleaseGraphicsResources(context);
      this->TableSets[v]->ReleaseGraphicsResources(context);
    }
  }

  for (int v = 0; v < count; ++v)
  {
    vtkDOVolumeTexture* volume = this->VolumeTextures[v];
    const FrameVolume& frame = this->FrameVolumes[v];
    std::vector<std::array<double, 2>> ranges;
    for (int c = 0; c < volume->GetNumberOfComponents(); ++c)
    {
      ranges.push_back({ volume->GetScalarRange(c)[0], volume->GetScalarRange(c)[1] });
    }
    if (!this->EmptySpaces[v]->Update(context, frame.Scalars, volume->GetDimensions(),
          std::max(frame.Scalars->GetMTime(), frame.Image->GetMTime()), ranges,
          this->TableSets[v]->GetOpacityChannels(), this->TableSets[v]->GetBuildTime()))
    {
      return false;
    }
  }
  if (this->UsesPrefilteredExtinction())
  {
    for (int v = 0; v < count; ++v)
    {
      const FrameVolume& frame = this->FrameVolumes[v];
      vtkDOTransferFunctionTables* t = this->TableSets[v];
      if (!this->Extinctions[v]->Update(context, frame.Scalars,
            this->VolumeTextures[v]->GetDimensions(),
            std::max(frame.Scalars->GetMTime(), frame.Image->GetMTime()),
            t->GetOpacityChannels()[0].Values, this->VolumeTextures[v]->GetScalarRange(0),
            t->GetBuildTime()))
      {
        return false;
      }
    }
  }
  return this->Buffers->Allocate(context, size[0], size[1], this->RunsOcclusionPasses(),
    occlusionFactor, this->StackDepth(size, occlusionFactor),
    std::max(1, this->LineDirections() / 4), this->LineDirections() > 0 ? 4 : 1);
}

bool vtkDirectionalOcclusionVolumeMapper::UsesPrefilteredExtinction()
{
  // Only for single-component volumes with a 1D transfer function (the
  // block means are of one opacity), every volume of the frame alike.
  if (!this->RunsOcclusionPasses() || this->OcclusionImageSampleDistance < 2)
  {
    return false;
  }
  for (size_t v = 0; v < this->FrameVolumes.size(); ++v)
  {
    vtkDOTransferFunctionTables* tables = this->TableSets[v];
    if (tables->GetUsesGradientOpacity() || tables->GetUsesTransferFunction2D() ||
      this->VolumeTextures[v]->GetNumberOfComponents() != 1)
    {
      return false;
    }
    // The blocks' texture is one brick: too large, and the occlusion passes
    // point-sample the volume instead.
    const int* dims = this->VolumeTextures[v]->GetDimensions();
    const int f = vtkDOExtinctionVolume::Factor;
    const int maxSide =
      this->Context ? vtkTextureObject::GetMaximumTextureSize3D(this->Context) : 0;
    double bytes = 4.0;
    for (int a = 0; a < 3; ++a)
    {
      const int blocks = (dims[a] + f - 1) / f;
      if (maxSide > 0 && blocks > maxSide)
      {
        return false;
      }
      bytes *= blocks;
    }
    if (bytes > this->BrickMemoryLimit * 1024.0 * 1024.0)
    {
      return false;
    }
  }
  return true;
}

int vtkDirectionalOcclusionVolumeMapper::GetNumberOfBlocks()
{
  int blocks = 0;
  for (size_t v = 0; v < std::max<size_t>(1, this->FrameVolumes.size()); ++v)
  {
    blocks += this->EmptySpaces[v]->GetNumberOfBlocks();
  }
  return blocks;
}

int vtkDirectionalOcclusionVolumeMapper::GetNumberOfBricks()
{
  return this->VolumeTextures[0]->GetNumberOfBricks();
}

int vtkDirectionalOcclusionVolumeMapper::GetNumberOfVolumeUploads()
{
  int uploads = 0;
  for (const auto& texture : this->VolumeTextures)
  {
    uploads += texture->GetUploadCount();
  }
  return uploads;
}

int vtkDirectionalOcclusionVolumeMapper::GetNumberOfTableBuilds()
{
  int builds = 0;
  for (const auto& tables : this->TableSets)
  {
    builds += tables->GetBuildCount();
  }
  return builds;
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
  this->FrameVolumes.clear();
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
    this->FrameVolumes.push_back({ input, scalars, member });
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
  if (!scalars || cellFlag)
  {
    vtkErrorMacro("The input" << on << " has no point scalars to render"
                              << (cellFlag ? " (cell scalars are not supported)." : "."));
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
  if (this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    vtkErrorMacro("Only the composite blend mode is supported.");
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

double vtkDirectionalOcclusionVolumeMapper::ComputeSampleDistance() const
{
  // Smallest world length of one voxel step along any axis of any volume.
  double smallest = VTK_DOUBLE_MAX;
  for (const FrameVolume& frame : this->FrameVolumes)
  {
    vtkNew<vtkMatrix4x4> indexToWorld;
    vtkMatrix4x4::Multiply4x4(
      frame.Volume->GetMatrix(), frame.Image->GetIndexToPhysicalMatrix(), indexToWorld);
    for (int a = 0; a < 3; ++a)
    {
      double length = 0.0;
      for (int r = 0; r < 3; ++r)
      {
        length += indexToWorld->GetElement(r, a) * indexToWorld->GetElement(r, a);
      }
      smallest = std::min(smallest, std::sqrt(length));
    }
  }
  return smallest > 0.0 && smallest < VTK_DOUBLE_MAX ? smallest : 1.0;
}

bool vtkDirectionalOcclusionVolumeMapper::RunsOcclusionPasses() const
{
  // ConeAngle 0 is the transmittance toward the viewer along the pixel's own
  // ray, which the eye pass already has: no occlusion passes.
  return this->DirectionalOcclusion && this->ConeAngle > 0.0;
}

void vtkDirectionalOcclusionVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  // How long this render takes, for the next one's level of detail.
  struct Stopwatch
  {
    double& Seconds;
    std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
    ~Stopwatch()
    {
      this->Seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
    }
  } stopwatch{ this->LastRenderSeconds };

  this->LastNumberOfSlices = 0;
  this->LastNumberOfPixelSlices = 0.0;
  this->LastNumberOfEyePasses = 0;
  this->LastNumberOfOcclusionPasses = 0;
  this->LastNumberOfSkippedSlices = 0;
  vtkOpenGLRenderWindow* context = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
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
  if (this->Context && this->Context != context)
  {
    this->ReleaseGraphicsResources(this->Context);
  }
  this->Context = context;
  context->MakeCurrent();

  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  // Level of detail: spread the slices while the window wants interactive
  // rates and the last frame was slower than its share of the time.
  const double allocated = vol->GetAllocatedRenderTime();
  double lod = 1.0;
  if (this->AutoAdjustSampleDistances && allocated > 0.0 && allocated < 1.0)
  {
    lod = this->LastLODFactor;
    if (this->LastRenderSeconds > 0.0)
    {
      lod *= std::sqrt(this->LastRenderSeconds / allocated);
    }
    lod = std::min(this->MaximumLODFactor, std::max(1.0, lod));
  }
  this->LastLODFactor = lod;
  const double sampleDistance =
    lod * (this->SampleDistance > 0.0 ? this->SampleDistance : this->ComputeSampleDistance());
  this->LastSampleDistance = sampleDistance;

  vtkNew<vtkDOSliceGeometry> geometry;
  const int occlusionFactor = this->RunsOcclusionPasses() ? this->OcclusionImageSampleDistance : 1;
  if (!this->UpdateResources(context, size, occlusionFactor))
  {
    return;
  }

  // Several volumes: the slices cover the box around all of them, in the
  // first one's texture coordinates (the frame).
  const bool multiple = this->FrameVolumes.size() > 1;
  std::array<double, 6> contentBox;
  const bool hasContent = this->ComputeFrameBox(true, contentBox);
  if (multiple)
  {
    std::array<double, 6> frameBox;
    this->ComputeFrameBox(false, frameBox);
    geometry->SetFrameBox(frameBox.data());
  }
  if (this->TightSlicing)
  {
    geometry->SetCuts(this->ClippingPlanes, this->Cropping ? this->CroppingRegionPlanes : nullptr,
      this->CroppingRegionFlags);
  }
  const bool visible = hasContent &&
    geometry->Update(this->FrameVolumes[0].Image, this->FrameVolumes[0].Volume->GetMatrix(),
      ren->GetActiveCamera(), ren->GetTiledAspectRatio(), size, sampleDistance,
      this->MaximumNumberOfSlices, occlusionFactor,
      this->EmptySpaceSkipping ? contentBox.data() : nullptr,
      this->RunsOcclusionPasses() ? this->OcclusionStride() : 1);
  this->LastNumberOfEmptyBlocks = 0;
  for (size_t v = 0; v < this->FrameVolumes.size(); ++v)
  {
    this->LastNumberOfEmptyBlocks += this->EmptySpaces[v]->GetNumberOfEmptyBlocks();
  }
  if (visible && geometry->GetSliceSpacing() > sampleDistance * 1.000001 && !this->WarnedSliceLimit)
  {
    vtkWarningMacro("MaximumNumberOfSlices (" << this->MaximumNumberOfSlices
                                              << ") reached: slices spread to "
                                              << geometry->GetSliceSpacing() << " apart.");
    this->WarnedSliceLimit = true;
  }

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
    finalTarget = this->Sweep(ren, vol, geometry);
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
  state->PopFramebufferBindings();

  if (visible)
  {
    this->Composite(origin, geometry, finalTarget);
  }
}

bool vtkDirectionalOcclusionVolumeMapper::VolumesAligned() const
{
  const FrameVolume& frame = this->FrameVolumes[0];
  int frameDims[3];
  frame.Image->GetDimensions(frameDims);
  for (size_t v = 1; v < this->FrameVolumes.size(); ++v)
  {
    const FrameVolume& own = this->FrameVolumes[v];
    int dims[3];
    own.Image->GetDimensions(dims);
    if (!std::equal(dims, dims + 3, frameDims))
    {
      return false;
    }
    const glm::dmat4 map =
      TextureToTexture(frame.Image, frame.Volume->GetMatrix(), own.Image, own.Volume->GetMatrix());
    for (int c = 0; c < 4; ++c)
    {
      for (int r = 0; r < 4; ++r)
      {
        // Texture coordinates: a millionth of the volume is far below a voxel.
        if (std::abs(map[c][r] - (c == r ? 1.0 : 0.0)) > 1e-6)
        {
          return false;
        }
      }
    }
  }
  return true;
}

bool vtkDirectionalOcclusionVolumeMapper::ComputeFrameBox(
  bool occupied, std::array<double, 6>& box) const
{
  // Every volume's voxel box (or the box of its occupied blocks), mapped into
  // the first volume's texture space.
  box = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  bool any = false;
  for (size_t v = 0; v < this->FrameVolumes.size(); ++v)
  {
    const FrameVolume& frame = this->FrameVolumes[0];
    const FrameVolume& own = this->FrameVolumes[v];
    int dims[3];
    own.Image->GetDimensions(dims);
    double local[6];
    if (occupied)
    {
      if (!this->EmptySpaces[v]->GetOccupiedBox(local))
      {
        continue;
      }
    }
    else
    {
      for (int a = 0; a < 3; ++a)
      {
        local[a] = 0.5 / dims[a];
        local[a + 3] = 1.0 - 0.5 / dims[a];
      }
    }
    any = true;
    const glm::dmat4 volumeToFrame =
      TextureToTexture(own.Image, own.Volume->GetMatrix(), frame.Image, frame.Volume->GetMatrix());
    for (int corner = 0; corner < 8; ++corner)
    {
      glm::dvec4 p(1.0);
      for (int a = 0; a < 3; ++a)
      {
        p[a] = local[a + (((corner >> a) & 1) ? 3 : 0)];
      }
      const glm::dvec4 q = volumeToFrame * p;
      for (int a = 0; a < 3; ++a)
      {
        box[a] = std::min(box[a], q[a]);
        box[a + 3] = std::max(box[a + 3], q[a]);
      }
    }
  }
  return any;
}

void vtkDirectionalOcclusionVolumeMapper::SetVolumeUniforms(
  vtkShaderProgram* program, vtkDOSliceGeometry* geometry, int v, bool gradient)
{
  const std::string i = std::to_string(v);
  auto name = [&i](const char* base) { return std::string(base) + i; };
  vtkDOVolumeTexture* volume = this->VolumeTextures[v];
  vtkDOTransferFunctionTables* tables = this->TableSets[v];
  program->SetUniformi(name("volumeTexture").c_str(), volume->GetTexture(0)->GetTextureUnit());
  program->SetUniformi(
    name("colorOpacityTable").c_str(), tables->GetColorOpacityTexture()->GetTextureUnit());
  float scale, shift;
  tables->GetNormalizedScalarToTexture(scale, shift);
  const float scalarToTable[2] = { scale, shift };
  program->SetUniform2f(name("scalarToTable").c_str(), scalarToTable);
  program->SetUniform4f(name("extinctionScale").c_str(), tables->GetExtinctionScales().data());
  vtkDOEmptySpaceGrid* grid = this->EmptySpaces[v];
  program->SetUniformi(name("occupancyTexture").c_str(), grid->GetTexture()->GetTextureUnit());
  float blockScale[3], inverseBlocks[3];
  grid->GetShaderScales(blockScale, inverseBlocks);
  program->SetUniform3f(name("blockScale").c_str(), blockScale);
  program->SetUniform3f(name("inverseBlocks").c_str(), inverseBlocks);

  const int* dims = volume->GetDimensions();
  glm::dmat3 gradientToWorld = geometry->GetIndexGradientToWorld();
  if (this->FrameVolumes.size() > 1)
  {
    const FrameVolume& frame = this->FrameVolumes[0];
    const FrameVolume& own = this->FrameVolumes[v];
    const glm::dmat4 frameToVolume =
      TextureToTexture(frame.Image, frame.Volume->GetMatrix(), own.Image, own.Volume->GetMatrix());
    float matrix[16];
    for (int c = 0; c < 4; ++c)
    {
      for (int r = 0; r < 4; ++r)
      {
        matrix[4 * c + r] = static_cast<float>(frameToVolume[c][r]);
      }
    }
    program->SetUniformMatrix4x4(name("frameToVolume").c_str(), matrix);
    const glm::dvec3 boxMin(0.5 / dims[0], 0.5 / dims[1], 0.5 / dims[2]);
    SetVec3(program, name("volumeBoxMin").c_str(), boxMin);
    SetVec3(program, name("volumeBoxMax").c_str(), glm::dvec3(1.0) - boxMin);
    // Gradients are covectors: index_v = A index_0 + b gives grad_0 = A^T grad_v.
    const int* frameDims = this->VolumeTextures[0]->GetDimensions();
    glm::dmat3 toIndex(1.0), fromFrameIndex(1.0), fromIndex(1.0);
    for (int a = 0; a < 3; ++a)
    {
      toIndex[a][a] = dims[a];
      fromFrameIndex[a][a] = 1.0 / frameDims[a];
      fromIndex[a][a] = 1.0 / dims[a];
    }
    SetMat3(program, name("gradientToFrame").c_str(),
      glm::transpose(toIndex * glm::dmat3(frameToVolume) * fromFrameIndex));
    const glm::dmat3 textureToWorld(
      vtkDOSliceGeometry::TextureToWorld(own.Image, own.Volume->GetMatrix()));
    gradientToWorld = glm::transpose(glm::inverse(textureToWorld * fromIndex));
  }
  if (gradient)
  {
    const float texel[3] = { 1.0f / dims[0], 1.0f / dims[1], 1.0f / dims[2] };
    program->SetUniform3f(name("texelSize").c_str(), texel);
  }
  if (tables->GetUsesGradientOpacity())
  {
    SetMat3(program, name("gradientToWorld").c_str(), gradientToWorld);
    program->SetUniformi(
      name("gradientOpacityTable").c_str(), tables->GetGradientOpacityTexture()->GetTextureUnit());
    float scales[4], shifts[4];
    for (int c = 0; c < 4; ++c)
    {
      tables->GetGradientToTexture(
        std::min(c, tables->GetNumberOfClasses() - 1), scales[c], shifts[c]);
    }
    program->SetUniform4f(name("gradientToTableScale").c_str(), scales);
    program->SetUniform4f(name("gradientToTableShift").c_str(), shifts);
  }
  if (tables->GetUsesTransferFunction2D())
  {
    program->SetUniformi(
      name("transfer2D").c_str(), tables->GetTransfer2DTexture()->GetTextureUnit());
    float mapping[4];
    tables->GetTransfer2DMapping(mapping);
    program->SetUniform4f(name("transfer2DMapping").c_str(), mapping);
  }
}

void vtkDirectionalOcclusionVolumeMapper::SetCommonUniforms(vtkShaderProgram* program,
  vtkDOSliceGeometry* geometry, const std::vector<float>& clipPlanes, bool gradient)
{
  vtkDOVolumeTexture* volume = this->VolumeTextures[0];
  const int bricks = volume->GetNumberOfBricks();
  if (bricks > 1)
  {
    static const char* const samplers[vtkDOVolumeTexture::MaximumNumberOfBricks] = { nullptr,
      "volumeBrick1", "volumeBrick2", "volumeBrick3", "volumeBrick4", "volumeBrick5",
      "volumeBrick6", "volumeBrick7" };
    std::vector<float> scales(3 * bricks), shifts(3 * bricks);
    for (int b = 0; b < bricks; ++b)
    {
      if (b > 0)
      {
        program->SetUniformi(samplers[b], volume->GetTexture(b)->GetTextureUnit());
      }
      volume->GetBrickTransform(b, &scales[3 * b], &shifts[3 * b]);
    }
    program->SetUniform3fv("brickScale", bricks, reinterpret_cast<float(*)[3]>(scales.data()));
    program->SetUniform3fv("brickShift", bricks, reinterpret_cast<float(*)[3]>(shifts.data()));
    const vtkDOVolumeTexture::BrickGrid& grid = volume->GetBrickGrid();
    const int* dims = volume->GetDimensions();
    const float dimensions[3] = { float(dims[0]), float(dims[1]), float(dims[2]) };
    const float step[3] = { float(grid.Step[0]), float(grid.Step[1]), float(grid.Step[2]) };
    program->SetUniform3f("volumeDimensions", dimensions);
    program->SetUniform3f("brickStep", step);
    const float counts[3] = { float(grid.Counts[0]), float(grid.Counts[1]), float(grid.Counts[2]) };
    program->SetUniform3f("brickCounts", counts);
  }
  for (size_t v = 0; v < this->FrameVolumes.size(); ++v)
  {
    this->SetVolumeUniforms(program, geometry, static_cast<int>(v), gradient);
  }
  SetVec3(program, "boxMin", geometry->GetTextureBoxMin());
  SetVec3(program, "boxMax", geometry->GetTextureBoxMax());
  program->SetUniformf("sliceSpacing", static_cast<float>(geometry->GetSliceSpacing()));
  if (!clipPlanes.empty())
  {
    program->SetUniform4fv(
      "clipPlanes", static_cast<int>(clipPlanes.size() / 4), clipPlanes.data());
  }
  if (this->Cropping)
  {
    const std::array<double, 6> crop =
      geometry->CroppingPlanesToTexture(this->CroppingRegionPlanes);
    float cropping[6];
    for (int i = 0; i < 6; i += 2)
    {
      // A plane pair given in decreasing order still bounds the middle band.
      cropping[i] = static_cast<float>(std::min(crop[i], crop[i + 1]));
      cropping[i + 1] = static_cast<float>(std::max(crop[i], crop[i + 1]));
    }
    program->SetUniform1fv("croppingPlanes", 6, cropping);
    program->SetUniformi("croppingFlags", this->CroppingRegionFlags);
  }
}

int vtkDirectionalOcclusionVolumeMapper::Sweep(
  vtkRenderer* ren, vtkVolume* vol, vtkDOSliceGeometry* geometry)
{
  vtkOpenGLRenderWindow* context = this->Context;
  vtkOpenGLState* state = context->GetState();
  // Shading follows the first volume's property.
  vtkVolumeProperty* property = this->FrameVolumes[0].Volume->GetProperty();
  const bool occlusion = this->RunsOcclusionPasses();

  const std::vector<glm::dvec4> planes = geometry->PlanesToTexture(this->ClippingPlanes);
  if (planes.size() > static_cast<size_t>(MaximumNumberOfClippingPlanes))
  {
    vtkErrorMacro("At most " << MaximumNumberOfClippingPlanes << " clipping planes are supported; "
                             << planes.size() << " given.");
    return -1;
  }
  std::vector<float> clipPlanes;
  for (const glm::dvec4& p : planes)
  {
    // Normalised, so float precision does not depend on the world's scale.
    const double n = std::max(glm::length(glm::dvec3(p)), 1e-300);
    for (int c = 0; c < 4; ++c)
    {
      clipPlanes.push_back(static_cast<float>(p[c] / n));
    }
  }

  vtkDOShaderPrograms::SliceFeatures features;
  features.Occlusion = occlusion;
  // Interactive level of detail: half the disk's taps.
  const int taps =
    this->LastLODFactor > 1.0 ? std::max(4, this->KernelSamples / 2) : this->KernelSamples;
  features.KernelTaps = std::min(taps, this->KernelSamples);
  features.LineDirections = this->LineDirections();
  features.OcclusionStride = this->OcclusionStride();
  features.PrefilteredExtinction = this->UsesPrefilteredExtinction();
  features.Shade = property->GetShade(0) != 0;
  features.Volumes.clear();
  for (size_t v = 0; v < this->FrameVolumes.size(); ++v)
  {
    vtkDOShaderPrograms::VolumeFeatures f;
    f.Components = this->VolumeTextures[v]->GetNumberOfComponents();
    f.Independent = this->TableSets[v]->GetNumberOfClasses() > 1;
    f.GradientOpacity = this->TableSets[v]->GetUsesGradientOpacity();
    f.TransferFunction2D = this->TableSets[v]->GetUsesTransferFunction2D();
    features.Volumes.push_back(f);
  }
  features.ClipPlanes = static_cast<int>(planes.size());
  features.Cropping = this->Cropping != 0;
  features.Perspective = !geometry->GetParallelProjection();
  features.Jitter = this->UseJittering;
  features.Bricks = this->VolumeTextures[0]->GetNumberOfBricks();
  features.ViewOcclusion = this->DirectionalOcclusion && !occlusion;
  // With (nearly) no empty block, the per-sample block test only costs.
  // Several volumes on different grids keep only the slices cut to their
  // occupied blocks: the grids do not line up, so rays cannot jump, and
  // testing every sample against every grid cost more than it saved (2
  // rotated heads). On one grid and placement (a segmentation of the CT's
  // grid) they share the blocks: rays jump where no volume has anything.
  features.AlignedVolumes = this->FrameVolumes.size() > 1 && this->VolumesAligned();
  features.EmptySpaceSkipping = this->EmptySpaceSkipping &&
    (this->FrameVolumes.size() == 1 || features.AlignedVolumes) &&
    this->LastNumberOfEmptyBlocks > 0.05 * this->GetNumberOfBlocks();

  vtkOpenGLQuadHelper* occlusionQuad =
    occlusion ? this->Programs->BindOcclusionProgram(context, features) : nullptr;
  vtkOpenGLQuadHelper* eyeQuad = this->Programs->BindEyeProgram(context, features);
  if (!eyeQuad || (occlusion && !occlusionQuad))
  {
    return -1;
  }

  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  vtkDOOcclusionBuffers* buffers = this->Buffers;
  std::vector<vtkTextureObject*> textures = { buffers->GetDepthTexture(), buffers->GetEyeTexture(0),
    buffers->GetEyeTexture(1) };
  for (int b = 1; b < features.Bricks; ++b)
  {
    textures.push_back(this->VolumeTextures[0]->GetTexture(b));
  }
  for (size_t v = 0; v < this->FrameVolumes.size(); ++v)
  {
    vtkDOTransferFunctionTables* tables = this->TableSets[v];
    textures.push_back(this->VolumeTextures[v]->GetTexture(0));
    textures.push_back(this->EmptySpaces[v]->GetTexture());
    textures.push_back(tables->GetColorOpacityTexture());
    textures.push_back(tables->GetGradientOpacityTexture());
    if (tables->GetUsesTransferFunction2D())
    {
      textures.push_back(tables->GetTransfer2DTexture());
    }
  }
  if (features.PrefilteredExtinction)
  {
    for (size_t v = 0; v < this->FrameVolumes.size(); ++v)
    {
      textures.push_back(this->Extinctions[v]->GetTexture());
    }
  }
  if (occlusion)
  {
    for (int k = 0; k < 2; ++k)
    {
      for (int i = 0; i < buffers->GetNumberOfStateTargets(); ++i)
      {
        textures.push_back(buffers->GetOcclusionTexture(k, i));
      }
    }
    textures.push_back(buffers->GetStackTexture());
  }
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
  if (static_cast<int>(textures.size()) > units)
  {
    vtkErrorMacro("This frame needs " << textures.size() << " textures (" << features.Bricks
                                      << " volume bricks) but the context has " << units
                                      << " texture units; raise BrickMemoryLimit.");
    return -1;
  }
  for (vtkTextureObject* t : textures)
  {
    t->Activate();
  }

  const bool gradient = features.Shade || features.ClassifiesByGradient();
  const int f = occlusion ? this->OcclusionImageSampleDistance : 1;
  const int occlusionWidth = buffers->GetOcclusionWidth();
  const int occlusionHeight = buffers->GetOcclusionHeight();
  const double theta = vtkMath::RadiansFromDegrees(this->ConeAngle);

  // Eye-pass uniforms constant over the frame (also those of its open-ray
  // test variant, which ends the sweep once no ray is left open).
  const float termination =
    this->EarlyRayTermination ? static_cast<float>(TerminationOpacity) : 2.0f;
  auto setEyeFrameUniforms = [&](vtkShaderProgram* program, bool withGradient)
  {
    this->SetCommonUniforms(program, geometry, clipPlanes, withGradient);
    program->SetUniformi("sceneDepth", buffers->GetDepthTexture()->GetTextureUnit());
    const glm::dvec4& dc = geometry->GetDepthCoefficients();
    const float depthCoefficients[4] = { static_cast<float>(dc.x), static_cast<float>(dc.y),
      static_cast<float>(dc.z), static_cast<float>(dc.w) };
    program->SetUniform4f("depthCoefficients", depthCoefficients);
    SetMat3(program, "eyeToTexture", geometry->GetEyeToTextureLinear());
    program->SetUniformf("terminationOpacity", termination);
    program->SetUniformf("nearDepth", static_cast<float>(geometry->GetNearDepth()));
  };
  vtkShaderProgram* eyeProgram = eyeQuad->Program;
  setEyeFrameUniforms(eyeProgram, gradient);
  if (occlusion)
  {
    eyeProgram->SetUniformi("visibilityStack", buffers->GetStackTexture()->GetTextureUnit());
    const float stackScale[2] = { 1.0f / (f * occlusionWidth), 1.0f / (f * occlusionHeight) };
    eyeProgram->SetUniform2f("stackScale", stackScale);
    eyeProgram->SetUniformf("stackDepth", static_cast<float>(buffers->GetStackDepth()));
  }
  if (features.Shade)
  {
    SetMat3(eyeProgram, "gradientToEye", geometry->GetIndexGradientToEye());
    // Normalised scalar units: 1e-4 of the range per voxel.
    eyeProgram->SetUniformf("gradientThreshold", 1e-4f);
    this->SetLightingUniforms(ren, vol, eyeProgram);
  }

  // Occlusion-pass uniforms constant over the frame, and its rectangle: the
  // screen rectangle at 1/f resolution, one texel wider on each side so the eye
  // pass's bilinear reads of the stack stay inside what was written.
  const std::array<int, 4>& rect = geometry->GetScreenRect();
  std::array<int, 4> coarse = { 0, 0, 0, 0 };
  std::array<double, 4> coarsePixels = { 0, 0, 0, 0 };
  if (occlusion)
  {
    vtkShaderProgram* program = occlusionQuad->Program;
    context->GetShaderCache()->ReadyShaderProgram(program);
    this->SetCommonUniforms(program, geometry, clipPlanes, gradient);
    const float inverseSize[2] = { 1.0f / occlusionWidth, 1.0f / occlusionHeight };
    program->SetUniform2f("inverseBufferSize", inverseSize);
    if (features.LineDirections > 0)
    {
      this->Kernel->SetNumberOfDirections(features.LineDirections, theta);
      program->SetUniform1fv(
        "lineSecants", features.LineDirections, this->Kernel->GetDirectionSecants().data());
    }
    else
    {
      this->Kernel->SetNumberOfTaps(features.KernelTaps);
      program->SetUniform2fv("kernelTaps", features.KernelTaps, this->Kernel->GetTaps().data());
      program->SetUniformf(
        "occlusionPathScale", static_cast<float>(vtkDOConeKernel::MeanSecant(theta)));
    }
    SetMat3(program, "eyeToTexture", geometry->GetEyeToTextureLinear());
    for (size_t v = 0; features.PrefilteredExtinction && v < this->FrameVolumes.size(); ++v)
    {
      const std::string i = std::to_string(v);
      program->SetUniformi(
        ("extinctionTexture" + i).c_str(), this->Extinctions[v]->GetTexture()->GetTextureUnit());
      float scale3[3];
      this->Extinctions[v]->GetTextureScale(scale3);
      program->SetUniform3f(("extinctionTextureScale" + i).c_str(), scale3);
    }
    // One texel beyond the rectangle, for the eye pass's bilinear reads. (A
    // margin of the cone's whole sideways reach was tried: on the CT head it
    // changed nothing measurable and made full-resolution lines 2.6x slower.)
    const int margin = 1;
    const int x0 = std::max(0, rect[0] / f - margin);
    const int y0 = std::max(0, rect[1] / f - margin);
    const int x1 = std::min(occlusionWidth, (rect[0] + rect[2] + f - 1) / f + margin);
    const int y1 = std::min(occlusionHeight, (rect[1] + rect[3] + f - 1) / f + margin);
    coarse = { x0, y0, x1 - x0, y1 - y0 };
    coarsePixels = { double(x0 * f), double(y0 * f), double(x1 * f), double(y1 * f) };
  }

  auto setPatch = [](vtkShaderProgram* program, const vtkDOSliceGeometry::AffinePatch& eye,
                    const vtkDOSliceGeometry::AffinePatch& tex)
  {
    SetVec3(program, "eyeOrigin", eye.Origin);
    SetVec3(program, "eyeU", eye.U);
    SetVec3(program, "eyeV", eye.V);
    SetVec3(program, "textureOrigin", tex.Origin);
    SetVec3(program, "textureU", tex.U);
    SetVec3(program, "textureV", tex.V);
  };

  const int slices = geometry->GetNumberOfSlices();
  const int group = occlusion ? buffers->GetStackDepth() : slices;

  vtkOpenGLQuadHelper* testQuad = nullptr;
  if (this->EarlyRayTermination && slices > group)
  {
    vtkDOShaderPrograms::SliceFeatures test = features;
    test.Occlusion = test.Shade = test.ViewOcclusion = false;
    test.OpenRayTest = true;
    testQuad = this->Programs->BindEyeProgram(context, test);
    if (testQuad)
    {
      setEyeFrameUniforms(testQuad->Program, false);
    }
  }
  // Rays of the screen rectangle still open after eye buffer `target`, over
  // the slices from `next` on (an occlusion query; the other eye buffer is
  // bound with colour writes off, so nothing changes).
  auto countOpenRays = [&](int next, int target) -> GLuint
  {
    vtkShaderProgram* program = testQuad->Program;
    context->GetShaderCache()->ReadyShaderProgram(program);
    setPatch(program, geometry->GetEyePatch(next), geometry->GetTexturePatch(next));
    program->SetUniformf("firstSliceDepth", static_cast<float>(geometry->GetSliceDepth(next)));
    program->SetUniformi("sliceCount", slices - next);
    program->SetUniformi("previousEye", buffers->GetEyeTexture(target)->GetTextureUnit());
    buffers->BindEyeTarget(1 - target);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    state->vtkglViewport(rect[0], rect[1], rect[2], rect[3]);
    if (!this->SaturationQuery)
    {
      glGenQueries(1, &this->SaturationQuery);
    }
    glBeginQuery(GL_SAMPLES_PASSED, this->SaturationQuery);
    testQuad->Render();
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint open = 1;
    glGetQueryObjectuiv(this->SaturationQuery, GL_QUERY_RESULT, &open);
    return open;
  };
  int occlusionRead = 0;
  int eyeRead = 0;
  for (int first = 0; first < slices; first += group)
  {
    const int count = std::min(group, slices - first);
    if (occlusion)
    {
      vtkShaderProgram* program = occlusionQuad->Program;
      context->GetShaderCache()->ReadyShaderProgram(program);
      state->vtkglViewport(coarse[0], coarse[1], coarse[2], coarse[3]);
      const int stride = features.OcclusionStride;
      for (int j = 0; j < count; j += stride)
      {
        const int i = first + j;
        const int write = 1 - occlusionRead;
        buffers->BindOcclusionTarget(write, j, stride);
        setPatch(program, geometry->GetEyePatch(i, coarsePixels),
          geometry->GetTexturePatch(i, coarsePixels));
        const double depth = geometry->GetSliceDepth(i);
        program->SetUniformf("sliceDepth", static_cast<float>(depth));
        program->SetUniformi("sliceCount", count - j);
        // Lateral reach of the cone over one update, at the depth of the
        // previous update, in coarse texels.
        const double span = stride * geometry->GetSliceSpacing();
        const double nearer = std::max(depth - span, 1e-12);
        const double pixelsPerUnit = geometry->PixelsPerWorldUnit(nearer) / f;
        if (features.LineDirections > 0)
        {
          static const char* const samplers[4] = { "previousLines0", "previousLines1",
            "previousLines2", "previousLines3" };
          for (int t = 0; t < features.LineDirections / 4; ++t)
          {
            program->SetUniformi(
              samplers[t], buffers->GetOcclusionTexture(occlusionRead, t)->GetTextureUnit());
          }
          // Each direction's line moves span * tan(alpha_k) sideways per update.
          const std::vector<float>& lateral = this->Kernel->GetDirectionOffsets();
          std::vector<float> offsets(lateral.size());
          for (size_t c = 0; c < lateral.size(); c += 2)
          {
            offsets[c] = static_cast<float>(lateral[c] * span * pixelsPerUnit / occlusionWidth);
            offsets[c + 1] =
              static_cast<float>(lateral[c + 1] * span * pixelsPerUnit / occlusionHeight);
          }
          program->SetUniform2fv("lineOffsets", features.LineDirections, offsets.data());
        }
        else
        {
          program->SetUniformi(
            "previousOcclusion", buffers->GetOcclusionTexture(occlusionRead)->GetTextureUnit());
          const double radius = vtkDOConeKernel::DiskRadius(theta, span) * pixelsPerUnit;
          const float kernelScale[2] = { static_cast<float>(radius / occlusionWidth),
            static_cast<float>(radius / occlusionHeight) };
          program->SetUniform2f("kernelScale", kernelScale);
        }
        occlusionQuad->Render();
        ++this->LastNumberOfOcclusionPasses;
        occlusionRead = write;
      }
    }

    context->GetShaderCache()->ReadyShaderProgram(eyeProgram);
    state->vtkglViewport(rect[0], rect[1], rect[2], rect[3]);
    const int write = 1 - eyeRead;
    buffers->BindEyeTarget(write);
    setPatch(eyeProgram, geometry->GetEyePatch(first), geometry->GetTexturePatch(first));
    eyeProgram->SetUniformf("firstSliceDepth", static_cast<float>(geometry->GetSliceDepth(first)));
    eyeProgram->SetUniformi("sliceCount", count);
    eyeProgram->SetUniformi("previousEye", buffers->GetEyeTexture(eyeRead)->GetTextureUnit());
    eyeQuad->Render();
    eyeRead = write;
    ++this->LastNumberOfEyePasses;
    this->LastNumberOfPixelSlices += double(rect[2]) * rect[3] * count;
    this->LastNumberOfSlices = first + count;
    if (testQuad && first + count < slices && countOpenRays(first + count, eyeRead) == 0)
    {
      this->LastNumberOfSkippedSlices = slices - (first + count);
      break; // every ray has stopped
    }
  }

  for (vtkTextureObject* t : textures)
  {
    t->Deactivate();
  }
  return eyeRead;
}

void vtkDirectionalOcclusionVolumeMapper::SetLightingUniforms(
  vtkRenderer* ren, vtkVolume* vol, vtkShaderProgram* program)
{
  vtkVolumeProperty* property = vol->GetProperty();
  program->SetUniformf("ambient", static_cast<float>(property->GetAmbient(0)));
  program->SetUniformf("diffuse", static_cast<float>(property->GetDiffuse(0)));
  program->SetUniformf("specular", static_cast<float>(property->GetSpecular(0)));
  program->SetUniformf("specularPower", static_cast<float>(property->GetSpecularPower(0)));

  // Lights as directions toward them, in eye space.
  vtkMatrix4x4* view = ren->GetActiveCamera()->GetModelViewTransformMatrix();
  float directions[vtkDOShaderPrograms::MaximumNumberOfLights][3] = {};
  float colors[vtkDOShaderPrograms::MaximumNumberOfLights][3] = {};
  int count = 0;
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || count == vtkDOShaderPrograms::MaximumNumberOfLights)
    {
      continue;
    }
    double p[3], f[3], d[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    for (int r = 0; r < 3; ++r)
    {
      d[r] = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        d[r] += view->GetElement(r, c) * (p[c] - f[c]);
      }
    }
    if (vtkMath::Normalize(d) == 0.0)
    {
      continue;
    }
    const double* color = light->GetDiffuseColor();
    for (int c = 0; c < 3; ++c)
    {
      directions[count][c] = static_cast<float>(d[c]);
      colors[count][c] = static_cast<float>(color[c] * light->GetIntensity());
    }
    ++count;
  }
  program->SetUniformi("numberOfLights", count);
  program->SetUniform3fv("lightDirection", vtkDOShaderPrograms::MaximumNumberOfLights, directions);
  program->SetUniform3fv("lightColor", vtkDOShaderPrograms::MaximumNumberOfLights, colors);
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
  vtkOpenGLQuadHelper* quad = this->Programs->BindCompositeProgram(this->Context);
  if (!quad)
  {
    return;
  }
  vtkTextureObject* eye = this->Buffers->GetEyeTexture(target);
  eye->Activate();
  quad->Program->SetUniformi("eyeBuffer", eye->GetTextureUnit());
  const std::array<int, 4>& rect = geometry->GetScreenRect();
  const float w = static_cast<float>(this->Buffers->GetWidth());
  const float h = static_cast<float>(this->Buffers->GetHeight());
  const float rectangle[4] = { rect[0] / w, rect[1] / h, rect[2] / w, rect[3] / h };
  quad->Program->SetUniform4f("rectangle", rectangle);

  // Premultiplied colour over what is there: C + (1 - A) * background.
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglViewport(origin[0] + rect[0], origin[1] + rect[1], rect[2], rect[3]);
  quad->Render();
  eye->Deactivate();
}

void vtkDirectionalOcclusionVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  for (int v = 0; v < MaximumNumberOfVolumes; ++v)
  {
    this->VolumeTextures[v]->ReleaseGraphicsResources(window);
    this->TableSets[v]->ReleaseGraphicsResources(window);
  }
  for (auto& grid : this->EmptySpaces)
  {
    grid->ReleaseGraphicsResources(window);
  }
  for (auto& extinction : this->Extinctions)
  {
    extinction->ReleaseGraphicsResources(window);
  }
  this->Buffers->ReleaseGraphicsResources(window);
  this->Programs->ReleaseGraphicsResources(window);
  if (this->SaturationQuery)
  {
    if (auto* context = vtkOpenGLRenderWindow::SafeDownCast(window))
    {
      context->MakeCurrent();
      glDeleteQueries(1, &this->SaturationQuery);
    }
    this->SaturationQuery = 0;
  }
  this->Context = nullptr;
}

void vtkDirectionalOcclusionVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ConeAngle: " << this->ConeAngle << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "KernelSamples: " << this->KernelSamples << "\n";
  os << indent << "MaximumNumberOfSlices: " << this->MaximumNumberOfSlices << "\n";
  os << indent << "OcclusionImageSampleDistance: " << this->OcclusionImageSampleDistance << "\n";
  os << indent << "SlicesPerPass: " << this->SlicesPerPass << "\n";
  os << indent << "SlicesPerOcclusionUpdate: " << this->SlicesPerOcclusionUpdate << "\n";
  os << indent << "OcclusionMode: "
     << (this->OcclusionMode == STRAIGHT_LINES ? "STRAIGHT_LINES" : "DISK_BLUR") << "\n";
  os << indent << "DirectionalOcclusion: " << this->DirectionalOcclusion << "\n";
  os << indent << "UseJittering: " << this->UseJittering << "\n";
  os << indent << "BrickMemoryLimit: " << this->BrickMemoryLimit << " MiB\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "TightSlicing: " << this->TightSlicing << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "AutoAdjustSampleDistances: " << this->AutoAdjustSampleDistances << "\n";
  os << indent << "MaximumLODFactor: " << this->MaximumLODFactor << "\n";
  os << indent << "LastLODFactor: " << this->LastLODFactor << "\n";
  os << indent << "LastNumberOfEyePasses: " << this->LastNumberOfEyePasses << "\n";
  os << indent << "LastNumberOfOcclusionPasses: " << this->LastNumberOfOcclusionPasses << "\n";
  os << indent << "LastNumberOfPixelSlices: " << this->LastNumberOfPixelSlices << "\n";
  os << indent << "LastNumberOfSkippedSlices: " << this->LastNumberOfSkippedSlices << "\n";
  os << indent << "LastNumberOfEmptyBlocks: " << this->LastNumberOfEmptyBlocks << "\n";
  os << indent << "VolumesOfLastFrame: " << this->FrameVolumes.size() << "\n";
  os << indent << "CaptureFloatImage: " << this->CaptureFloatImage << "\n";
  os << indent << "LastNumberOfSlices: " << this->LastNumberOfSlices << "\n";
  os << indent << "LastSampleDistance: " << this->LastSampleDistance << "\n";
}
