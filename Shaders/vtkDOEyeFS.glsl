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

#ifdef DOVR_OCCLUSION
uniform sampler3D visibilityStack;
uniform vec2 stackScale; // fragment coordinate -> stack texture coordinate
uniform float stackDepth;
#endif

#ifdef DOVR_SHADE
uniform mat3 gradientToEye;
uniform float gradientThreshold;
uniform float ambient;
uniform float diffuse;
uniform float specular;
uniform float specularPower;
uniform int numberOfLights;
uniform vec3 lightDirection[DOVR_MAX_LIGHTS]; // eye space, toward the light
uniform vec3 lightColor[DOVR_MAX_LIGHTS];

vec3 shade(vec3 color, vec3 g, vec3 toViewer)
{
  vec3 lit = ambient * color;
  if (length(g) > gradientThreshold)
  {
    vec3 n = normalize(gradientToEye * g);
    if (dot(n, toViewer) < 0.0)
    {
      n = -n; // two-sided lighting
    }
    for (int l = 0; l < numberOfLights; ++l)
    {
      float nDotL = dot(n, lightDirection[l]);
      if (nDotL > 0.0)
      {
        vec3 h = normalize(lightDirection[l] + toViewer);
        lit += lightColor[l] *
          (diffuse * nDotL * color + specular * pow(max(dot(n, h), 0.0), specularPower));
      }
    }
  }
  return lit;
}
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
// inside the group's slabs, the box, the kept side of every clipping plane
// and in front of opaque geometry. Sample j stands for the slab t in
// [j + offset - 1/2, j + offset + 1/2].
void rayBounds(ivec2 pixel, vec3 texStep, float offset, out float lo, out float hi)
{
  lo = offset - 0.5;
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
// homogeneous block is exact with any slice count).
vec4 compositeSlices(vec4 eye, int first, int last, float lo, float hi, vec3 texStep,
  float rayLength, float offset, vec3 toViewer)
{
  for (int j = first; j <= last; ++j)
  {
    float t0 = max(lo, float(j) + offset - 0.5);
    float t1 = min(hi, float(j) + offset + 0.5);
    if (t1 <= t0)
    {
      continue;
    }
    vec3 p = texturePosition + 0.5 * (t0 + t1) * texStep;
    if (!isOccupied(p))
    {
      j += stepsInBlock(p, texStep); // empty block: jump to its exit
      continue;
    }
#ifdef DOVR_CROPPING
    if (!insideCropping(p))
    {
      continue;
    }
#endif
    vec3 g;
    vec4 tf = classify(p, g);
    if (tf.a > 0.0)
    {
      float alpha = oneMinusExp(tf.a * rayLength * (t1 - t0));
      vec3 color = tf.rgb;
#ifdef DOVR_SHADE
      color = shade(color, g, toViewer);
#endif
#ifdef DOVR_OCCLUSION
      color *= texture(visibilityStack,
        vec3(gl_FragCoord.xy * stackScale, (float(j) + 0.5 + offset) / stackDepth)).r;
#endif
#ifdef DOVR_VIEW_OCCLUSION
      color *= 1.0 - eye.a; // ConeAngle 0: V is the transmittance toward the eye
#endif
      eye += (1.0 - eye.a) * vec4(color * alpha, alpha);
      if (eye.a >= terminationOpacity)
      {
        break;
      }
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
    return;
#endif
  }

  vec3 eyeStep = perspective ? eyePosition * (sliceSpacing / firstSliceDepth) : vec3(0.0, 0.0, -sliceSpacing);
  vec3 toViewer = perspective ? -normalize(eyePosition) : vec3(0.0, 0.0, 1.0);
  float rayLength = length(eyeStep);
  vec3 texStep = eyeToTexture * eyeStep;

  // Interleaved gradient noise: a fixed offset in [-1/2, 1/2) within each slab.
  float noise = fract(DOVR_JITTER_NOISE.x * fract(dot(gl_FragCoord.xy, DOVR_JITTER_NOISE.yz)));
  float offset = jitterScale * (noise - 0.5);

  float lo, hi;
  rayBounds(pixel, texStep, offset, lo, hi);
  int first = max(0, int(floor(lo - offset + 0.5)));
  int last = min(sliceCount - 1, int(ceil(hi - offset - 0.5)));
#ifdef DOVR_OPEN_RAY_TEST
  if (!meetsOccupiedBlock(first, last, texStep, offset))
  {
    discard;
  }
  gl_FragData[0] = vec4(0.0);
#else
  gl_FragData[0] = compositeSlices(eye, first, last, lo, hi, texStep, rayLength, offset, toViewer);
#endif
}
