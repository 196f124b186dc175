/**
 * @class vtkDOTransferFunctionTables
 * @brief Float lookup tables of one volume's vtkVolumeProperty transfer
 * functions.
 *
 * Colour and scalar opacity (RGBA, opacity per ScalarOpacityUnitDistance as
 * the user set it, no sample-distance correction: the shader corrects per
 * sample in optical depth), one row per class: per component when
 * IndependentComponents is on, else one row (2 components: colour over the
 * first component's range, opacity over the second's; 4 components: opacity
 * over the fourth's, the colour given directly). The gradient opacity table
 * has the same rows, each over its function's own range; a 2D transfer
 * function (TF_2D) becomes its own RGBA texture. For one component and a 1D
 * function without gradient opacity there is also a pre-integrated table
 * (GetPreintegratedTexture). They are rebuilt only when
 * the property (its transfer functions included) or the volume's scalar
 * ranges changed.
 */

#ifndef vtkDOTransferFunctionTables_h
#define vtkDOTransferFunctionTables_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDOVolumeTexture;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOTransferFunctionTables : public vtkObject
{
public:
  static vtkDOTransferFunctionTables* New();
  vtkTypeMacro(vtkDOTransferFunctionTables, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Entries of each colour/opacity row. Range [2, 65536]; default 4096.
  vtkSetClampMacro(TableSize, int, 2, 65536);
  vtkGetMacro(TableSize, int);

  /**
   * Rebuild the tables if `property`, or the components and ranges of the
   * uploaded `volume`, changed since the last build. Returns false, with an
   * error, if the property does not fit the volume or a texture could not be
   * created.
   */
  bool Update(
    vtkOpenGLRenderWindow* context, vtkVolumeProperty* property, const vtkDOVolumeTexture* volume);

  vtkTextureObject* GetColorOpacityTexture() { return this->ColorOpacity; }
  vtkTextureObject* GetGradientOpacityTexture() { return this->GradientOpacity; }
  vtkTextureObject* GetTransfer2DTexture() { return this->Transfer2D; }

  /**
   * Pre-integrated classification (Engel, Kraus and Ertl 2001) of a slab
   * whose scalar runs linearly from a (front) to b (back), both normalised:
   * entry (a, b) holds the mean extinction over [a, b] (in the units of
   * opticalDepth(opacity), before the extinction scale) in alpha and the
   * mean of extinction times colour in RGB, so the slab's opacity is
   * 1 - exp(-mean extinction * length) whatever its length. Built only when
   * SupportsPreintegration(); null handle otherwise.
   */
  vtkTextureObject* GetPreintegratedTexture() { return this->Preintegrated; }

  /// One class, one component, a 1D function and no gradient opacity.
  bool SupportsPreintegration() const;

  /// Texture coordinate of a normalised scalar along either axis of the
  /// pre-integrated table: s * scale + shift.
  void GetNormalizedScalarToPreintegrated(float& scale, float& shift) const;

  /**
   * Texture coordinate in a colour/opacity row of a scalar normalised over
   * its component's range (0 at its start, 1 at its end, as
   * vtkDOVolumeTexture stores them) is s * scale + shift, centred on the
   * table's texels.
   */
  void GetNormalizedScalarToTexture(float& scale, float& shift) const;

  /**
   * The same for a gradient magnitude of class c, in normalised scalar units
   * per world unit, in its gradient opacity row (whose range is in data units).
   */
  void GetGradientToTexture(int c, float& scale, float& shift) const;

  /**
   * 2D transfer function: x = s * m[0] + m[1] for a normalised scalar s, and
   * y = g * m[2] + m[3] for a gradient magnitude g in normalised scalar units
   * per voxel. The function's image spans the scalar range along x and
   * gradient magnitudes 0 to 1 (the whole range over one voxel) along y.
   */
  void GetTransfer2DMapping(float m[4]) const;

  /// One class's scalar opacity over [0, 1] of component `Component`'s range.
  struct OpacityChannel
  {
    int Component = 0;
    std::vector<float> Values;
  };

  /**
   * What decides where the volume can be seen (for empty-space skipping and
   * the extinction volume): per class, the largest opacity at each scalar
   * (over all gradient magnitudes for a 2D function).
   */
  const std::vector<OpacityChannel>& GetOpacityChannels() const { return this->Channels; }

  /// Time of the last rebuild.
  vtkMTimeType GetBuildTime() const { return this->BuildTime.GetMTime(); }

  /// Rows of the tables: components classified apart, or 1.
  vtkGetMacro(NumberOfClasses, int);

  /// Whether the property asks for gradient opacity (1D mode, not disabled).
  vtkGetMacro(UsesGradientOpacity, bool);

  /// Whether the property's transfer function is 2D (TF_2D).
  vtkGetMacro(UsesTransferFunction2D, bool);

  /// Per class, ComponentWeight / ScalarOpacityUnitDistance at the last build.
  const std::array<float, 4>& GetExtinctionScales() const { return this->ExtinctionScales; }

  /// Per class, ComponentWeight at the last build (1 for dependent input).
  const std::array<float, 4>& GetClassWeights() const { return this->ClassWeights; }

  /// Number of rebuilds so far (for tests of the caching).
  vtkGetMacro(BuildCount, int);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOTransferFunctionTables() = default;
  ~vtkDOTransferFunctionTables() override;

private:
  vtkDOTransferFunctionTables(const vtkDOTransferFunctionTables&) = delete;
  void operator=(const vtkDOTransferFunctionTables&) = delete;

  bool BuildColorOpacity(vtkOpenGLRenderWindow* context, vtkVolumeProperty* property,
    const vtkDOVolumeTexture* volume, bool independent, int components, std::vector<float>& table);
  bool BuildGradientOpacity(vtkOpenGLRenderWindow* context, vtkVolumeProperty* property);
  bool BuildTransfer2D(vtkOpenGLRenderWindow* context, vtkVolumeProperty* property);
  bool BuildPreintegrated(vtkOpenGLRenderWindow* context, const std::vector<float>& table);

  static constexpr int GradientTableSize = 1024;

  vtkNew<vtkTextureObject> ColorOpacity;
  vtkNew<vtkTextureObject> GradientOpacity;
  vtkNew<vtkTextureObject> Transfer2D;
  vtkNew<vtkTextureObject> Preintegrated;
  vtkTimeStamp BuildTime;
  std::vector<OpacityChannel> Channels;
  vtkVolumeProperty* BuiltFor = nullptr; // identity only, never dereferenced
  int TableSize = 4096;
  int BuiltTableSize = 0;
  std::array<std::array<double, 2>, 4> Ranges{};         // range of each class's opacity component
  std::array<std::array<double, 2>, 4> GradientRanges{}; // gradient TF range of each class
  std::array<double, 8> BuiltRanges{};
  int BuiltComponents = 0;
  bool BuiltIndependent = false;
  std::array<float, 4> ExtinctionScales = { { 1.0f, 1.0f, 1.0f, 1.0f } };
  std::array<float, 4> ClassWeights = { { 1.0f, 1.0f, 1.0f, 1.0f } };
  std::array<int, 2> Transfer2DSize = { { 1, 1 } };
  int NumberOfClasses = 1;
  bool UsesGradientOpacity = false;
  bool UsesTransferFunction2D = false;
  int BuildCount = 0;
};

#endif
