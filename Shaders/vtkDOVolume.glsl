// One volume of the sweep, instantiated once per volume with @V@ replaced by
// its index (vtkDOShaderSource). Options, per volume:
//   DOVR_COMPONENTS_@V@        1 to 4 components, stored normalised over each
//                               component's range (direct RGB: over its type's)
//   DOVR_INDEPENDENT_@V@       components classified apart, each with its own
//                               transfer functions and weight (else dependent:
//                               2 components colour + opacity, 4 RGB + opacity)
//   DOVR_OPACITY_WEIGHTED_@V@  independent components mixed as
//                               vtkGPUVolumeRayCastMapper does (else by extinction)
//   DOVR_TF2D_@V@              2D transfer function, scalar x gradient magnitude
//   DOVR_GRADIENT_OPACITY_@V@  gradient opacity tables
//   DOVR_PREINTEGRATED_@V@     slabs classified by their two end scalars
//                               (one volume of one component, 1D function)
//   DOVR_LABEL_MAP_@V@         a label-map mask picks each voxel's functions
//                               (one component, 1D function; vtkDOLabelMap)
//   DOVR_LABEL_GRADIENT_OPACITY_@V@  label gradient opacity tables
// and for all volumes DOVR_GRADIENT (gradients computed), DOVR_MULTI (more
// than one volume: each maps the frame's coordinates to its own and stops at
// its own box) and, for volume 0 only, DOVR_BRICKS (the brick ladder's lines
// are repeated per brick by vtkDOShaderSource).

uniform sampler3D volumeTexture@V@; // the volume, or its first brick
uniform sampler2D colorOpacityTable@V@; // one row per independent component
uniform vec2 scalarToTable@V@;    // table coordinate = s * x + y
uniform vec4 extinctionScale@V@;  // per component: weight / ScalarOpacityUnitDistance
#ifdef DOVR_INDEPENDENT_@V@
uniform vec4 classWeight@V@;      // per component: ComponentWeight
#endif

#ifdef DOVR_MULTI
uniform mat4 frameToVolume@V@;  // frame texture coordinates -> this volume's
uniform vec3 volumeBoxMin@V@;   // its first and last voxel centres
uniform vec3 volumeBoxMax@V@;
uniform mat3 gradientToFrame@V@; // its index gradients -> the frame volume's
#endif

#ifdef DOVR_GRADIENT
uniform vec3 texelSize@V@;
#endif

#ifdef DOVR_GRADIENT_OPACITY_@V@
uniform mat3 gradientToWorld@V@;
uniform sampler2D gradientOpacityTable@V@; // one row per independent component
uniform vec4 gradientToTableScale@V@;      // per component
uniform vec4 gradientToTableShift@V@;
#endif

#ifdef DOVR_TF2D_@V@
uniform sampler2D transfer2D@V@; // x: normalised scalar, y: gradient magnitude
uniform vec4 transfer2DMapping@V@; // x scale, x shift, y scale, y shift
#endif

#ifdef DOVR_LABEL_MAP_@V@
uniform sampler3D labelTexture@V@;   // per voxel its label's table row, 0: main functions
uniform float labelTextureScale@V@;  // texel value -> row
uniform sampler2D labelTable@V@;     // row L: label L's colour and opacity per sample
uniform float labelRows@V@;
uniform vec2 labelScalarToTable@V@;  // table coordinate = s * x + y
uniform float labelSampleDistance@V@; // the world length a label's opacity is for (VTK's sample)
uniform float labelBlend@V@;         // MaskBlendFactor
#ifdef DOVR_LABEL_GRADIENT_OPACITY_@V@
uniform sampler2D labelGradientTable@V@;
uniform vec2 labelGradientToTable@V@;
uniform mat3 labelGradientToWorld@V@;
#endif

// The label table row of the voxel nearest p; 0 where the main functions apply.
float labelRow@V@(vec3 p)
{
  return floor(textureLod(labelTexture@V@, p, 0.0).r * labelTextureScale@V@ + 0.5);
}

// Colour and extinction at row > 0 of the normalised scalar s with index
// gradient g, from the main functions' colour and extinction `base`: the
// label's colour and per-sample opacity (with its gradient opacity), mixed
// with the main ones' by labelBlend as VTK's mapper mixes them.
vec4 labelClassify@V@(float row, float s, vec3 g, vec4 base)
{
  float y = (row + 0.5) / labelRows@V@;
  vec4 tf = texture(labelTable@V@, vec2(s * labelScalarToTable@V@.x + labelScalarToTable@V@.y, y));
#ifdef DOVR_LABEL_GRADIENT_OPACITY_@V@
  float magnitude = length(labelGradientToWorld@V@ * g);
  tf.a *= texture(labelGradientTable@V@,
    vec2(magnitude * labelGradientToTable@V@.x + labelGradientToTable@V@.y, y)).r;
#endif
  if (labelBlend@V@ < 1.0)
  {
    float a = 1.0 - exp(-base.a * labelSampleDistance@V@);
    tf = mix(vec4(a > 0.0 ? base.rgb : vec3(0.0), a), tf, labelBlend@V@);
  }
  return vec4(tf.rgb, opticalDepth(tf.a) / labelSampleDistance@V@);
}
#endif

uniform sampler3D occupancyTexture@V@; // one texel per block: anything visible there?
uniform vec3 blockScale@V@;            // texture coordinate -> block coordinate
uniform vec3 inverseBlocks@V@;         // block coordinate -> occupancy texture coordinate

// Whether volume @V@'s block holding frame position p has anything visible.
// Only asked with one volume or with volumes on the frame's grid
// (DOVR_ALIGNED_VOLUMES), whose texture coordinates are the frame's.
bool isOccupied@V@(vec3 p)
{
  return texture(occupancyTexture@V@, p * blockScale@V@ * inverseBlocks@V@).r > 0.0;
}

#ifdef DOVR_PREFILTERED_EXTINCTION
// Optical depth per unit distance averaged over 2^3 voxels (an occlusion
// texel's footprint), for the occlusion passes.
uniform sampler3D extinctionTexture@V@;
uniform vec3 extinctionTextureScale@V@;

float prefilteredExtinction@V@(vec3 p)
{
#if defined(DOVR_MULTI) && !defined(DOVR_ALIGNED_VOLUMES)
  p = (frameToVolume@V@ * vec4(p, 1.0)).xyz;
  if (any(lessThan(p, volumeBoxMin@V@)) || any(greaterThan(p, volumeBoxMax@V@)))
  {
    return 0.0;
  }
#endif
  return texture(extinctionTexture@V@, p * extinctionTextureScale@V@).r * extinctionScale@V@.x;
}
#endif

#if @V@ == 0 && defined(DOVR_BRICKS)
// A grid of bricks that share their boundary voxels: the brick holding the
// sample's interpolation cell is chosen per sample.
//DOVR::Repeat<B> uniform sampler3D volumeBrick@B@;
uniform vec3 volumeDimensions;
uniform vec3 brickStep;               // voxel intervals per brick along each axis
uniform vec3 brickCounts;             // bricks along each axis
uniform vec3 brickScale[DOVR_BRICKS]; // volume texture coordinate -> brick's
uniform vec3 brickShift[DOVR_BRICKS];

vec4 sampleVolume@V@(vec3 p)
{
  vec3 b = clamp(floor((p * volumeDimensions - 0.5) / brickStep), vec3(0.0), brickCounts - 1.0);
  int i = int(b.x + brickCounts.x * (b.y + brickCounts.y * b.z) + 0.5);
  vec3 q = p * brickScale[i] + brickShift[i];
  // Samplers cannot be indexed by a varying value in GLSL 1.50.
  //DOVR::Repeat<B> if (i == @B@) return textureLod(volumeBrick@B@, q, 0.0);
  return textureLod(volumeTexture@V@, q, 0.0);
}
#else
vec4 sampleVolume@V@(vec3 p)
{
  return textureLod(volumeTexture@V@, p, 0.0);
}
#endif

#ifdef DOVR_GRADIENT
// Central differences of every component, in normalised units per voxel
// along each index axis: component c's gradient is (gx[c], gy[c], gz[c]).
void indexGradients@V@(vec3 p, out vec4 gx, out vec4 gy, out vec4 gz)
{
  vec3 h = texelSize@V@;
  gx = 0.5 * (sampleVolume@V@(p + vec3(h.x, 0.0, 0.0)) - sampleVolume@V@(p - vec3(h.x, 0.0, 0.0)));
  gy = 0.5 * (sampleVolume@V@(p + vec3(0.0, h.y, 0.0)) - sampleVolume@V@(p - vec3(0.0, h.y, 0.0)));
  gz = 0.5 * (sampleVolume@V@(p + vec3(0.0, 0.0, h.z)) - sampleVolume@V@(p - vec3(0.0, 0.0, h.z)));
}
#endif

// Row of component c in the tables.
float tableRow@V@(int c)
{
#ifdef DOVR_INDEPENDENT_@V@
  return (float(c) + 0.5) / float(DOVR_COMPONENTS_@V@);
#else
  return 0.5;
#endif
}

// Colour and opacity (per unit distance: the transfer functions' value) of
// class c (an independent component, or the one dependent sample) of the
// normalised sample s.
vec4 transferFunction@V@(vec4 s, int c)
{
#if defined(DOVR_INDEPENDENT_@V@) || DOVR_COMPONENTS_@V@ == 1
  return texture(colorOpacityTable@V@,
    vec2(s[c] * scalarToTable@V@.x + scalarToTable@V@.y, tableRow@V@(c)));
#elif DOVR_COMPONENTS_@V@ == 2
  // Colour from the first component, opacity from the second.
  return vec4(
    texture(colorOpacityTable@V@, vec2(s.x * scalarToTable@V@.x + scalarToTable@V@.y, 0.5)).rgb,
    texture(colorOpacityTable@V@, vec2(s.y * scalarToTable@V@.x + scalarToTable@V@.y, 0.5)).a);
#else
  // RGB given directly, opacity from the last component.
  return vec4(s.rgb,
    texture(colorOpacityTable@V@,
      vec2(s[DOVR_COMPONENTS_@V@ - 1] * scalarToTable@V@.x + scalarToTable@V@.y, 0.5)).a);
#endif
}

#if defined(DOVR_INDEPENDENT_@V@) && @V@ == 0
// The last sample classify0 took, per independent component: its colour, its
// shading gradient and its share of the sample's colour (colour = the sum of
// share * component colour). The shading lights each component apart, with
// its own gradient and Phong coefficients, and mixes the results by share.
vec4 classShares0 = vec4(1.0, 0.0, 0.0, 0.0);
vec3 classColors0[4];
vec3 classGradients0[4];
#endif

#if defined(DOVR_NORMAL_FROM_OPACITY) && defined(DOVR_GRADIENT)
// Central differences of class c's scalar opacity, in opacity per voxel
// along each index axis (vtkVolumeMapper::ComputeNormalFromOpacity).
vec3 opacityGradient@V@(vec3 p, int c)
{
  vec3 h = texelSize@V@;
  vec3 g;
  for (int a = 0; a < 3; ++a)
  {
    vec3 o = vec3(0.0);
    o[a] = h[a];
    g[a] = 0.5 * (transferFunction@V@(sampleVolume@V@(p + o), c).a -
      transferFunction@V@(sampleVolume@V@(p - o), c).a);
  }
  return finiteGradient(g);
}
#endif

// Colour and extinction (optical depth per world unit) of volume @V@ at
// frame texture position p; g gets the gradient that shades it, in the frame
// volume's index units (zero when none is computed).
vec4 classify@V@(vec3 p, out vec3 g)
{
  g = vec3(0.0);
#if defined(DOVR_MULTI) && !defined(DOVR_ALIGNED_VOLUMES)
  p = (frameToVolume@V@ * vec4(p, 1.0)).xyz;
  if (any(lessThan(p, volumeBoxMin@V@)) || any(greaterThan(p, volumeBoxMax@V@)))
  {
    return vec4(0.0);
  }
#endif
  vec4 s = sampleVolume@V@(p);
  if (any(isnan(s)))
  {
    return vec4(0.0); // NaN voxels (and what interpolates them) are empty
  }
#ifdef DOVR_LABEL_MAP_@V@
  float label = labelRow@V@(p);
#endif
  const int components = DOVR_COMPONENTS_@V@;
#if defined(DOVR_INDEPENDENT_@V@)
  const int classes = components;
#else
  const int classes = 1;
#endif
  // Colour and opacity per unit distance of each class (independent
  // component, or the one dependent sample).
  vec4 tf[4];
  bool visible = false;
#if defined(DOVR_INDEPENDENT_@V@) && @V@ == 0
  classShares0 = vec4(0.0);
#endif
  for (int c = 0; c < classes; ++c)
  {
    tf[c] = transferFunction@V@(s, c);
    visible = visible || tf[c].a > 0.0;
  }
#ifdef DOVR_TF2D_@V@
  visible = true; // the 2D function decides, with the gradient
#endif
#ifdef DOVR_LABEL_MAP_@V@
  visible = visible || label > 0.0; // the label's functions decide
#endif
  if (!visible)
  {
    return vec4(0.0);
  }
#ifdef DOVR_GRADIENT
  vec4 gx, gy, gz;
  indexGradients@V@(p, gx, gy, gz);
#endif
  float extinction = 0.0;
  vec3 color = vec3(0.0);
#ifdef DOVR_OPACITY_WEIGHTED_@V@
  // vtkGPUVolumeRayCastMapper's mixing, from each component's opacity over
  // one slice spacing a[c] and weight w[c]: opacity sum(a^2) / sum(w a),
  // opacity-weighted colour sum(w a colour) (docs/multivolume.md).
  float weightedSum = 0.0;
  float squareSum = 0.0;
#endif
  for (int c = 0; c < classes; ++c)
  {
    vec3 gc = vec3(0.0);
#ifdef DOVR_GRADIENT
    // A dependent sample is lit by its opacity component's gradient.
    int k = classes > 1 ? c : components - 1;
    gc = finiteGradient(vec3(gx[k], gy[k], gz[k]));
#endif
#ifdef DOVR_TF2D_@V@
    tf[c] = texture(transfer2D@V@, vec2(s.x * transfer2DMapping@V@.x + transfer2DMapping@V@.y,
      length(gc) * transfer2DMapping@V@.z + transfer2DMapping@V@.w));
#endif
#ifdef DOVR_GRADIENT_OPACITY_@V@
    float magnitude = length(gradientToWorld@V@ * gc);
    tf[c].a *= texture(gradientOpacityTable@V@,
      vec2(magnitude * gradientToTableScale@V@[c] + gradientToTableShift@V@[c], tableRow@V@(c))).r;
#endif
#if defined(DOVR_NORMAL_FROM_OPACITY) && !defined(DOVR_TF2D_@V@)
    gc = opacityGradient@V@(p, c); // shading only: the classification above took the scalars'
#endif
#ifdef DOVR_OPACITY_WEIGHTED_@V@
    float w = classWeight@V@[c];
    float e = 0.0;
    if (w > 0.0)
    {
      float a = oneMinusExp(opticalDepth(tf[c].a) * (extinctionScale@V@[c] / w) * sliceSpacing);
      weightedSum += w * a;
      squareSum += a * a;
      e = w * a; // the component's weight in the colour, normalised below
    }
#else
    float e = opticalDepth(tf[c].a) * extinctionScale@V@[c];
#ifdef DOVR_LABEL_MAP_@V@
    if (label > 0.0)
    {
      vec4 labelled = labelClassify@V@(label, s.x, gc, vec4(tf[c].rgb, e));
      tf[c].rgb = labelled.rgb;
      e = labelled.a;
    }
#endif
    extinction += e;
#endif
    color += e * tf[c].rgb;
    g += e * gc;
#if defined(DOVR_INDEPENDENT_@V@) && @V@ == 0
    classShares0[c] = e;
    classColors0[c] = tf[c].rgb;
    classGradients0[c] = gc;
#endif
  }
#ifdef DOVR_OPACITY_WEIGHTED_@V@
  float alpha = weightedSum > 0.0 ? min(squareSum / weightedSum, 0.999999) : 0.0;
  // The colour is sum(w a colour) / alpha, brighter than any component where
  // they overlap, as VTK's.
  float norm = alpha;
  extinction = opticalDepth(alpha) / sliceSpacing;
  float gradientNorm = weightedSum;
#else
  float norm = extinction;
  float gradientNorm = extinction;
#endif
#if defined(DOVR_INDEPENDENT_@V@) && @V@ == 0
  classShares0 = norm > 0.0 ? classShares0 / norm : vec4(1.0, 0.0, 0.0, 0.0);
#endif
  if (extinction <= 0.0 || norm <= 0.0)
  {
    g = vec3(0.0);
    return vec4(0.0);
  }
  // Colour mixed by the shares; the normal of what weighs most.
  color /= norm;
  g /= gradientNorm;
#if defined(DOVR_MULTI) && @V@ > 0
  g = gradientToFrame@V@ * g;
#endif
  return vec4(color, extinction);
}

#ifdef DOVR_PREINTEGRATED_@V@
uniform sampler2D preintegratedTable@V@; // (front, back scalar): mean extinction * colour, mean extinction
uniform vec2 scalarToPreintegrated@V@;   // either axis: s * x + y

// The normalised scalar at frame position p (NaN where the voxels are).
float scalar@V@(vec3 p)
{
  return sampleVolume@V@(p).r;
}

// Colour and extinction of a slab whose scalar runs linearly from sf at its
// front to sb at its back (Engel, Kraus and Ertl 2001): the means over the
// scalars it crosses, so a thin layer between two samples is not missed.
vec4 classifySlab@V@(float sf, float sb)
{
  if (isnan(sf) || isnan(sb))
  {
    return vec4(0.0);
  }
  vec4 tf = texture(preintegratedTable@V@,
    vec2(sf, sb) * scalarToPreintegrated@V@.x + scalarToPreintegrated@V@.y);
  return tf.a > 0.0 ? vec4(tf.rgb / tf.a, tf.a * extinctionScale@V@.x) : vec4(0.0);
}

#ifdef DOVR_GRADIENT
// The shading gradient at p, in index units.
vec3 shadingGradient@V@(vec3 p)
{
#ifdef DOVR_NORMAL_FROM_OPACITY
  return opacityGradient@V@(p, 0);
#else
  vec4 gx, gy, gz;
  indexGradients@V@(p, gx, gy, gz);
  return finiteGradient(vec3(gx.x, gy.x, gz.x));
#endif
}
#endif
#endif
