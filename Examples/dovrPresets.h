/**
 * Transfer-function presets and the transfer-function file format of
 * dovr-render.
 *
 * A transfer-function file (--tf FILE) is plain text, one entry per line:
 *
 *   color <scalar> <r> <g> <b>    colour point; r, g, b in [0, 1]
 *   opacity <scalar> <a>          scalar opacity point; a in [0, 1]
 *   gradient <magnitude> <a>      gradient opacity point; magnitude >= 0,
 *                                 a in [0, 1]
 *   unit-distance <d>             ScalarOpacityUnitDistance, d > 0 (world
 *                                 units; default: the smallest voxel spacing)
 *   shade on|off                  Phong shading of the volume
 *   ambient <v>                   Phong coefficients, v in [0, 1]
 *   diffuse <v>
 *   specular <v>
 *   specular-power <v>            v in [0, 128]
 *
 * Keywords are lower case, fields are separated by blanks, and '#' starts a
 * comment that runs to the end of the line; blank lines are ignored. Scalars
 * are in the units of the data (Hounsfield units for CT). Points are
 * interpolated linearly; a repeated scalar replaces the earlier point.
 *
 * The file is layered over the preset (--preset, or the default one): each
 * kind of entry present in the file (all colour points, all opacity points,
 * all gradient points, or one setting) replaces that part of the preset, and
 * whatever the file leaves out keeps the preset's value. A line that cannot
 * be parsed is reported as "FILE:LINE: message". docs/tf-format.md has the
 * same description with an example.
 */

#ifndef dovrPresets_h
#define dovrPresets_h

#include <array>
#include <istream>
#include <optional>
#include <string>
#include <vector>

class vtkVolumeProperty;

namespace dovr
{

/** Everything dovr-render puts into a vtkVolumeProperty. */
struct TransferFunction
{
  std::vector<std::array<double, 4>> Color;    // scalar, r, g, b
  std::vector<std::array<double, 2>> Opacity;  // scalar, a
  std::vector<std::array<double, 2>> Gradient; // gradient magnitude, a
  std::optional<double> UnitDistance;          // unset: smallest spacing
  std::optional<bool> Shade;
  std::optional<double> Ambient;
  std::optional<double> Diffuse;
  std::optional<double> Specular;
  std::optional<double> SpecularPower;
};

/** Names accepted by --preset. */
const std::vector<std::string>& PresetNames();

/** Preset chosen when --preset is absent: ct-skin for CT-like data. */
std::string DefaultPresetName(const double scalarRange[2]);

/**
 * Builds preset `name` (one of PresetNames()). CT presets are in Hounsfield
 * units; the mri preset is placed relative to scalarRange.
 */
TransferFunction MakePreset(const std::string& name, const double scalarRange[2]);

/**
 * Parses a transfer-function file (format above). Returns false and sets
 * `error` to one line ("FILE:LINE: message", or "FILE: message").
 */
bool ReadTransferFunctionFile(const std::string& path, TransferFunction& tf, std::string& error);

/**
 * Parses transfer-function text from `in`, as ReadTransferFunctionFile does
 * once it has opened `path` (which only names the text in messages).
 */
bool ParseTransferFunction(
  std::istream& in, const std::string& path, TransferFunction& tf, std::string& error);

/** Each part set in `overrides` replaces the one in `base`. */
void LayerTransferFunction(TransferFunction& base, const TransferFunction& overrides);

/**
 * Fills `property`: colour, scalar and gradient opacity, unit distance
 * (`defaultUnitDistance` when unset), linear interpolation, shading.
 */
void ApplyTransferFunction(
  const TransferFunction& tf, double defaultUnitDistance, vtkVolumeProperty* property);

} // namespace dovr

#endif
