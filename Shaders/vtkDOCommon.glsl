// Shared by the occlusion and eye passes: the volumes (vtkDOVolume.glsl, once
// per volume) and their classification, the empty-space grid, what hides part
// of them (box, clipping planes, cropping). Options arrive as #defines:
// DOVR_VOLUMES, DOVR_MULTI, DOVR_ALIGNED_VOLUMES (all volumes on the first's
// grid and placement: no mapping, shared block geometry), DOVR_GRADIENT,
// DOVR_CLIP_PLANES, DOVR_CROPPING, DOVR_BRICKS, DOVR_EMPTY_SPACE_SKIPPING, and
// the per-volume ones of vtkDOVolume.glsl. Lines "//DOVR::Repeat<V> ..." are
// repeated once per volume (vtkDOShaderSource). Positions are in the frame's
// texture coordinates: those of volume 0, which the others map from.

uniform vec3 boxMin;           // the frame: texture coordinates of the first and last voxels
uniform vec3 boxMax;           // (of the volumes' common box, with several)
uniform float sliceSpacing;    // distance between slices, along the view axis
uniform bool perspective;      // else parallel projection: rays along -z

#ifdef DOVR_CLIP_PLANES
uniform vec4 clipPlanes[DOVR_CLIP_PLANES]; // texture space, kept where >= 0
#endif

#ifdef DOVR_CROPPING
uniform float croppingPlanes[6]; // texture space xmin, xmax, ymin, ymax, zmin, zmax
uniform int croppingFlags;       // bit r set: region r (of 27) is visible
#endif

// 1 - exp(-x) for x >= 0 (-expm1(-x)), with a series where it would cancel.
float oneMinusExp(float x)
{
  return x < 1.0e-3 ? x * (1.0 - x * (0.5 - x / 6.0)) : 1.0 - exp(-x);
}

// Optical depth of opacity a per unit distance, -log(1 - a) (-log1p(-a)).
float opticalDepth(float a)
{
  a = clamp(a, 0.0, 0.999999);
  return a < 1.0e-3 ? a * (1.0 + a * (0.5 + a / 3.0)) : -log(1.0 - a);
}

// A gradient, or zero where it is undefined (beside a NaN voxel).
vec3 finiteGradient(vec3 g)
{
  return any(isnan(g)) || any(isinf(g)) ? vec3(0.0) : g;
}

//DOVR::Volumes

// Whether some volume's block holding p has anything visible.
bool isOccupied(vec3 p)
{
#ifdef DOVR_EMPTY_SPACE_SKIPPING
  bool occupied = false;
  //DOVR::Repeat<V> occupied = occupied || isOccupied@V@(p);
  return occupied;
#else
  return true;
#endif
}

// Steps of `texStep` after which the ray leaves the block holding p (>= 0),
// in the first volume's blocks. Several volumes skip empty space only on the
// first one's grid (the mapper leaves DOVR_EMPTY_SPACE_SKIPPING off otherwise).
int stepsInBlock(vec3 p, vec3 texStep)
{
  vec3 q = p * blockScale0;
  vec3 d = texStep * blockScale0;
  float t = 1.0e30;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] > 0.0)
    {
      t = min(t, (floor(q[a]) + 1.0 - q[a]) / d[a]);
    }
    else if (d[a] < 0.0)
    {
      t = min(t, (floor(q[a]) - q[a]) / d[a]);
    }
  }
  return max(0, int(ceil(t)) - 1);
}


bool insideCropping(vec3 p)
{
#ifdef DOVR_CROPPING
  int region = 0;
  int stride = 1;
  for (int a = 0; a < 3; ++a)
  {
    int band = p[a] < croppingPlanes[2 * a] ? 0 : (p[a] > croppingPlanes[2 * a + 1] ? 2 : 1);
    region += band * stride;
    stride *= 3;
  }
  return ((croppingFlags >> region) & 1) != 0;
#else
  return true;
#endif
}

bool isVisibleSample(vec3 p)
{
  if (any(lessThan(p, boxMin)) || any(greaterThan(p, boxMax)))
  {
    return false;
  }
#ifdef DOVR_CLIP_PLANES
  for (int i = 0; i < DOVR_CLIP_PLANES; ++i)
  {
    if (dot(clipPlanes[i].xyz, p) + clipPlanes[i].w < 0.0)
    {
      return false;
    }
  }
#endif
  return insideCropping(p);
}

#ifdef DOVR_PREFILTERED_EXTINCTION
// The volumes' prefiltered extinctions, added.
float prefilteredExtinction(vec3 p)
{
  float e = 0.0;
  //DOVR::Repeat<V> e += prefilteredExtinction@V@(p);
  return e;
}
#endif

// Colour and extinction (optical depth per world unit) at frame position p,
// of all volumes together: extinctions add, and colour and shading gradient
// are their extinction-weighted means. g gets the gradient (frame volume's
// index units; zero when none is computed).
vec4 classify(vec3 p, out vec3 g)
{
#if DOVR_VOLUMES == 1
  return classify0(p, g);
#else
  vec4 total = vec4(0.0);
  g = vec3(0.0);
  vec3 gv;
  vec4 v;
  //DOVR::Repeat<V> v = classify@V@(p, gv); total += vec4(v.rgb * v.a, v.a); g += v.a * gv;
  if (total.a <= 0.0)
  {
    g = vec3(0.0);
    return vec4(0.0);
  }
  g /= total.a;
  return vec4(total.rgb / total.a, total.a);
#endif
}

#ifdef DOVR_ISO_VALUES
// Isosurfaces (one volume): the ray's crossings of isoValues.
uniform float isoValues[DOVR_ISO_VALUES]; // normalised, ascending
uniform int isoComponent;                  // the component the values are of

// The scalar the isosurfaces are of at p (NaN where the voxels are).
float isoScalar(vec3 p)
{
  return sampleVolume0(p)[isoComponent];
}

// Optical depth of the isosurfaces crossed between scalars a and b: each
// surface lets 1 - opacity through, whatever the angle it is crossed at.
float isoDepth(float a, float b)
{
  float depth = 0.0;
  if (isnan(a) || isnan(b))
  {
    return 0.0;
  }
  for (int i = 0; i < DOVR_ISO_VALUES; ++i)
  {
    float v = isoValues[i];
    if (v >= min(a, b) && v < max(a, b))
    {
      depth += opticalDepth(transferFunction0(vec4(v), isoComponent).a);
    }
  }
  return depth;
}
#endif
