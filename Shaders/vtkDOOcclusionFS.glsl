//VTK::System::Dec
//DOVR::Defines
//VTK::Output::Dec

// Occlusion update over DOVR_OCCLUSION_STRIDE consecutive slices (docs/model.md
// section 2), at the occlusion buffers' resolution:
//   V      = mean of the previous occlusion buffer over the projected cone disk
//   V_m    = V * prod_{l < m} (1 - alpha_l),  m = 0 .. stride - 1
//   V'     = V_stride
// alpha_l is slice l's opacity along the cone (mean secant), sampled where the
// pixel's ray crosses it. V_m goes to stack layer m of this update, V' to the
// next occlusion buffer. With a stride of 1 this is Schott et al.'s update.

in vec3 texturePosition; // at the update's first slice
in vec3 eyePosition;

//DOVR::Common

uniform sampler2D previousOcclusion;
uniform vec2 inverseBufferSize;
uniform vec2 kernelTaps[DOVR_KERNEL_TAPS]; // unit disk
uniform vec2 kernelScale;                  // disk radius in texture units (x, y)
uniform float occlusionPathScale;          // mean secant over the cone
uniform float sliceDepth;                  // eye distance of the first slice
uniform mat3 eyeToTexture;                 // linear part
uniform int sliceCount;                    // slices of this update that exist

#ifdef DOVR_PREFILTERED_EXTINCTION
// Optical depth per unit distance, averaged over 2^3 voxels (the occlusion
// texel's footprint), instead of point samples that alias thin layers.
uniform sampler3D extinctionTexture;
uniform vec3 extinctionTextureScale;
#endif

void main()
{
  vec2 centre = gl_FragCoord.xy * inverseBufferSize;
  float sum = 0.0;
  for (int k = 0; k < DOVR_KERNEL_TAPS; ++k)
  {
    sum += texture(previousOcclusion, centre + kernelTaps[k] * kernelScale).r;
  }
  float visibility = sum / float(DOVR_KERNEL_TAPS);

#ifdef DOVR_PERSPECTIVE
  vec3 eyeStep = eyePosition * (sliceSpacing / sliceDepth);
#else
  vec3 eyeStep = vec3(0.0, 0.0, -sliceSpacing);
#endif
  float pathLength = length(eyeStep) * occlusionPathScale;
  vec3 texStep = eyeToTexture * eyeStep;

  float layer[DOVR_OCCLUSION_STRIDE];
  for (int m = 0; m < DOVR_OCCLUSION_STRIDE; ++m)
  {
    layer[m] = visibility;
    vec3 p = texturePosition + float(m) * texStep;
#ifdef DOVR_PREFILTERED_EXTINCTION
    if (m < sliceCount && isVisibleSample(p))
    {
      float tau = texture(extinctionTexture, p * extinctionTextureScale).r;
      visibility *= exp(-tau * pathLength * extinctionScale);
    }
#else
    if (m < sliceCount && isOccupied(p) && isVisibleSample(p))
    {
      vec3 g;
      float opacity = classify(p, g).a;
      if (opacity > 0.0)
      {
        visibility *= 1.0 - slabOpacity(opacity, pathLength);
      }
    }
#endif
  }
  gl_FragData[0] = vec4(visibility);
  // One output per stack layer; the indices must be literal for VTK's shader cache.
  gl_FragData[1] = vec4(layer[0]);
#if DOVR_OCCLUSION_STRIDE > 1
  gl_FragData[2] = vec4(layer[1]);
#endif
#if DOVR_OCCLUSION_STRIDE > 2
  gl_FragData[3] = vec4(layer[2]);
#endif
#if DOVR_OCCLUSION_STRIDE > 3
  gl_FragData[4] = vec4(layer[3]);
#endif
#if DOVR_OCCLUSION_STRIDE > 4
  gl_FragData[5] = vec4(layer[4]);
#endif
#if DOVR_OCCLUSION_STRIDE > 5
  gl_FragData[6] = vec4(layer[5]);
#endif
#if DOVR_OCCLUSION_STRIDE > 6
  gl_FragData[7] = vec4(layer[6]);
#endif
}
