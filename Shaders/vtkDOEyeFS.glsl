//VTK::System::Dec
//DOVR::Defines
//VTK::Output::Dec

// Eye pass over a group of consecutive slices (docs/model.md section 2.2,
// docs/shading.md). For each pixel, front to back over the group's slices:
//   C' = C + (1 - A) * alpha * colour * V,   A' = A + (1 - A) * alpha
// with V the visibility the occlusion passes stored for that slice. The
// samples are where the pixel's ray crosses the slice planes, so they step by
// a constant vector; box, clipping planes and opaque geometry bound the steps.
// Extra options: DOVR_OCCLUSION (else V = 1), DOVR_SHADE, DOVR_OPEN_RAY_TEST
// (the program that only asks whether a ray is still open). With jitterScale
// 1, each pixel samples its slabs at a fixed offset of its own, which turns
// the wood-grain rings of thin layers into fine noise.
// The other blend modes of vtkVolumeMapper (one volume, no occlusion; the
// sweep is then one eye pass over every slice): DOVR_BLEND_MAXIMUM,
// DOVR_BLEND_MINIMUM, DOVR_BLEND_AVERAGE, DOVR_BLEND_ADDITIVE (intensity
// projections, as vtkOpenGLGPUVolumeRayCastMapper defines them) and
// DOVR_ISO_VALUES n (isosurfaces: the ray's crossings of n scalar values,
// with occlusion if asked) and DOVR_BLEND_SLICE (the volume on a plane).

in vec3 texturePosition; // at the group's first slice
in vec3 eyePosition;

//DOVR::Common

uniform sampler2D previousEye;
uniform sampler2D sceneDepth;
uniform vec4 depthCoefficients; // projection P22, P23, P32, P33
uniform mat3 eyeToTexture;      // linear part
uniform float firstSliceDepth;  // eye distance of the group's first slice
uniform float nearDepth;        // eye distance of the camera's near plane
uniform int sliceCount;         // slices in this group
uniform float terminationOpacity;
uniform float jitterScale;      // 1: jittered slab offsets, 0: none

#ifdef DOVR_FIRST_HIT
// RenderToImage's depth image: the window depth of the ray's first sample
// with opacity, carried from group to group (2: none yet).
uniform sampler2D previousHit;
bool hitFound = false;
float hitSlice = 0.0; // in slices from the group's first
#endif

#ifdef DOVR_OCCLUSION
uniform sampler3D visibilityStack;
uniform vec2 stackScale; // fragment coordinate -> stack texture coordinate
uniform float stackDepth;
uniform float coneSecant; // the mean secant over the cone (docs/model.md (12))
#endif

#ifdef DOVR_NEAR_FIELD
// Near field (docs/model.md section 2.5): for the slices of one occlusion
// update the stack holds the transmittance of what lies in front of the
// update's first slab minus nearFieldLag slabs; the pixel's own ray supplies
// the slabs from there to the sample at full resolution, the directions of
// the cone differing only by their secants over so short a path (their mean
// is taken). The ray keeps the transmittance of its current update and of
// the previous four; nearBlocks picks the nearFieldLag / occlusionStride of
// them in the near field.
uniform float slicesBefore; // slabs before the group the near field reads
uniform int occlusionStride;
uniform vec4 nearBlocks;    // 1 for each previous update in the near field
uniform vec4 nearBlocksEnd; // the same, one update fewer (from the update's end)

// The products of the previous updates' transmittances in the near field,
// from the update's start (x) and from its end (y).
vec2 nearFieldProducts(vec4 lits)
{
  vec4 s = mix(vec4(1.0), lits, nearBlocks);
  vec4 e = mix(vec4(1.0), lits, nearBlocksEnd);
  return vec2(s.x * s.y * s.z * s.w, e.x * e.y * e.z * e.w);
}
#endif

#if defined(DOVR_OCCLUSION) || defined(DOVR_VIEW_OCCLUSION)
// The light a slab of optical depth x (along the ray) sends to the eye, per
// unit colour and per unit visibility in front of it: within the slab the
// material in front of each point occludes it too (docs/model.md (8a)),
//   integral_0^1 x exp(-x u) exp(-x u s) du = (1 - exp(-x) exp(-x s)) / (1 + s)
// with s the cone's mean secant (1 toward the eye), from the slab's own
// transmittance along the ray and along the light, which the caller has.
float slabEmission(float x, float transmitted, float lit, float s)
{
  float y = x * (1.0 + s);
  return (y < 1.0e-3 ? y * (1.0 - y * (0.5 - y / 6.0)) : 1.0 - transmitted * lit) / (1.0 + s);
}
#endif

#ifdef DOVR_CASTING_LIGHTS
// Occlusion toward the lights (docs/lights.md): lightSlot[l] is light l's
// visibility volume, -1 for the lights whose occlusion is the eye cone's
// (those that cast none, and headlights). The terms of the lights with a
// volume are weighted by its V at the sample and gathered in shadowLight,
// which the slab emits by its own alpha; the rest keep V_eye.
uniform int lightSlot[DOVR_MAX_LIGHTS];
vec3 shadowLight = vec3(0.0);
#ifdef DOVR_SHADOWING_LIGHTS
//DOVR::Repeat<S> uniform sampler3D lightVisibility@S@;
//DOVR::Repeat<S> uniform mat4 frameToLight@S@; // frame texture -> volume @S@'s coordinates
float slotVisibility[DOVR_SHADOWING_LIGHTS];
float shadowWeight = 1.0; // the share of the component being shaded

// Each visibility volume's V at frame position p (trilinear).
void sampleLightVisibility(vec3 p)
{
  //DOVR::Repeat<S> slotVisibility[@S@] = texture(lightVisibility@S@, (frameToLight@S@ * vec4(p, 1.0)).xyz).r;
}
#endif
#ifndef DOVR_SHADE
// Shade off: E = c * (eyeLightColor V_eye + sum over the volumes' lights of
// colour * V); eyeLightColor sums the casting lights without a volume.
uniform vec3 eyeLightColor;
uniform vec3 slotColor[DOVR_MAX_LIGHTS];

// The colour the slab emits by its alpha, and the part left to V_eye.
vec3 castLight(vec3 color)
{
#ifdef DOVR_SHADOWING_LIGHTS
  for (int s = 0; s < DOVR_SHADOWING_LIGHTS; ++s)
  {
    shadowLight += slotVisibility[s] * slotColor[s] * color;
  }
#endif
  return eyeLightColor * color;
}
#endif

// A new sample: no casting light's term yet, and each volume's V read at p.
void startSampleLights(vec3 p)
{
  shadowLight = vec3(0.0);
#ifdef DOVR_SHADOWING_LIGHTS
  sampleLightVisibility(p);
#endif
}
#endif

#ifdef DOVR_SHADE
uniform mat3 gradientToEye;
uniform float gradientThreshold;
// Phong coefficients per independent component (all four the same else).
uniform vec4 ambient;
uniform vec4 diffuse;
uniform vec4 specular;
uniform vec4 specularPower;
uniform int numberOfLights;
uniform vec3 lightDirection[DOVR_MAX_LIGHTS]; // eye space, toward the light
uniform vec3 lightColor[DOVR_MAX_LIGHTS];     // diffuse colour * intensity
uniform vec3 lightSpecularColor[DOVR_MAX_LIGHTS];
uniform bool twoSidedLighting; // the renderer's: lit from either side
#ifdef DOVR_POSITIONAL_LIGHTS
uniform vec4 lightPosition[DOVR_MAX_LIGHTS];    // eye space; w 1: positional, 0: directional
uniform vec4 lightSpot[DOVR_MAX_LIGHTS];        // axis from the light; w: cos(cone), -2 none
uniform vec4 lightAttenuation[DOVR_MAX_LIGHTS]; // constant, linear, quadratic; w: exponent
vec3 sampleEye;  // eye-space position of the sample being shaded
vec3 rayEyeStep; // eye-space step from slice to slice along the pixel's ray
#endif

// Phong lighting of colour with gradient g and coefficients k (ambient,
// diffuse, specular, specular power), specular from the reflected light
// direction r, (r.v)^p, as VTK's ray caster. The normal is -g normalised,
// VTK's orientation (toward lower values: out of dense material); with
// twoSidedLighting it is turned toward the viewer, as OpenGL's two-sided
// lighting turns a back face's.
vec3 phong(vec3 color, vec3 g, vec3 toViewer, vec4 k)
{
  vec3 lit = k.x * color;
  if (length(g) > gradientThreshold)
  {
    vec3 n = -normalize(gradientToEye * g);
    if (twoSidedLighting && dot(n, toViewer) < 0.0)
    {
      n = -n;
    }
    for (int l = 0; l < numberOfLights; ++l)
    {
      vec3 toLight = lightDirection[l];
      float attenuation = 1.0;
#ifdef DOVR_POSITIONAL_LIGHTS
      if (lightPosition[l].w > 0.0)
      {
        vec3 d = lightPosition[l].xyz - sampleEye;
        float distance = length(d);
        toLight = distance > 0.0 ? d / distance : lightDirection[l];
        attenuation = 1.0 / max(dot(lightAttenuation[l].xyz, vec3(1.0, distance, distance * distance)), 1.0e-30);
        if (lightSpot[l].w > -1.5)
        {
          float coneDot = dot(-toLight, lightSpot[l].xyz);
          attenuation = coneDot >= lightSpot[l].w ? attenuation * pow(max(coneDot, 0.0), lightAttenuation[l].w) : 0.0;
        }
      }
#endif
      float nDotL = dot(n, toLight);
      if (nDotL > 0.0 && attenuation > 0.0)
      {
        vec3 r = 2.0 * nDotL * n - toLight;
        vec3 term = attenuation * (lightColor[l] * (k.y * nDotL) * color +
          lightSpecularColor[l] * (k.z * pow(max(dot(r, toViewer), 0.0), k.w)));
#ifdef DOVR_SHADOWING_LIGHTS
        int slot = lightSlot[l];
        if (slot >= 0)
        {
          //DOVR::Repeat<S> if (slot == @S@) shadowLight += shadowWeight * slotVisibility[@S@] * term;
          continue;
        }
#endif
        lit += term;
      }
    }
  }
  return lit;
}

// The coefficients of independent component c (all four the same else).
vec4 phongCoefficients(int c)
{
  return vec4(ambient[c], diffuse[c], specular[c], specularPower[c]);
}

// Shading of one colour and gradient; with independent components, the
// components' coefficients mixed by classShares0 (an isosurface's component).
vec3 shade(vec3 color, vec3 g, vec3 toViewer)
{
#if defined(DOVR_INDEPENDENT_0) && DOVR_VOLUMES == 1
  vec4 share = classShares0;
#else
  vec4 share = vec4(1.0, 0.0, 0.0, 0.0);
#endif
  return phong(color, g, toViewer,
    vec4(dot(share, ambient), dot(share, diffuse), dot(share, specular), dot(share, specularPower)));
}

#if defined(DOVR_INDEPENDENT_0) && DOVR_VOLUMES == 1
// The last classified sample, each independent component lit apart (its own
// colour, gradient and coefficients, as VTK's ray caster does) and mixed by
// its share of the sample's colour.
vec3 shadeComponents(vec3 toViewer)
{
  vec3 lit = vec3(0.0);
  for (int c = 0; c < DOVR_COMPONENTS_0; ++c)
  {
    if (classShares0[c] > 0.0)
    {
#ifdef DOVR_SHADOWING_LIGHTS
      shadowWeight = classShares0[c];
#endif
      lit += classShares0[c] * phong(classColors0[c], classGradients0[c], toViewer, phongCoefficients(c));
    }
  }
#ifdef DOVR_SHADOWING_LIGHTS
  shadowWeight = 1.0;
#endif
  return lit;
}
#endif
#endif

// Narrow [lo, hi] to the steps j where f0 + j * df >= 0.
void keepNonNegative(float f0, float df, inout float lo, inout float hi)
{
  if (df > 0.0)
  {
    lo = max(lo, -f0 / df);
  }
  else if (df < 0.0)
  {
    hi = min(hi, -f0 / df);
  }
  else if (f0 < 0.0)
  {
    hi = -1.0;
  }
}

// The part [lo, hi] of the pixel's ray (in slices from the group's first)
// inside the group's slabs (and `before` slabs ahead of them), the box, the
// kept side of every clipping plane and in front of opaque geometry. Sample
// j stands for the slab t in [j + offset - 1/2, j + offset + 1/2].
void rayBounds(ivec2 pixel, vec3 texStep, float offset, float before, out float lo, out float hi)
{
  lo = offset - 0.5 - before;
  hi = float(sliceCount) + offset - 0.5;
  for (int a = 0; a < 3; ++a)
  {
    keepNonNegative(texturePosition[a] - boxMin[a], texStep[a], lo, hi);
    keepNonNegative(boxMax[a] - texturePosition[a], -texStep[a], lo, hi);
  }
#ifdef DOVR_CLIP_PLANES
  for (int i = 0; i < DOVR_CLIP_PLANES; ++i)
  {
    keepNonNegative(dot(clipPlanes[i].xyz, texturePosition) + clipPlanes[i].w,
      dot(clipPlanes[i].xyz, texStep), lo, hi);
  }
#endif
  // Opaque geometry: nothing behind the scene's depth at this pixel.
  float zNdc = 2.0 * texelFetch(sceneDepth, pixel, 0).r - 1.0;
  float sceneDistance = -(depthCoefficients.y - zNdc * depthCoefficients.w) /
    (zNdc * depthCoefficients.z - depthCoefficients.x);
  // The depth is that of the slab's centre ray through the pixel.
  hi = min(hi, (sceneDistance - firstSliceDepth) / sliceSpacing);
  lo = max(lo, (nearDepth - firstSliceDepth) / sliceSpacing);
}

#if defined(DOVR_BLEND_MAXIMUM) || defined(DOVR_BLEND_MINIMUM)
#define DOVR_INTENSITY_BLEND
#endif
#if defined(DOVR_BLEND_AVERAGE) || defined(DOVR_BLEND_ADDITIVE)
#define DOVR_INTENSITY_BLEND
#endif
#if defined(DOVR_INDEPENDENT_0)
#define DOVR_CLASSES DOVR_COMPONENTS_0
#else
#define DOVR_CLASSES 1
#endif

#if defined(DOVR_INTENSITY_BLEND) || defined(DOVR_BLEND_SLICE)
uniform vec4 componentWeights; // independent components (1 for one component)

// The transfer functions' premultiplied colour of sample s, independent
// components summed by weight.
vec4 weightedColor(vec4 s)
{
  vec4 result = vec4(0.0);
  for (int c = 0; c < DOVR_CLASSES; ++c)
  {
    vec4 tf = transferFunction0(s, c);
    result += componentWeights[c] * vec4(tf.rgb * tf.a, tf.a);
  }
  return clamp(result, 0.0, 1.0);
}
#endif

#ifdef DOVR_BLEND_SLICE
uniform vec4 slicePlane; // vtkVolumeProperty's SliceFunction, texture space

// The volume where the pixel's ray meets the slice plane, inside [lo, hi].
vec4 slicePlaneSample(float lo, float hi, vec3 texStep)
{
  float f0 = dot(slicePlane.xyz, texturePosition) + slicePlane.w;
  float df = dot(slicePlane.xyz, texStep);
  float t = df != 0.0 ? -f0 / df : -1.0e30;
  vec3 p = texturePosition + t * texStep;
  if (t < lo || t > hi || !insideCropping(p))
  {
    return vec4(0.0);
  }
  vec4 s = sampleVolume0(p);
  return any(isnan(s)) ? vec4(0.0) : weightedColor(s);
}
#endif

#ifdef DOVR_INTENSITY_BLEND
uniform vec4 averageLow;       // AverageIPScalarRange per component, normalised
uniform vec4 averageHigh;
uniform vec4 additiveScale;    // per component: 1 / ScalarOpacityUnitDistance

// One sample s (normalised, every component) of the slab that covers weight
// (t1 - t0 slices) of the ray, into the projection's running state: the
// extreme sample (maximum and minimum: s, keyed by the opacity component when
// dependent), or per class the sums of opacity * scalar and of the weights
// of the samples counted (average), or of opacity * scalar * length (additive).
void accumulate(vec4 s, float weight, float worldLength, inout vec4 extreme, inout vec4 sum,
  inout vec4 count, inout bool found)
{
#if defined(DOVR_BLEND_MAXIMUM) || defined(DOVR_BLEND_MINIMUM)
#if DOVR_CLASSES > 1 || DOVR_COMPONENTS_0 == 1
  // Each component's own extreme.
#ifdef DOVR_BLEND_MAXIMUM
  extreme = found ? max(extreme, s) : s;
#else
  extreme = found ? min(extreme, s) : s;
#endif
#else
  // The sample whose opacity component is extreme, whole.
  const int k = DOVR_COMPONENTS_0 - 1;
#ifdef DOVR_BLEND_MAXIMUM
  bool beyond = s[k] > extreme[k];
#else
  bool beyond = s[k] < extreme[k];
#endif
  if (!found || beyond)
  {
    extreme = s;
  }
#endif
#else
  for (int c = 0; c < DOVR_CLASSES; ++c)
  {
    float opacity = transferFunction0(s, c).a;
#ifdef DOVR_BLEND_AVERAGE
    if (s[c] >= averageLow[c] && s[c] <= averageHigh[c])
    {
      sum[c] += weight * opacity * s[c];
      count[c] += weight;
    }
#else
    sum[c] += opacity * s[c] * worldLength * additiveScale[c];
#endif
  }
#endif
  found = true;
}

// The projection's premultiplied colour from its state (vtkOpenGLGPUVolume-
// RayCastMapper's definitions): maximum and minimum, the transfer functions'
// colour and opacity at the extreme sample, independent components summed
// by weight; average and additive, the weighted sum clamped to [0, 1] as an
// opaque grey.
vec4 finishProjection(vec4 extreme, vec4 sum, vec4 count, bool found, bool inside)
{
  if (!inside)
  {
    return vec4(0.0);
  }
#if defined(DOVR_BLEND_MAXIMUM) || defined(DOVR_BLEND_MINIMUM)
  if (!found)
  {
    return vec4(0.0); // no sample: nothing drawn
  }
  return weightedColor(extreme);
#else
  float grey = 0.0;
  bool counted = false;
  for (int c = 0; c < DOVR_CLASSES; ++c)
  {
#ifdef DOVR_BLEND_AVERAGE
    if (count[c] > 0.0)
    {
      grey += componentWeights[c] * sum[c] / count[c];
      counted = true;
    }
#else
    grey += componentWeights[c] * sum[c];
    counted = true;
#endif
  }
#if DOVR_CLASSES == 1
  if (!counted)
  {
    return vec4(0.0); // no sample in the average's range: nothing drawn
  }
#endif
  return vec4(vec3(clamp(grey, 0.0, 1.0)), 1.0);
#endif
}

// Slices first..last of the ray, all of them (no early termination: any
// sample may still change the result). Empty-space skipping is on only for
// additive, where a transparent sample adds nothing.
vec4 projectSlices(int first, int last, float lo, float hi, vec3 texStep, float rayLength,
  float offset)
{
  vec4 extreme = vec4(0.0), sum = vec4(0.0), count = vec4(0.0);
  bool found = false;  // a sample was taken
  bool inside = false; // the ray crossed the visible part of the volume
  for (int j = first; j <= last; ++j)
  {
    float t0 = max(lo, float(j) + offset - 0.5);
    float t1 = min(hi, float(j) + offset + 0.5);
    if (t1 <= t0)
    {
      continue;
    }
    vec3 p = texturePosition + 0.5 * (t0 + t1) * texStep;
    inside = true; // average and additive draw an opaque grey, black if need be
    if (!isOccupied(p))
    {
      j += stepsInBlock(p, texStep);
      continue;
    }
    if (!insideCropping(p))
    {
      continue;
    }
    vec4 s = sampleVolume0(p);
    if (!any(isnan(s)))
    {
      accumulate(s, t1 - t0, rayLength * (t1 - t0), extreme, sum, count, found);
    }
  }
  return finishProjection(extreme, sum, count, found, inside);
}
#endif

#ifdef DOVR_ISO_VALUES
// Composites the isosurfaces crossed between the samples a and b, at ta and
// tb along the ray (in slices from the group's first), over `eye`, nearest
// first: each with the transfer functions' colour and opacity at its value,
// shaded at the crossing when Shade is on and, with occlusion, lit by the
// visibility the occlusion passes stored there (the stack, interpolated
// between slices) or, with a cone of 0, by the transmittance toward the eye.
vec4 compositeCrossings(vec4 eye, float a, float b, float ta, float tb, vec3 texStep,
  vec3 toViewer)
{
  if (isnan(a) || isnan(b) || a == b)
  {
    return eye;
  }
  for (int i = 0; i < DOVR_ISO_VALUES; ++i)
  {
    int k = b > a ? i : DOVR_ISO_VALUES - 1 - i; // in the order the ray meets them
    float v = isoValues[k];
    if (v < min(a, b) || v >= max(a, b))
    {
      continue;
    }
    float tc = mix(ta, tb, (v - a) / (b - a));
    vec3 p = texturePosition + tc * texStep;
    if (!insideCropping(p))
    {
      continue;
    }
    vec4 tf = transferFunction0(vec4(v), isoComponent);
    vec3 color = tf.rgb;
#ifdef DOVR_CASTING_LIGHTS
    startSampleLights(p);
#endif
#ifdef DOVR_FIRST_HIT
    hitSlice = hitFound || tf.a <= 0.0 ? hitSlice : tc;
    hitFound = hitFound || tf.a > 0.0;
#endif
#ifdef DOVR_SHADE
#ifdef DOVR_INDEPENDENT_0
    classShares0 = vec4(0.0);
    classShares0[isoComponent] = 1.0; // the surfaces' component's coefficients
#endif
    vec4 gx, gy, gz;
    indexGradients0(p, gx, gy, gz);
#ifdef DOVR_POSITIONAL_LIGHTS
    sampleEye = eyePosition + tc * rayEyeStep;
#endif
    color = shade(
      color, finiteGradient(vec3(gx[isoComponent], gy[isoComponent], gz[isoComponent])), toViewer);
#elif defined(DOVR_CASTING_LIGHTS)
    color = castLight(color);
#endif
#ifdef DOVR_OCCLUSION
    color *= texture(visibilityStack, vec3(gl_FragCoord.xy * stackScale, (tc + 0.5) / stackDepth)).r;
#endif
#ifdef DOVR_VIEW_OCCLUSION
    color *= 1.0 - eye.a;
#endif
#ifdef DOVR_CASTING_LIGHTS
    color += shadowLight;
#endif
    eye += (1.0 - eye.a) * vec4(color * tf.a, tf.a);
  }
  return eye;
}

// The isosurfaces along slices first..last, front to back (first may be
// -1: the previous group's last sample, where the crossing test starts).
// Across an empty block (whose values hold no visible isosurface) the ray
// still compares its last sample before the block with the first inside,
// and restarts from the last inside.
vec4 isoSlices(vec4 eye, int first, int last, float lo, float hi, vec3 texStep, float offset,
  vec3 toViewer)
{
  float previous = 0.0;
  float previousT = 0.0;
  bool started = false;
  for (int j = first; j <= last; ++j)
  {
    float t0 = max(lo, float(j) + offset - 0.5);
    float t1 = min(hi, float(j) + offset + 0.5);
    if (t1 <= t0)
    {
      continue;
    }
    float t = 0.5 * (t0 + t1);
    vec3 p = texturePosition + t * texStep;
    float s = isoScalar(p);
    if (started)
    {
      eye = compositeCrossings(eye, previous, s, previousT, t, texStep, toViewer);
      if (eye.a >= terminationOpacity)
      {
        break;
      }
    }
    previous = s;
    previousT = t;
    started = true;
    if (!isOccupied(p))
    {
      int skip = stepsInBlock(p, texStep);
      if (skip > 0)
      {
        j += skip;
        t0 = max(lo, float(j) + offset - 0.5);
        t1 = min(hi, float(j) + offset + 0.5);
        previousT = 0.5 * (t0 + t1);
        previous = isoScalar(texturePosition + previousT * texStep);
        started = t1 > t0;
      }
    }
  }
  return eye;
}
#endif

#ifdef DOVR_OPEN_RAY_TEST
// Drawn in an occlusion query over the slices still to come: a fragment
// passes only if its ray is below the termination opacity and still meets
// an occupied block inside the bounds. None passing ends the sweep.
bool meetsOccupiedBlock(int first, int last, vec3 texStep, float offset)
{
  for (int j = first; j <= last; ++j)
  {
    vec3 p = texturePosition + (float(j) + offset) * texStep;
    if (!isOccupied(p))
    {
      j += stepsInBlock(p, texStep);
      continue;
    }
    if (insideCropping(p))
    {
      return true;
    }
  }
  return false;
}
#else
// Composites slices first..last of the group over `eye`, front to back. A
// slab cut by a bound is sampled in the middle of what is left, with its
// opacity over that length, so bounds between slices cost no accuracy (a
// homogeneous block is exact with any slice count). With a near field,
// slabs from first < 0 (the previous group's last ones) only add to the
// optical depths of the updates in front of the sample.
vec4 compositeSlices(vec4 eye, int first, int last, float lo, float hi, vec3 texStep,
  float rayLength, float offset, vec3 toViewer)
{
#ifdef DOVR_NEAR_FIELD
  // Transmittance along the light of this update's slabs so far and of each
  // of the four updates before (latest first); the products of those in the
  // near field counted from the update's start and from its end.
  float currentLit = 1.0;
  vec4 previousLits = vec4(1.0);
  vec2 previousLit = vec2(1.0);
  // Slab j's place in its update (first >= -4 occlusionStride).
  int phase = (first + 8 * occlusionStride) % occlusionStride - 1;
#endif
#ifdef DOVR_PREINTEGRATED_0
  // The scalar at the front of the next slab: the back of the one before,
  // or, after a jump, sampled where the jump lands.
  float backScalar = scalar0(texturePosition + max(lo, float(first) + offset - 0.5) * texStep);
#endif
  for (int j = first; j <= last; ++j)
  {
#ifdef DOVR_NEAR_FIELD
    if (++phase == occlusionStride)
    {
      phase = 0;
      previousLits = vec4(currentLit, previousLits.xyz); // a new update begins
      currentLit = 1.0;
      previousLit = nearFieldProducts(previousLits);
    }
#endif
    float depth = 0.0; // this slab's optical depth along the ray
    float t0 = max(lo, float(j) + offset - 0.5);
    float t1 = min(hi, float(j) + offset + 0.5);
    vec3 p = texturePosition + 0.5 * (t0 + t1) * texStep;
    if (t1 > t0 && !isOccupied(p))
    {
      int skip = stepsInBlock(p, texStep); // empty block: jump to its exit
#ifdef DOVR_NEAR_FIELD
      // The empty slabs skipped may start new updates.
      if (phase + skip >= occlusionStride)
      {
        for (phase += skip; phase >= occlusionStride; phase -= occlusionStride)
        {
          previousLits = vec4(currentLit, previousLits.xyz);
          currentLit = 1.0;
        }
        previousLit = nearFieldProducts(previousLits);
      }
      else
      {
        phase += skip;
      }
#endif
#ifdef DOVR_PREINTEGRATED_0
      backScalar =
        scalar0(texturePosition + max(lo, float(j + skip + 1) + offset - 0.5) * texStep);
#endif
      j += skip;
      continue;
    }
#ifdef DOVR_PREINTEGRATED_0
    float front = backScalar;
    if (t1 > t0)
    {
      backScalar = scalar0(texturePosition + t1 * texStep);
    }
#endif
    if (t1 > t0 && insideCropping(p))
    {
      vec3 g = vec3(0.0);
#ifdef DOVR_PREINTEGRATED_0
      vec4 tf = classifySlab0(front, backScalar); // the slab from its two end scalars
#ifdef DOVR_SHADE
      if (tf.a > 0.0)
      {
        g = shadingGradient0(p);
      }
#endif
#else
      vec4 tf = classify(p, g);
#endif
      depth = tf.a * rayLength * (t1 - t0);
#ifdef DOVR_OCCLUSION
      float lit = tf.a > 0.0 ? exp(-depth * coneSecant) : 1.0; // the slab along the light
#endif
      if (tf.a > 0.0 && j >= 0)
      {
#ifdef DOVR_FIRST_HIT
        hitSlice = hitFound ? hitSlice : 0.5 * (t0 + t1);
        hitFound = true;
#endif
        float alpha = oneMinusExp(depth);
        float emission = alpha; // without occlusion, the slab's own alpha
        vec3 color = tf.rgb;
#ifdef DOVR_POSITIONAL_LIGHTS
        sampleEye = eyePosition + 0.5 * (t0 + t1) * rayEyeStep;
#endif
#ifdef DOVR_CASTING_LIGHTS
        startSampleLights(p);
#endif
#if defined(DOVR_SHADE) && defined(DOVR_INDEPENDENT_0) && DOVR_VOLUMES == 1
        color = shadeComponents(toViewer);
#elif defined(DOVR_SHADE)
        color = shade(color, g, toViewer);
#elif defined(DOVR_CASTING_LIGHTS)
        color = castLight(color);
#endif
#ifdef DOVR_OCCLUSION
        vec2 far = texture(visibilityStack,
          vec3(gl_FragCoord.xy * stackScale, (float(j) + 0.5 + offset) / stackDepth)).rg;
#ifndef DOVR_NEAR_FIELD
        color *= far.r;
#endif
#endif
#ifdef DOVR_VIEW_OCCLUSION
        color *= 1.0 - eye.a; // ConeAngle 0: V is the transmittance toward the eye
#endif
#if defined(DOVR_OCCLUSION)
        emission = slabEmission(depth, 1.0 - alpha, lit, coneSecant);
#elif defined(DOVR_VIEW_OCCLUSION)
        emission = slabEmission(depth, 1.0 - alpha, 1.0 - alpha, 1.0);
#endif
#ifdef DOVR_NEAR_FIELD
        // The far field at the update's start and end, each completed by the
        // near field from there, blended by the sample's place in the update
        // (docs/model.md (21)): nothing jumps where updates meet.
        vec2 near = previousLit * currentLit;
        emission *= mix(far.r * near.x, far.g * near.y,
          (float(phase) + 0.5) / float(occlusionStride));
#endif
#ifdef DOVR_CASTING_LIGHTS
        // The lights with a volume: their V is the sample's own, and the
        // slab emits by its alpha (docs/lights.md).
        eye += (1.0 - eye.a) * vec4(color * emission + shadowLight * alpha, alpha);
#else
        eye += (1.0 - eye.a) * vec4(color * emission, alpha);
#endif
        if (eye.a >= terminationOpacity)
        {
          break;
        }
      }
#ifdef DOVR_NEAR_FIELD
      currentLit *= lit;
#endif
    }
  }
  return eye;
}
#endif

void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 eye = texelFetch(previousEye, pixel, 0);
  if (eye.a >= terminationOpacity)
  {
#ifdef DOVR_OPEN_RAY_TEST
    discard;
#else
    gl_FragData[0] = eye;
    //DOVR::Repeat<H> gl_FragData[@H@] = texelFetch(previousHit, pixel, 0);
    return;
#endif
  }

  vec3 eyeStep = perspective ? eyePosition * (sliceSpacing / firstSliceDepth) : vec3(0.0, 0.0, -sliceSpacing);
#ifdef DOVR_POSITIONAL_LIGHTS
  rayEyeStep = eyeStep;
#endif
  vec3 toViewer = perspective ? -normalize(eyePosition) : vec3(0.0, 0.0, 1.0);
  float rayLength = length(eyeStep);
  vec3 texStep = eyeToTexture * eyeStep;

  // Interleaved gradient noise: a fixed offset in [-1/2, 1/2) within each slab.
  float noise = fract(DOVR_JITTER_NOISE.x * fract(dot(gl_FragCoord.xy, DOVR_JITTER_NOISE.yz)));
  float offset = jitterScale * (noise - 0.5);
#ifdef DOVR_BLEND_SLICE
  offset = 0.0; // one sample, on the plane
#endif

#if defined(DOVR_NEAR_FIELD)
  float before = slicesBefore;
#elif defined(DOVR_ISO_VALUES) && !defined(DOVR_OPEN_RAY_TEST)
  float before = 1.0; // the previous group's last sample starts the crossing test
#else
  float before = 0.0;
#endif
  float lo, hi;
  rayBounds(pixel, texStep, offset, before, lo, hi);
  int first = max(-int(before), int(floor(lo - offset + 0.5)));
  int last = min(sliceCount - 1, int(ceil(hi - offset - 0.5)));
#ifdef DOVR_OPEN_RAY_TEST
  if (!meetsOccupiedBlock(first, last, texStep, offset))
  {
    discard;
  }
  gl_FragData[0] = vec4(0.0);
#elif defined(DOVR_BLEND_SLICE)
  gl_FragData[0] = slicePlaneSample(lo, hi, texStep);
#elif defined(DOVR_INTENSITY_BLEND)
  gl_FragData[0] = projectSlices(first, last, lo, hi, texStep, rayLength, offset);
#elif defined(DOVR_ISO_VALUES)
  gl_FragData[0] = isoSlices(eye, first, last, lo, hi, texStep, offset, toViewer);
#else
  gl_FragData[0] = compositeSlices(eye, first, last, lo, hi, texStep, rayLength, offset, toViewer);
#endif
#ifdef DOVR_FIRST_HIT
  float hit = texelFetch(previousHit, pixel, 0).r;
  if (hit > 1.5 && hitFound)
  {
    float z = eyePosition.z + hitSlice * eyeStep.z;
    vec4 dc = depthCoefficients;
    hit = 0.5 * (dc.x * z + dc.y) / (dc.z * z + dc.w) + 0.5;
  }
#endif
  //DOVR::Repeat<H> gl_FragData[@H@] = vec4(hit);
}
