/**
 * @file dovrReferenceRenderer.h
 * @brief CPU reference solution of the directional-occlusion model, double
 * precision, independent of the OpenGL path.
 *
 * Solves docs/model.md equations (1)-(4) with the conventions of its section 3
 * and docs/shading.md: along each pixel's view ray (through the pixel centre),
 *   C = integral T(t) sigma(t) E(t) dt,  A = 1 - T(end),
 *   E = V * c (Shade off) or V * (ka c + sum_l f_l (I_l kd max(n.l,0) c + S_l ks max(r.v,0)^p))
 *       (docs/shading.md; with lights that cast occlusion, docs/lights.md),
 *   sigma = -ln(1 - a) / d0,  a = scalar opacity TF (times gradient opacity TF),
 *   V(x) = mean over the cone of half-angle ConeAngle around the direction
 *          toward the viewer of exp(-integral sigma) along the straight line
 *          from x to the volume box,
 * with material outside the box, clipped by the mapper's clipping planes or
 * cropped away contributing nothing (neither emission nor occlusion).
 * Quadrature: midpoint steps of at most ViewStep along the view ray and
 * ShadowStep along each cone ray, cut at the faces of the voxel cells (where
 * the interpolated field has kinks; see dovrReferenceRenderer.cxx), and
 * Directions stratified directions of equal solid angle on the cone (a
 * spiral on the spherical cap, the set of the mapper's straight-line mode).
 * Rows are split over threads, which report them (ReferenceSettings::OnRowsDone).
 */

#ifndef dovrReferenceRenderer_h
#define dovrReferenceRenderer_h

#include "dovrImageMetrics.h"

#include <functional>
#include <string>

class vtkRenderer;
class vtkVolume;

namespace dovr
{
struct ReferenceSettings
{
  double ConeAngle = 30.0; // degrees, as the mapper's ConeAngle
  bool Occlusion = true;   // false: V = 1 (plain emission-absorption)
  double ViewStep = 0.25;  // world units
  double ShadowStep = 0.5; // world units
  int Directions = 64;     // cone directions (the eye's and each light's)
  /**
   * How many of the renderer's switched-on lights (in its order, the
   * automatic headlight included) cast occlusion over a cone of half-angle
   * LightConeAngle around the direction toward each (docs/lights.md); -1:
   * all; 0: none, only the eye cone, as the mapper by default.
   */
  int ShadowingLights = 0;
  double LightConeAngle = 30.0; // degrees
  int Threads = 0;              // 0: std::thread::hardware_concurrency()
  /**
   * Progress, when set: called after each finished row with the rows done
   * so far and the image height, from the worker threads at once (the count
   * is atomic; the callback must be thread-safe, as dovr::Progress::Set is).
   * Not part of the cache key; a cached image calls it not at all.
   */
  std::function<void(int rowsDone, int rows)> OnRowsDone;
};

/**
 * Renders `volume` (its vtkVolumeMapper's vtkImageData input, point scalars
 * of one component, its vtkVolumeProperty, matrix, clipping planes and
 * cropping) as seen by `renderer`'s active camera and lights in an image of
 * width x height pixels (the camera's aspect ratio is width / height).
 * Returns premultiplied RGBA, like the mapper's float image; empty with a
 * message in `error` on bad input.
 */
ImageRGBA RenderReference(vtkRenderer* renderer, vtkVolume* volume, int width, int height,
  const ReferenceSettings& settings, std::string* error = nullptr);

/// Hex digest of everything RenderReference reads (data, TFs, camera, lights, settings, size).
std::string ReferenceKey(vtkRenderer* renderer, vtkVolume* volume, int width, int height,
  const ReferenceSettings& settings);

/**
 * RenderReference through a cache: `cacheDir`/<key>.exr is read if it
 * exists, else rendered and written (with a PNG beside it). An empty
 * cacheDir means $DOVR_REFERENCE_CACHE, else ~/.cache/dovr/reference.
 */
ImageRGBA RenderReferenceCached(vtkRenderer* renderer, vtkVolume* volume, int width, int height,
  const ReferenceSettings& settings, const std::string& cacheDir = "",
  std::string* error = nullptr);
}

#endif
