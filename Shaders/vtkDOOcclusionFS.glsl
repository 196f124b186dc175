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
// Occlusion from other processes (DOVR_INCOMING_LINES, docs/distributed.md):
// T_k is multiplied by F_k, the transmittance along the same line through
// the pieces in front of this one, kept per line: a line is named by where it
// crosses the frame's reference update, so F_k is read at this pixel moved by
// the lines' shift since that update (incomingOffsets). F does not change
// along a line inside this piece, so it leaves the state alone and only
// enters the visibilities written.
//
// Outputs: the state targets first (1 for the disk, K/4 for the lines), then
// one stack layer per slice of the update, where the eye pass reads V_m; with
// a near field (farFieldLag > 0) every layer gets the far field at the
// update's start (r) and end (g) instead, which the eye pass blends.

in vec3 texturePosition; // at the update's first slice
in vec3 eyePosition;

//DOVR::Common

uniform vec2 inverseBufferSize;
uniform float sliceDepth;  // eye distance of the first slice
uniform mat3 eyeToTexture; // linear part
uniform int sliceCount;    // slices of this update that exist
uniform int firstSlice;    // index of the update's first slice in the sweep
uniform int farFieldLag;   // slabs the eye pass's near field adds (0: none)

#ifdef DOVR_STRAIGHT_LINES
//DOVR::Repeat<L> uniform sampler2D previousLines@L@;
uniform vec2 lineOffsets[DOVR_LINE_DIRECTIONS]; // texture units, this update
uniform float lineSecants[DOVR_LINE_DIRECTIONS];
#ifdef DOVR_INCOMING_LINES
//DOVR::Repeat<L> uniform sampler2D incomingLines@L@;
uniform vec2 incomingOffsets[DOVR_LINE_DIRECTIONS]; // texture units, this update
#endif
#else
uniform sampler2D previousOcclusion;
uniform vec2 kernelTaps[DOVR_KERNEL_TAPS]; // unit disk
uniform vec2 kernelScale;                  // disk radius in texture units (x, y)
uniform float occlusionPathScale;          // mean secant over the cone
#endif

// Optical depth per unit path length of the slab slice m of the update
// adds: with a near field, that of farFieldLag slices before it, so the
// stack holds the far field alone (the eye pass adds the rest at full
// resolution).
// With pre-integration, `front` is the scalar at the slab's front and
// becomes the one at its back. Isosurfaces (DOVR_ISO_VALUES) occlude by the
// surfaces crossed between the two, whatever the path's length: the caller
// divides by none (rayLength and secants are for extinctions per length).
float slabDepth(vec3 start, vec3 texStep, int m, inout float front)
{
  int slab = m - farFieldLag;
  vec3 p = start + float(slab) * texStep;
#if defined(DOVR_PREINTEGRATED_0)
  float sf = front;
  front = scalar0(p + 0.5 * texStep);
#elif defined(DOVR_ISO_VALUES)
  float sf = front;
  front = isoScalar(p + 0.5 * texStep);
#endif
  if (m >= sliceCount || firstSlice + slab < 0 || !isVisibleSample(p))
  {
    return 0.0;
  }
#if defined(DOVR_ISO_VALUES)
  return isoDepth(sf, front);
#elif defined(DOVR_PREINTEGRATED_0)
  return isOccupied(p) ? classifySlab0(sf, front).a : 0.0;
#elif defined(DOVR_PREFILTERED_EXTINCTION)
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

// The scalar at the front of the update's first slab (pre-integration).
float firstFrontScalar(vec3 texStep)
{
#if defined(DOVR_ISO_VALUES)
  return isoScalar(texturePosition - 0.5 * texStep);
#elif defined(DOVR_PREINTEGRATED_0)
  return scalar0(texturePosition + (-float(farFieldLag) - 0.5) * texStep);
#else
  return 0.0;
#endif
}

#ifdef DOVR_STRAIGHT_LINES
// The mean over the directions of O_k = 1 - T_k (times F_k, the pieces in
// front, with DOVR_INCOMING_LINES).
float incoming[DOVR_LINE_DIRECTIONS];
float meanOcclusion(float t[DOVR_LINE_DIRECTIONS])
{
  float sum = 0.0;
  for (int k = 0; k < DOVR_LINE_DIRECTIONS; ++k)
  {
#ifdef DOVR_INCOMING_LINES
    sum += 1.0 - (1.0 - t[k]) * incoming[k];
#else
    sum += t[k];
#endif
  }
  return sum / float(DOVR_LINE_DIRECTIONS);
}

// Straight lines: each direction's O_k read where its line crossed the
// previous update, grown slab by slab; outputs the K/4 state targets, then
// V_m per slice.
void updateStraightLines(vec2 centre, vec3 texStep, float rayLength,
  out vec4 outputs[DOVR_OUTPUTS])
{
  float t[DOVR_LINE_DIRECTIONS];
  vec4 stored;
  float front = firstFrontScalar(texStep);
  float depth = 0.0; // the update's optical depth along the ray, with a near field
  //DOVR::Repeat<L> for (int c = 0; c < 4; ++c) t[4 * @L@ + c] = texture(previousLines@L@, centre + lineOffsets[4 * @L@ + c])[c];
#ifdef DOVR_INCOMING_LINES
  //DOVR::Repeat<L> for (int c = 0; c < 4; ++c) incoming[4 * @L@ + c] = texture(incomingLines@L@, centre + incomingOffsets[4 * @L@ + c])[c];
#endif
  for (int m = 0; m < DOVR_OCCLUSION_STRIDE; ++m)
  {
    // With a near field, every slice of the update gets the far field at
    // its start and its end (below); else its own visibility.
    if (m == 0 || farFieldLag == 0)
    {
      stored = vec4(1.0 - meanOcclusion(t));
    }
    outputs[DOVR_STATE_TARGETS + m] = stored;
#ifdef DOVR_ISO_VALUES
    float x = slabDepth(texturePosition, texStep, m, front);
    if (farFieldLag == 0)
    {
      for (int k = 0; k < DOVR_LINE_DIRECTIONS; ++k)
      {
        t[k] += (1.0 - t[k]) * oneMinusExp(x);
      }
    }
#else
    float x = slabDepth(texturePosition, texStep, m, front) * rayLength;
    if (farFieldLag == 0)
    {
      for (int k = 0; k < DOVR_LINE_DIRECTIONS; ++k)
      {
        t[k] += (1.0 - t[k]) * oneMinusExp(x * lineSecants[k]);
      }
    }
#endif
    else
    {
      depth += x; // only the update's end is stored: one factor per direction
    }
  }
  if (farFieldLag > 0)
  {
    for (int k = 0; k < DOVR_LINE_DIRECTIONS; ++k)
    {
      t[k] += (1.0 - t[k]) * oneMinusExp(depth * lineSecants[k]);
    }
    stored.g = 1.0 - meanOcclusion(t);
    for (int m = 0; m < DOVR_OCCLUSION_STRIDE; ++m)
    {
      outputs[DOVR_STATE_TARGETS + m] = stored;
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
  vec4 stored;
  float front = firstFrontScalar(texStep);
  for (int m = 0; m < DOVR_OCCLUSION_STRIDE; ++m)
  {
    if (m == 0 || farFieldLag == 0)
    {
      stored = vec4(1.0 - occlusion);
    }
    outputs[1 + m] = stored;
#ifdef DOVR_ISO_VALUES
    float x = slabDepth(texturePosition, texStep, m, front);
#else
    float x = slabDepth(texturePosition, texStep, m, front) * rayLength * occlusionPathScale;
#endif
    occlusion += (1.0 - occlusion) * oneMinusExp(x);
  }
  outputs[0] = vec4(occlusion);
  if (farFieldLag > 0)
  {
    stored.g = 1.0 - occlusion;
    for (int m = 0; m < DOVR_OCCLUSION_STRIDE; ++m)
    {
      outputs[1 + m] = stored;
    }
  }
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
