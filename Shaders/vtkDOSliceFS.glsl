//VTK::System::Dec
//DOVR::Defines
//VTK::Output::Dec

// One slice of the front-to-back sweep (docs/model.md section 2, docs/shading.md).
// Reads the previous eye and occlusion buffers, writes the next ones:
//   V      = mean of the previous occlusion over the projected cone disk
//   C'     = C + (1 - A) * alpha * colour * V,   A' = A + (1 - A) * alpha
//   V'     = V * (1 - alpha_occlusion)
// Options arrive as #defines: DOVR_OCCLUSION, DOVR_KERNEL_TAPS, DOVR_SHADE,
// DOVR_GRADIENT, DOVR_GRADIENT_OPACITY, DOVR_CLIP_PLANES, DOVR_CROPPING,
// DOVR_PERSPECTIVE, DOVR_MAX_LIGHTS.

in vec3 texturePosition;
in vec3 eyePosition;

uniform sampler3D volumeTexture;
uniform sampler2D colorOpacityTable;
uniform vec2 scalarToTable;      // table coordinate = s * x + y
uniform float extinctionScale;   // 1 / ScalarOpacityUnitDistance
uniform sampler2D previousEye;
uniform sampler2D sceneDepth;
uniform vec4 depthCoefficients;  // projection P22, P23, P32, P33
uniform vec3 boxMin;
uniform vec3 boxMax;
uniform float sliceDepth;        // eye distance of this slice
uniform float sliceSpacing;      // distance to the next slice, along the view axis

#ifdef DOVR_OCCLUSION
uniform sampler2D previousOcclusion;
uniform vec2 inverseBufferSize;
uniform vec2 kernelTaps[DOVR_KERNEL_TAPS]; // unit disk
uniform vec2 kernelScale;                  // disk radius in texture units (x, y)
uniform float occlusionPathScale;          // mean secant over the cone
#endif

#ifdef DOVR_CLIP_PLANES
uniform vec4 clipPlanes[DOVR_CLIP_PLANES]; // texture space, kept where >= 0
#endif

#ifdef DOVR_CROPPING
uniform float croppingPlanes[6]; // texture space xmin, xmax, ymin, ymax, zmin, zmax
uniform int croppingFlags;       // bit r set: region r (of 27) is visible
#endif

#ifdef DOVR_GRADIENT
uniform vec3 texelSize;
uniform mat3 gradientToEye;
uniform mat3 gradientToWorld;
uniform float gradientThreshold;
#endif

#ifdef DOVR_GRADIENT_OPACITY
uniform sampler2D gradientOpacityTable;
uniform vec2 gradientToTable;
#endif

#ifdef DOVR_SHADE
uniform float ambient;
uniform float diffuse;
uniform float specular;
uniform float specularPower;
uniform int numberOfLights;
uniform vec3 lightDirection[DOVR_MAX_LIGHTS]; // eye space, toward the light
uniform vec3 lightColor[DOVR_MAX_LIGHTS];
#endif

// Opacity a per unit distance -> opacity over `distance` units, through the
// optical depth, with series where 1 - a or 1 - exp(-x) would cancel.
float slabOpacity(float a, float distance)
{
  a = clamp(a, 0.0, 0.999999);
  float tau = a < 1.0e-3 ? a * (1.0 + a * (0.5 + a / 3.0)) : -log(1.0 - a);
  float x = tau * distance * extinctionScale;
  return x < 1.0e-3 ? x * (1.0 - x * (0.5 - x / 6.0)) : 1.0 - exp(-x);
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
#ifdef DOVR_CROPPING
  int region = 0;
  int stride = 1;
  for (int a = 0; a < 3; ++a)
  {
    int band = p[a] < croppingPlanes[2 * a] ? 0 : (p[a] > croppingPlanes[2 * a + 1] ? 2 : 1);
    region += band * stride;
    stride *= 3;
  }
  if (((croppingFlags >> region) & 1) == 0)
  {
    return false;
  }
#endif
  return true;
}

void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 eye = texelFetch(previousEye, pixel, 0);

  float visibility = 1.0;
#ifdef DOVR_OCCLUSION
  vec2 centre = gl_FragCoord.xy * inverseBufferSize;
  float sum = 0.0;
  for (int k = 0; k < DOVR_KERNEL_TAPS; ++k)
  {
    sum += texture(previousOcclusion, centre + kernelTaps[k] * kernelScale).r;
  }
  visibility = sum / float(DOVR_KERNEL_TAPS);
#endif

  float alphaEye = 0.0;
  float alphaOcclusion = 0.0;
  vec3 emission = vec3(0.0);
  if (isVisibleSample(texturePosition))
  {
    float s = texture(volumeTexture, texturePosition).r;
    vec4 tf = texture(colorOpacityTable, vec2(s * scalarToTable.x + scalarToTable.y, 0.5));
    float opacity = tf.a;
#ifdef DOVR_GRADIENT
    vec3 g = 0.5 * vec3(
      texture(volumeTexture, texturePosition + vec3(texelSize.x, 0.0, 0.0)).r -
        texture(volumeTexture, texturePosition - vec3(texelSize.x, 0.0, 0.0)).r,
      texture(volumeTexture, texturePosition + vec3(0.0, texelSize.y, 0.0)).r -
        texture(volumeTexture, texturePosition - vec3(0.0, texelSize.y, 0.0)).r,
      texture(volumeTexture, texturePosition + vec3(0.0, 0.0, texelSize.z)).r -
        texture(volumeTexture, texturePosition - vec3(0.0, 0.0, texelSize.z)).r);
#endif
#ifdef DOVR_GRADIENT_OPACITY
    float gradientMagnitude = length(gradientToWorld * g);
    opacity *= texture(gradientOpacityTable,
      vec2(gradientMagnitude * gradientToTable.x + gradientToTable.y, 0.5)).r;
#endif
    if (opacity > 0.0)
    {
#ifdef DOVR_PERSPECTIVE
      float rayLength = sliceSpacing * length(eyePosition) / sliceDepth;
      vec3 toViewer = -normalize(eyePosition);
#else
      float rayLength = sliceSpacing;
      vec3 toViewer = vec3(0.0, 0.0, 1.0);
#endif
      // Opaque geometry: keep the part of this slab in front of the scene's depth.
      float zNdc = 2.0 * texelFetch(sceneDepth, pixel, 0).r - 1.0;
      float sceneDistance = -(depthCoefficients.y - zNdc * depthCoefficients.w) /
        (zNdc * depthCoefficients.z - depthCoefficients.x);
      float inFront = clamp((sceneDistance - sliceDepth) / sliceSpacing + 0.5, 0.0, 1.0);
      alphaEye = slabOpacity(opacity, rayLength * inFront);
#ifdef DOVR_OCCLUSION
      alphaOcclusion = slabOpacity(opacity, rayLength * occlusionPathScale);
#endif

      vec3 color = tf.rgb;
#ifdef DOVR_SHADE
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
      color = lit;
#endif
      emission = color * visibility;
    }
  }

  gl_FragData[0] = eye + (1.0 - eye.a) * vec4(emission * alphaEye, alphaEye);
#ifdef DOVR_OCCLUSION
  gl_FragData[1] = vec4(visibility * (1.0 - alphaOcclusion));
#endif
}
