/**
 * @class vtkDOVolumeInput
 * @brief Everything the mapper keeps for one volume of a frame (one input
 * port): its 3D texture, transfer-function tables, empty-space grid and
 * prefiltered extinction, and where it sits relative to the frame volume.
 *
 * In the spirit of VTK's vtkVolumeInputHelper: the mapper holds one per
 * port, each brings its own resources up to date, lists the textures it
 * needs bound and sets the uniforms of its instance of Shaders/vtkDOVolume.glsl
 * (name + index). Volume 0 is the frame: the slices are laid out in its
 * texture coordinates, which the others map from.
 */

#ifndef vtkDOVolumeInput_h
#define vtkDOVolumeInput_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOShaderSource.h"              // for VolumeFeatures
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"
#include "vtkTimeStamp.h" // for vtkTimeStamp

#include <glm/glm.hpp> // for glm::dmat4

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkDOEmptySpaceGrid;
class vtkDOExtinctionVolume;
class vtkDOLabelMap;
class vtkDOSliceGeometry;
class vtkDOTransferFunctionTables;
class vtkDOUploadProgress;
class vtkDOVolumeTexture;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOVolumeInput : public vtkObject
{
public:
  static vtkDOVolumeInput* New();
  vtkTypeMacro(vtkDOVolumeInput, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// This frame's data (validated by the mapper), its scalars and its prop.
  void SetInput(int index, vtkImageData* image, vtkDataArray* scalars, vtkVolume* volume);
  vtkImageData* GetImage() const { return this->Image; }
  /// World length of the smallest voxel step along any index axis (through
  /// the volume's matrix), of the image and volume last set.
  double SmallestVoxelStep() const;
  vtkVolume* GetVolume() const { return this->Volume; }

  /**
   * A label-map mask on this volume's grid (vtkDOLabelMap), or null, and
   * vtkGPUVolumeRayCastMapper's MaskBlendFactor. It takes part where the
   * factor is above 0 and the property gives some label a function.
   */
  void SetLabelMap(vtkImageData* labels, float blendFactor);

  /// Whether this frame classifies by the label map.
  bool UsesLabelMap() const;

  /**
   * Uploads the volume and rebuilds the tables and the empty-space grid,
   * each only when what it depends on changed. False when one fails:
   * `error` then says why, or is empty when the failing piece reported its
   * own error. `allowBricks` false refuses a volume that needs more than one
   * brick. An upload advances `progress` (when given) by the work
   * GetUploadWork announced.
   */
  bool Update(vtkOpenGLRenderWindow* context, double brickLimitBytes, bool allowBricks,
    std::string& error, vtkDOUploadProgress* progress = nullptr);

  /**
   * The per-voxel work (vtkDOUploadProgress units) that Update and
   * UpdateExtinction will do for the data of this frame: 0 when the texture
   * is up to date, else the range, texture and empty-space grid of every
   * voxel, and with `extinction` (the frame uses the prefiltered extinction)
   * the extinction volume's.
   */
  double GetUploadWork(double brickLimitBytes, bool extinction) const;

  /// Whether the occlusion passes can read this volume's prefiltered
  /// extinction: one component, 1D functions, blocks in one texture.
  bool SupportsPrefilteredExtinction(vtkOpenGLRenderWindow* context, double limitBytes) const;
  bool UpdateExtinction(vtkOpenGLRenderWindow* context, vtkDOUploadProgress* progress = nullptr);

  /// How the shaders classify this volume.
  vtkDOShaderSource::VolumeFeatures GetFeatures() const;

  /// The textures a frame binds for this volume (all bricks for volume 0).
  void AddTextures(
    std::vector<vtkTextureObject*>& textures, bool prefiltered, bool preintegrated) const;

  /**
   * Uniforms of this volume's instance of vtkDOVolume.glsl (and, for
   * volume 0, of its bricks). `frame` is volume 0; `multiple` whether the
   * frame has several volumes.
   */
  void SetUniforms(vtkShaderProgram* program, vtkDOSliceGeometry* geometry,
    const vtkDOVolumeInput* frame, bool multiple, bool gradient, bool prefiltered,
    bool preintegrated) const;

  /// This volume's texture coordinates to those of `other`.
  glm::dmat4 TextureToTextureOf(const vtkDOVolumeInput* other) const;

  /// Whether this volume has `other`'s grid and placement.
  bool AlignedWith(const vtkDOVolumeInput* other) const;

  /**
   * Grows `box` (the frame's texture coordinates) by this volume's voxel
   * box, or by the box of its occupied blocks; false when it has none.
   */
  bool GrowFrameBox(const vtkDOVolumeInput* frame, bool occupied, std::array<double, 6>& box) const;

  /// Appends the boxes of this volume's occupied blocks, in the frame
  /// volume's texture coordinates (each block's corners' bounds).
  void AddOccupiedBlockBoxes(
    const vtkDOVolumeInput* frame, std::vector<std::array<double, 6>>& boxes) const;

  vtkDOVolumeTexture* GetTexture() { return this->Texture; }
  vtkDOTransferFunctionTables* GetTables() { return this->Tables; }
  vtkDOLabelMap* GetLabelMap() { return this->LabelMap; }
  vtkDOEmptySpaceGrid* GetEmptySpace() { return this->EmptySpace; }
  int GetNumberOfUploads() const;
  int GetNumberOfTableBuilds() const;

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOVolumeInput();
  ~vtkDOVolumeInput() override;

private:
  vtkDOVolumeInput(const vtkDOVolumeInput&) = delete;
  void operator=(const vtkDOVolumeInput&) = delete;

  void SetBrickUniforms(vtkShaderProgram* program) const;
  void SetPlacementUniforms(
    vtkShaderProgram* program, const vtkDOVolumeInput* frame, glm::dmat3& gradientToWorld) const;
  void SetClassificationUniforms(
    vtkShaderProgram* program, const glm::dmat3& gradientToWorld, bool gradient) const;
  vtkMTimeType DataTime() const;
  /// The world length of VTK's sample (the smallest voxel step), which a
  /// label's opacity is for.
  double LabelSampleDistance() const;
  void SetLabelMapUniforms(vtkShaderProgram* program, const glm::dmat3& gradientToWorld) const;
  /// Dependent four-component input: components 0 to 2 are RGB.
  bool DirectColor() const;

  int Index = 0;
  vtkImageData* Image = nullptr;
  vtkDataArray* Scalars = nullptr;
  vtkVolume* Volume = nullptr;
  vtkNew<vtkDOVolumeTexture> Texture;
  vtkNew<vtkDOTransferFunctionTables> Tables;
  vtkNew<vtkDOEmptySpaceGrid> EmptySpace;
  vtkNew<vtkDOExtinctionVolume> Extinction;
  vtkNew<vtkDOLabelMap> LabelMap;
  vtkImageData* Labels = nullptr;
  float LabelBlendFactor = 1.0f;
  bool LabelMapInGrid = false; // whether the empty-space grid holds the labels' opacity
  vtkTimeStamp LabelMapToggled;
};

#endif
