// Shared by the occlusion and eye passes: the volume, its transfer functions,
// the empty-space grid, what hides part of it (box, clipping planes, cropping),
// and the opacity of one slab. Options arrive as #defines: DOVR_GRADIENT, DOVR_GRADIENT_OPACITY,
// DOVR_CLIP_PLANES, DOVR_CROPPING, DOVR_PERSPECTIVE, DOVR_BRICKS, DOVR_EMPTY_SPACE_SKIPPING.
// Scalars are stored normalised to [0, 1] over their finite range.

uniform sampler3D volumeTexture; // the volume, or its first brick
uniform sampler2D colorOpacityTable;
uniform vec2 scalarToTable;    // table coordinate = s * x + y
uniform float extinctionScale; // 1 / ScalarOpacityUnitDistance
uniform vec3 boxMin;           // texture coordinates of the first and last voxels
uniform vec3 boxMax;
uniform float sliceSpacing;    // distance between slices, along the view axis

#ifdef DOVR_CLIP_PLANES
uniform vec4 clipPlanes[DOVR_CLIP_PLANES]; // texture space, kept where >= 0
#endif

#ifdef DOVR_CROPPING
uniform float croppingPlanes[6]; // texture space xmin, xmax, ymin, ymax, zmin, zmax
uniform int croppingFlags;       // bit r set: region r (of 27) is visible
#endif

#ifdef DOVR_GRADIENT
uniform vec3 texelSize;
#endif

uniform sampler3D occupancyTexture; // one texel per block: anything visible there?
uniform vec3 blockScale;            // texture coordinate -> block coordinate
uniform vec3 inverseBlocks;         // block coordinate -> occupancy texture coordinate

bool isOccupied(vec3 p)
{
#ifdef DOVR_EMPTY_SPACE_SKIPPING
  return texture(occupancyTexture, p * blockScale * inverseBlocks).r > 0.0;
#else
  return true;
#endif
}

// Steps of `texStep` after which the ray leaves the block holding p (>= 0).
int stepsInBlock(vec3 p, vec3 texStep)
{
  vec3 q = p * blockScale;
  vec3 d = texStep * blockScale;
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

#ifdef DOVR_GRADIENT_OPACITY
uniform mat3 gradientToWorld;
uniform sampler2D gradientOpacityTable;
uniform vec2 gradientToTable;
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

// Opacity a per unit distance -> opacity over `distance` units.
float slabOpacity(float a, float distance)
{
  return oneMinusExp(opticalDepth(a) * distance * extinctionScale);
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

#ifdef DOVR_BRICKS
// A grid of bricks that share their boundary voxels: the brick holding the
// sample's interpolation cell is chosen per sample.
#if DOVR_BRICKS > 1
uniform sampler3D volumeBrick1;
#endif
#if DOVR_BRICKS > 2
uniform sampler3D volumeBrick2;
#endif
#if DOVR_BRICKS > 3
uniform sampler3D volumeBrick3;
#endif
#if DOVR_BRICKS > 4
uniform sampler3D volumeBrick4;
#endif
#if DOVR_BRICKS > 5
uniform sampler3D volumeBrick5;
#endif
#if DOVR_BRICKS > 6
uniform sampler3D volumeBrick6;
#endif
#if DOVR_BRICKS > 7
uniform sampler3D volumeBrick7;
#endif
uniform vec3 volumeDimensions;
uniform vec3 brickStep;                // voxel intervals per brick along each axis
uniform vec3 brickCounts;            // bricks along each axis
uniform vec3 brickScale[DOVR_BRICKS]; // volume texture coordinate -> brick's
uniform vec3 brickShift[DOVR_BRICKS];

float sampleVolume(vec3 p)
{
  vec3 b = clamp(floor((p * volumeDimensions - 0.5) / brickStep), vec3(0.0), brickCounts - 1.0);
  int i = int(b.x + brickCounts.x * (b.y + brickCounts.y * b.z) + 0.5);
  vec3 q = p * brickScale[i] + brickShift[i];
  // Samplers cannot be indexed by a varying value in GLSL 1.50.
#if DOVR_BRICKS > 1
  if (i == 1)
  {
    return textureLod(volumeBrick1, q, 0.0).r;
  }
#endif
#if DOVR_BRICKS > 2
  if (i == 2)
  {
    return textureLod(volumeBrick2, q, 0.0).r;
  }
#endif
#if DOVR_BRICKS > 3
  if (i == 3)
  {
    return textureLod(volumeBrick3, q, 0.0).r;
  }
#endif
#if DOVR_BRICKS > 4
  if (i == 4)
  {
    return textureLod(volumeBrick4, q, 0.0).r;
  }
#endif
#if DOVR_BRICKS > 5
  if (i == 5)
  {
    return textureLod(volumeBrick5, q, 0.0).r;
  }
#endif
#if DOVR_BRICKS > 6
  if (i == 6)
  {
    return textureLod(volumeBrick6, q, 0.0).r;
  }
#endif
#if DOVR_BRICKS > 7
  if (i == 7)
  {
    return textureLod(volumeBrick7, q, 0.0).r;
  }
#endif
  return textureLod(volumeTexture, q, 0.0).r;
}
#else
float sampleVolume(vec3 p)
{
  return texture(volumeTexture, p).r;
}
#endif

#ifdef DOVR_GRADIENT
// Central differences, in normalised scalar units per voxel along each index axis.
vec3 indexGradient(vec3 p)
{
  return 0.5 * vec3(
    sampleVolume(p + vec3(texelSize.x, 0.0, 0.0)) - sampleVolume(p - vec3(texelSize.x, 0.0, 0.0)),
    sampleVolume(p + vec3(0.0, texelSize.y, 0.0)) - sampleVolume(p - vec3(0.0, texelSize.y, 0.0)),
    sampleVolume(p + vec3(0.0, 0.0, texelSize.z)) - sampleVolume(p - vec3(0.0, 0.0, texelSize.z)));
}
#endif

// Colour and opacity (per unit distance) of the sample at p; g gets the index
// gradient when one is computed.
vec4 classify(vec3 p, out vec3 g)
{
  float s = sampleVolume(p);
  g = vec3(0.0);
  if (isnan(s))
  {
    return vec4(0.0); // NaN voxels (and what interpolates them) are empty
  }
  vec4 tf = texture(colorOpacityTable, vec2(s * scalarToTable.x + scalarToTable.y, 0.5));
#ifdef DOVR_GRADIENT
  if (tf.a > 0.0)
  {
    g = indexGradient(p);
    if (any(isnan(g)) || any(isinf(g)))
    {
      g = vec3(0.0); // beside a NaN voxel: no direction to light by
    }
  }
#endif
#ifdef DOVR_GRADIENT_OPACITY
  float magnitude = length(gradientToWorld * g);
  tf.a *= texture(gradientOpacityTable, vec2(magnitude * gradientToTable.x + gradientToTable.y, 0.5)).r;
#endif
  return tf;
}
