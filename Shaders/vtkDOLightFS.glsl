//VTK::System::Dec
//DOVR::Defines
//VTK::Output::Dec

// One layer of a light's visibility volume (docs/lights.md, "The GPU path").
// The volume's layers are perpendicular to the frame texture axis closest to
// the direction toward the light, swept from the light's side: each texel
// carries one occlusion O_k = 1 - T_k per cone direction k, read where
// direction k's straight line from the texel crossed the previous layer
// (lineOffsets) and grown by the slab between the two layers along that
// direction's path (lineLengths, world units):
//   O_k' = O_k + (1 - O_k) (1 - exp(-sigma * length_k))
// sigma is sampled once per texel, in the middle of its slab along the cone's
// axis. The layer keeps V = 1 - mean_k O_k, the mean transmittance toward
// the light over the cone (docs/lights.md (L1)); what is outside the volume's
// box, clipped away or cropped absorbs nothing, and lines that leave the
// layer's sides read the state targets' border, no occlusion.
//
// Outputs: the DOVR_STATE_TARGETS line-state targets (four directions each),
// then V for this layer of the volume.

in vec3 texturePosition; // this texel's centre, frame texture coordinates
in vec3 eyePosition;     // not used

//DOVR::Common

uniform vec2 inverseLayerSize;
//DOVR::Repeat<L> uniform sampler2D previousLines@L@;
uniform vec2 lineOffsets[DOVR_LINE_DIRECTIONS]; // layer texture units, toward the light
uniform float lineLengths[DOVR_LINE_DIRECTIONS]; // world length of each line per layer
uniform vec3 slabMiddle; // texture offset from the texel to its slab's middle

// Optical depth per world unit at p, 0 where nothing is visible.
float extinctionAt(vec3 p)
{
  if (!isVisibleSample(p) || !isOccupied(p))
  {
    return 0.0;
  }
#if defined(DOVR_PREFILTERED_EXTINCTION)
  return prefilteredExtinction(p);
#else
  vec3 g;
  return classify(p, g).a;
#endif
}

// The slab's mean optical depth per world unit, from samples at a quarter
// and three quarters of it (a dense surface a fraction of a texel away then
// still shades the texel; on the CT head this was closer to the reference
// than one sample in the middle or pre-integration from the slab's ends);
// for isosurfaces, the depth of the surfaces crossed between its two ends,
// whatever the length.
float slabExtinction()
{
#if defined(DOVR_ISO_VALUES)
  if (!isVisibleSample(texturePosition + slabMiddle))
  {
    return 0.0;
  }
  return isoDepth(isoScalar(texturePosition), isoScalar(texturePosition + 2.0 * slabMiddle));
#else
  return 0.5 * (extinctionAt(texturePosition + 0.5 * slabMiddle) +
    extinctionAt(texturePosition + 1.5 * slabMiddle));
#endif
}

void main()
{
  vec2 centre = gl_FragCoord.xy * inverseLayerSize;
  float o[DOVR_LINE_DIRECTIONS];
  //DOVR::Repeat<L> for (int c = 0; c < 4; ++c) o[4 * @L@ + c] = texture(previousLines@L@, centre + lineOffsets[4 * @L@ + c])[c];
  float sigma = slabExtinction();
  float sum = 0.0;
  for (int k = 0; k < DOVR_LINE_DIRECTIONS; ++k)
  {
#if defined(DOVR_ISO_VALUES)
    o[k] += (1.0 - o[k]) * oneMinusExp(sigma);
#else
    o[k] += (1.0 - o[k]) * oneMinusExp(sigma * lineLengths[k]);
#endif
    sum += o[k];
  }
  vec4 outputs[DOVR_OUTPUTS];
  for (int i = 0; i < DOVR_STATE_TARGETS; ++i)
  {
    outputs[i] = vec4(o[4 * i], o[4 * i + 1], o[4 * i + 2], o[4 * i + 3]);
  }
  outputs[DOVR_STATE_TARGETS] = vec4(1.0 - sum / float(DOVR_LINE_DIRECTIONS));
  // The output indices must be literal for VTK's shader cache.
  //DOVR::Repeat<O> gl_FragData[@O@] = outputs[@O@];
}
