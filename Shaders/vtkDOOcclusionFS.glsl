//VTK::System::Dec
//DOVR::Defines
//VTK::Output::Dec

// Occlusion update over DOVR_OCCLUSION_STRIDE consecutive slices (docs/model.md
// sections 2.3 and 2.4, docs/shading.md), at the occlusion buffers' resolution.
//
// Disk blur (Schott et al.; with a stride of 1 exactly the paper's update):
//   V      = mean of the previous occlusion buffer over the projected cone disk
//   V_m    = V * prod_{l < m} (1 - alpha_l),  m = 0 .. stride - 1
//   V'     = V_stride
// alpha_l is slice l's opacity along the cone (mean secant), sampled where the
// pixel's ray crosses it. The buffer holds O = 1 - V, so that thousands of
// faint slices (V a hair below 1) add up in float instead of rounding away:
// O' = O + (1 - O) alpha, and the mean of O is 1 - the mean of V.
//
// Straight lines (DOVR_STRAIGHT_LINES, DOVR_LINE_DIRECTIONS = K directions of
// equal solid angle in the cone): one occlusion O_k = 1 - T_k per direction,
// read where direction k's straight line from this pixel crossed the previous
// update (an offset per direction), grown by each slab's opacity along that
// direction's secant, O' = O + (1 - O) alpha_k; V_m = 1 - mean_k O_k. Like the
// disk's, it keeps its precision over faint slices, and its bilinear reads
// are those of T (interpolating optical depth instead would darken sharp
// occluder edges: exp of a mean is below the mean of exp). The O_k go four to
// an RGBA target.
//
// Outputs: the state targets first (1 for the disk, K/4 for the lines), then
// one stack layer per slice of the update, where the eye pass reads V_m.

in vec3 texturePosition; // at the update's first slice
in vec3 eyePosition;

//DOVR::Common

uniform vec2 inverseBufferSize;
uniform float sliceDepth;  // eye distance of the first slice
uniform mat3 eyeToTexture; // linear part
uniform int sliceCount;    // slices of this update that exist

#ifdef DOVR_STRAIGHT_LINES
//DOVR::Repeat<L> uniform sampler2D previousLines@L@;
uniform vec2 lineOffsets[DOVR_LINE_DIRECTIONS]; // texture units, this update
uniform float lineSecants[DOVR_LINE_DIRECTIONS];
#else
uniform sampler2D previousOcclusion;
uniform vec2 kernelTaps[DOVR_KERNEL_TAPS]; // unit disk
uniform vec2 kernelScale;                  // disk radius in texture units (x, y)
uniform float occlusionPathScale;          // mean secant over the cone
#endif

// Optical depth of slice m's slab per unit path length.
float slabDepth(vec3 p, int m)
{
  if (m >= sliceCount || !isVisibleSample(p))
  {
    return 0.0;
  }
#ifdef DOVR_PREFILTERED_EXTINCTION
  return prefilteredExtinction(p); // averaged over 2^3 voxels, against aliasing
#else
  if (!isOccupied(p))
  {
    return 0.0;
  }
  vec3 g;
  return classify(p, g).a;
#endif
}

#ifdef DOVR_STRAIGHT_LINES
// Straight lines: each direction's O_k read where its line crossed the
// previous update, grown slab by slab; outputs the K/4 state targets, then
// V_m per slice.
void updateStraightLines(vec2 centre, vec3 texStep, float rayLength,
  out vec4 outputs[DOVR_OUTPUTS])
{
  float t[DOVR_LINE_DIRECTIONS];
  //DOVR::Repeat<L> for (int c = 0; c < 4; ++c) t[4 * @L@ + c] = texture(previousLines@L@, centre + lineOffsets[4 * @L@ + c])[c];
  for (int m = 0; m < DOVR_OCCLUSION_STRIDE; ++m)
  {
    float sum = 0.0;
    for (int k = 0; k < DOVR_LINE_DIRECTIONS; ++k)
    {
      sum += t[k];
    }
    outputs[DOVR_STATE_TARGETS + m] = vec4(1.0 - sum / float(DOVR_LINE_DIRECTIONS));
    float x = slabDepth(texturePosition + float(m) * texStep, m) * rayLength;
    for (int k = 0; k < DOVR_LINE_DIRECTIONS; ++k)
    {
      t[k] += (1.0 - t[k]) * oneMinusExp(x * lineSecants[k]);
    }
  }
  for (int i = 0; i < DOVR_STATE_TARGETS; ++i)
  {
    outputs[i] = vec4(t[4 * i], t[4 * i + 1], t[4 * i + 2], t[4 * i + 3]);
  }
}
#else
// Disk blur: the previous occlusion averaged over the cone's disk, then
// grown slab by slab along the pixel's ray; outputs O, then V_m per slice.
void updateDiskBlur(vec2 centre, vec3 texStep, float rayLength, out vec4 outputs[DOVR_OUTPUTS])
{
  float sum = 0.0;
  for (int k = 0; k < DOVR_KERNEL_TAPS; ++k)
  {
    sum += texture(previousOcclusion, centre + kernelTaps[k] * kernelScale).r;
  }
  float occlusion = sum / float(DOVR_KERNEL_TAPS);
  for (int m = 0; m < DOVR_OCCLUSION_STRIDE; ++m)
  {
    outputs[1 + m] = vec4(1.0 - occlusion);
    float x = slabDepth(texturePosition + float(m) * texStep, m) * rayLength * occlusionPathScale;
    occlusion += (1.0 - occlusion) * oneMinusExp(x);
  }
  outputs[0] = vec4(occlusion);
}
#endif

void main()
{
  vec2 centre = gl_FragCoord.xy * inverseBufferSize;
  vec3 eyeStep = perspective ? eyePosition * (sliceSpacing / sliceDepth) : vec3(0.0, 0.0, -sliceSpacing);
  float rayLength = length(eyeStep);
  vec3 texStep = eyeToTexture * eyeStep;

  vec4 outputs[DOVR_OUTPUTS];
#ifdef DOVR_STRAIGHT_LINES
  updateStraightLines(centre, texStep, rayLength, outputs);
#else
  updateDiskBlur(centre, texStep, rayLength, outputs);
#endif
  // The output indices must be literal for VTK's shader cache.
  //DOVR::Repeat<O> gl_FragData[@O@] = outputs[@O@];
}
