/**
 * @file vtkDOLimits.h
 * @brief The mapper's limits and named constants, in one place.
 *
 * The C++ side checks a frame against these, and the GLSL that depends on
 * them (samplers per brick, line-state targets, draw buffers, per-volume
 * calls) is generated from them by vtkDOShaderSource; nothing else spells
 * these numbers out.
 */

#ifndef vtkDOLimits_h
#define vtkDOLimits_h

namespace vtkDOLimits
{
/// Most volumes (input ports) one vtkDirectionalOcclusionMultiVolume samples.
constexpr int MaximumNumberOfVolumes = 4;

/// Most 3D-texture bricks one volume is split into (only volume 0 may be).
constexpr int MaximumNumberOfBricks = 8;

/// Most straight-line occlusion directions, four to an RGBA state target.
constexpr int MaximumNumberOfLineDirections = 16;
constexpr int LineDirectionsPerTarget = 4;
constexpr int MaximumNumberOfLineTargets = MaximumNumberOfLineDirections / LineDirectionsPerTarget;

/// Colour attachments one occlusion update writes: its state targets, then
/// one visibility-stack layer per slice. GL 3.2 guarantees 8.
constexpr int MaximumNumberOfDrawBuffers = 8;

/// vtkVolumeMapper's blend modes, as the shader sources select them (the
/// mapper checks they match vtkVolumeMapper's enumeration).
constexpr int CompositeBlend = 0;
constexpr int MaximumIntensityBlend = 1;
constexpr int MinimumIntensityBlend = 2;
constexpr int AverageIntensityBlend = 3;
constexpr int AdditiveBlend = 4;
constexpr int IsoSurfaceBlend = 5;
constexpr int SliceBlend = 6;

/// Most isosurface values one render takes (vtkVolumeProperty's
/// IsoSurfaceValues).
constexpr int MaximumNumberOfIsoValues = 16;

/// Most lights the shading loop takes from the renderer.
constexpr int MaximumNumberOfLights = 6;

/// Most lights that cast occlusion through a visibility volume of their own
/// in one frame (ShadowingLights; headlights use the eye cone's and count not).
constexpr int MaximumNumberOfShadowingLights = 4;

/// A light's visibility volume: at most this many texels along an axis and
/// in all (R16F: 64 MiB), coarser than LightVolumeSampleDistance asks if need be.
constexpr int MaximumLightVolumeDimension = 512;
constexpr double MaximumLightVolumeTexels = 32.0 * 1024.0 * 1024.0;

/// A light's cone direction whose texel-space step along the sweep axis is
/// below this fraction of its length is steered to it: the line state then
/// still moves one layer per update (only cones wider than the angle between
/// the light and the volume's diagonal planes reach it; docs/lights.md).
constexpr double LightSweepMinimumAxisFraction = 0.2;

/// Entries along each axis of the pre-integrated transfer function table
/// (front and back scalar; 256^2 RGBA float, 1 MiB).
constexpr int PreintegrationTableSize = 256;

/// Automatic OcclusionImageSampleDistance: an occlusion texel about this
/// many smallest voxel spacings wide at the volume's centre (measured in
/// docs/accuracy.md: finer costs without changing the CT or MRI heads'
/// error, coarser loses their thin layers).
constexpr double AutomaticOcclusionTexelVoxels = 2.5;

/// Most slabs the eye pass's near field covers (NearFieldSlices).
constexpr int MaximumNearFieldSlices = 32;

/// Most clipping planes one render takes.
constexpr int MaximumNumberOfClippingPlanes = 16;

/// Opacity at which a ray stops when early ray termination is on.
constexpr double TerminationOpacity = 0.998;

/// Termination threshold no opacity reaches (termination off).
constexpr double NeverTerminate = 2.0;

/// Largest visibility stack (R32F layers of one eye pass), in bytes.
constexpr double VisibilityStackBudgetBytes = 64.0 * 1024.0 * 1024.0;

/// Gradients shorter than this (normalised scalar units per voxel) are not
/// shaded: 1e-4 of the scalar range per voxel.
constexpr float ShadingGradientThreshold = 1.0e-4f;

/// Interleaved gradient noise (Jimenez, "Next Generation Post Processing in
/// Call of Duty: Advanced Warfare", SIGGRAPH 2014): the jitter's per-pixel
/// offset is fract(Scale * fract(dot(pixel, (X, Y)))).
constexpr double JitterNoiseScale = 52.9829189;
constexpr double JitterNoiseX = 0.06711056;
constexpr double JitterNoiseY = 0.00583715;

/// Rays jump over empty blocks only when more than this fraction of the
/// blocks is empty: with (nearly) none, the per-sample block test only costs.
constexpr double EmptySpaceSkippingMinimumFraction = 0.05;

/// Pass programs kept compiled at once (least recently used dropped first).
constexpr int ProgramCacheSize = 32;
}

#endif
// VTK-HeaderTest-Exclude: vtkDOLimits.h
