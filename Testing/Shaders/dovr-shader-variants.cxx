// Writes the GLSL of the mapper's shader variants to a folder, one .vert and
// one .frag per program, exactly as vtkDOShaderPrograms compiles them, for a
// validator (TestShaderVariants.sh runs glslangValidator on each). No OpenGL.
//
// The variants: every value of every feature on its own (over a base with
// everything off and one with everything on), every combination of what the
// generated ladders repeat over (volumes, bricks, line directions, slices
// per update), every classification of one volume, and a fixed-seed random
// sample of whole feature sets.
//
// Usage: dovr-shader-variants OUTPUT_DIR
#include "vtkDOLimits.h"
#include "vtkDOShaderSource.h"

#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
using Features = vtkDOShaderSource::SliceFeatures;
using Volume = vtkDOShaderSource::VolumeFeatures;

struct Writer
{
  std::string Folder;
  std::set<std::string> Seen;
  std::map<std::string, std::string> Keys; // the cache's key -> the source
  int Refused = 0;
  int KeyClashes = 0;

  bool Write(const std::string& name, const vtkDOShaderSource::Program& program)
  {
    if (!program.Error.empty())
    {
      ++this->Refused;
      return true;
    }
    if (!this->Seen.insert(program.Fragment).second)
    {
      return true;
    }
    const std::string base = this->Folder + "/" + name + "-" + std::to_string(this->Seen.size());
    std::ofstream vert(base + ".vert"), frag(base + ".frag");
    vert << program.Vertex;
    frag << program.Fragment;
    return vert.good() && frag.good();
  }

  // The program's source; the program cache finds it by the request's key
  // alone, so one key must never stand for two sources.
  vtkDOShaderSource::Program Build(const vtkDOShaderSource::Request& request)
  {
    vtkDOShaderSource::Program program = vtkDOShaderSource::Build(request);
    if (program.Error.empty())
    {
      auto known = this->Keys.emplace(request.Key, program.Fragment);
      this->KeyClashes += known.first->second != program.Fragment ? 1 : 0;
    }
    return program;
  }

  // The programs a frame with these features can bind.
  bool Add(const Features& f)
  {
    Features test = f;
    test.OpenRayTest = true;
    bool ok = this->Write("eye", this->Build(vtkDOShaderSource::EyeRequest(f)));
    if (f.Blend == vtkDOLimits::CompositeBlend || f.Blend == vtkDOLimits::IsoSurfaceBlend)
    {
      ok = ok && this->Write("openray", this->Build(vtkDOShaderSource::EyeRequest(test)));
    }
    if (f.Occlusion)
    {
      ok = ok && this->Write("occlusion", this->Build(vtkDOShaderSource::OcclusionRequest(f)));
    }
    if (f.ShadowingLights > 0)
    {
      ok = ok && this->Write("light", this->Build(vtkDOShaderSource::LightRequest(f, 8)));
    }
    return ok;
  }
};

// Every valid classification of one volume.
std::vector<Volume> Classifications()
{
  std::vector<Volume> all;
  for (int components = 1; components <= 4; ++components)
  {
    for (int bits = 0; bits < 8; ++bits)
    {
      Volume v;
      v.Components = components;
      v.Independent = (bits & 1) != 0;
      v.OpacityWeighted = v.Independent; // the default mixing
      v.GradientOpacity = (bits & 2) != 0;
      v.TransferFunction2D = (bits & 4) != 0;
      // What the mapper refuses or never asks for.
      if ((v.Independent && components == 1) || (v.TransferFunction2D && components != 1) ||
        (v.TransferFunction2D && v.GradientOpacity) || (!v.Independent && components == 3))
      {
        continue;
      }
      all.push_back(v);
    }
  }
  return all;
}

// Slices per update the draw buffers allow with `directions` lines (0: disk).
int MostStride(int directions)
{
  const int targets = directions > 0 ? directions / vtkDOLimits::LineDirectionsPerTarget : 1;
  return std::min(7, vtkDOLimits::MaximumNumberOfDrawBuffers - targets);
}

Features Base(bool on)
{
  Features f;
  f.Occlusion = true;
  f.KernelTaps = on ? 64 : 1;
  f.OcclusionStride = on ? 4 : 1;
  f.LineDirections = 0;
  f.PrefilteredExtinction = on;
  f.Shade = on;
  f.PositionalLights = on;
  f.NormalFromOpacity = on;
  f.ClipPlanes = on ? vtkDOLimits::MaximumNumberOfClippingPlanes : 0;
  f.Cropping = on;
  f.EmptySpaceSkipping = on;
  f.Bricks = on ? vtkDOLimits::MaximumNumberOfBricks : 1;
  Volume v;
  v.Components = on ? 4 : 1;
  v.Independent = on;
  v.OpacityWeighted = on;
  v.GradientOpacity = on;
  f.Volumes = { v };
  return f;
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: dovr-shader-variants OUTPUT_DIR\n";
    return 2;
  }
  Writer out{ argv[1], {}, {}, 0, 0 };
  bool ok = true;
  const std::vector<Volume> classes = Classifications();

  // One feature at a time over both bases.
  for (bool on : { false, true })
  {
    const Features base = Base(on);
    ok = ok && out.Add(base);
    for (int taps : { 1, 2, 3, 4, 8, 16, 32, 63, 64 })
    {
      Features f = base;
      f.KernelTaps = taps;
      ok = ok && out.Add(f);
    }
    for (int planes = 0; planes <= vtkDOLimits::MaximumNumberOfClippingPlanes; ++planes)
    {
      Features f = base;
      f.ClipPlanes = planes;
      ok = ok && out.Add(f);
    }
    for (int b = 1; b <= vtkDOLimits::MaximumNumberOfBricks; ++b)
    {
      Features f = base;
      f.Bricks = b;
      ok = ok && out.Add(f);
    }
    for (const Volume& v : classes)
    {
      Features f = base;
      f.Volumes = { v };
      ok = ok && out.Add(f);
    }
    for (int bit = 0; bit < 9; ++bit)
    {
      Features f = base;
      bool* flags[] = { &f.Occlusion, &f.PrefilteredExtinction, &f.Shade, &f.Cropping,
        &f.EmptySpaceSkipping, &f.ViewOcclusion, &f.PositionalLights, &f.NormalFromOpacity,
        &f.Volumes.front().OpacityWeighted };
      *flags[bit] = !*flags[bit];
      if (!f.Occlusion)
      {
        f.ViewOcclusion = true;
      }
      ok = ok && out.Add(f);
    }
    // The near field, and pre-integrated slabs (one volume of one component,
    // a 1D function, no gradient opacity) with what they meet.
    for (int near : { 4, 16 })
    {
      Features f = base;
      f.NearField = near;
      ok = ok && out.Add(f);
    }
    for (int bits = 0; bits < 32; ++bits)
    {
      Features f = base;
      Volume v;
      v.Preintegrated = true;
      f.Volumes = { v };
      f.NearField = (bits & 1) ? 8 : 0;
      f.Shade = (bits & 2) != 0;
      f.PrefilteredExtinction = (bits & 4) != 0;
      f.LineDirections = (bits & 8) ? 8 : 0;
      f.OcclusionStride = std::min(f.OcclusionStride, MostStride(f.LineDirections));
      f.Occlusion = (bits & 16) == 0;
      f.ViewOcclusion = !f.Occlusion;
      ok = ok && out.Add(f);
    }
  }

  // The ladders: volumes x bricks x occlusion layout.
  for (int volumes = 1; volumes <= vtkDOLimits::MaximumNumberOfVolumes; ++volumes)
  {
    for (int bricks : { 1, 2, vtkDOLimits::MaximumNumberOfBricks })
    {
      for (int directions = 0; directions <= vtkDOLimits::MaximumNumberOfLineDirections;
           directions += vtkDOLimits::LineDirectionsPerTarget)
      {
        for (int stride = 1; stride <= MostStride(directions); ++stride)
        {
          for (bool aligned : { false, true })
          {
            Features f = Base(volumes % 2 == 0);
            f.Volumes = std::vector<Volume>(volumes, classes[(volumes * 7) % classes.size()]);
            f.AlignedVolumes = aligned && volumes > 1;
            f.Bricks = bricks;
            f.LineDirections = directions;
            f.OcclusionStride = stride;
            ok = ok && out.Add(f);
          }
        }
      }
    }
  }

  // The other blend modes: one volume of each 1D classification, no
  // occlusion, with what else an eye pass can meet.
  for (int blend = vtkDOLimits::MaximumIntensityBlend; blend <= vtkDOLimits::SliceBlend; ++blend)
  {
    for (const Volume& v : classes)
    {
      if (v.TransferFunction2D ||
        (blend == vtkDOLimits::IsoSurfaceBlend && v.Components > 1 && !v.Independent))
      {
        continue; // refused by the mapper
      }
      for (int bits = 0; bits < 4; ++bits)
      {
        Features f = Base((bits & 1) != 0);
        f.Occlusion = f.ViewOcclusion = false;
        f.PrefilteredExtinction = false;
        f.NearField = 0;
        f.Volumes = { v };
        f.Volumes.front().GradientOpacity = false;
        f.Blend = blend;
        f.IsoValues = (bits & 2) ? vtkDOLimits::MaximumNumberOfIsoValues : 1;
        f.EmptySpaceSkipping = (bits & 2) != 0;
        ok = ok && out.Add(f);
      }
    }
  }
  // Isosurfaces with occlusion: disk blur and straight lines, a cone of 0.
  for (int bits = 0; bits < 16; ++bits)
  {
    Features f = Base((bits & 1) != 0);
    f.PrefilteredExtinction = false;
    f.Volumes.front().GradientOpacity = false;
    f.Blend = vtkDOLimits::IsoSurfaceBlend;
    f.IsoValues = (bits & 2) ? 3 : 1;
    f.LineDirections = (bits & 4) ? 8 : 0;
    f.OcclusionStride = std::min(f.OcclusionStride, MostStride(f.LineDirections));
    f.Occlusion = (bits & 8) == 0;
    f.ViewOcclusion = !f.Occlusion;
    ok = ok && out.Add(f);
  }

  // RenderToImage's first-hit output in every blend mode, with the eye
  // pass's occlusion variants, near field and pre-integration.
  for (int blend = vtkDOLimits::CompositeBlend; blend <= vtkDOLimits::SliceBlend; ++blend)
  {
    for (int bits = 0; bits < 8; ++bits)
    {
      const bool composite = blend == vtkDOLimits::CompositeBlend;
      const bool occludes = composite || blend == vtkDOLimits::IsoSurfaceBlend;
      Features f = Base((bits & 1) != 0);
      f.FirstHit = true;
      f.Blend = blend;
      f.IsoValues = blend == vtkDOLimits::IsoSurfaceBlend ? 3 : 0;
      f.Volumes.front().GradientOpacity = f.Volumes.front().GradientOpacity && composite;
      f.Occlusion = occludes && (bits & 2) == 0;
      f.ViewOcclusion = occludes && !f.Occlusion && (bits & 4) != 0;
      f.PrefilteredExtinction = f.PrefilteredExtinction && composite && f.Occlusion;
      f.NearField = composite && f.Occlusion && (bits & 4) != 0 ? f.OcclusionStride : 0;
      f.Volumes.front().Preintegrated = composite && (bits & 5) == 4; // one plain component
      f.CastingLights = f.Occlusion && (bits & 1) != 0;               // with a light's volume
      f.ShadowingLights = f.CastingLights ? 1 : 0;
      ok = ok && out.Add(f);
    }
  }

  // A fixed-seed sample of whole feature sets.
  std::mt19937 random(20261218);
  auto chance = [&random]() { return std::uniform_int_distribution<int>(0, 1)(random) == 1; };
  auto pick = [&random](int lo, int hi)
  { return std::uniform_int_distribution<int>(lo, hi)(random); };
  for (int i = 0; i < 400; ++i)
  {
    Features f;
    f.Occlusion = chance();
    f.ViewOcclusion = !f.Occlusion && chance();
    f.LineDirections = chance() ? vtkDOLimits::LineDirectionsPerTarget * pick(1, 4) : 0;
    f.KernelTaps = pick(1, 64);
    f.OcclusionStride = pick(1, MostStride(f.LineDirections));
    f.PrefilteredExtinction = chance();
    f.Shade = chance();
    f.PositionalLights = chance();
    f.NormalFromOpacity = chance();
    f.ClipPlanes = pick(0, vtkDOLimits::MaximumNumberOfClippingPlanes);
    f.Cropping = chance();
    f.EmptySpaceSkipping = chance();
    f.Volumes.clear();
    const int volumes = pick(1, vtkDOLimits::MaximumNumberOfVolumes);
    for (int v = 0; v < volumes; ++v)
    {
      f.Volumes.push_back(classes[pick(0, static_cast<int>(classes.size()) - 1)]);
      f.Volumes.back().OpacityWeighted = f.Volumes.back().Independent && chance();
    }
    f.AlignedVolumes = volumes > 1 && chance();
    f.Bricks = chance() ? 1 : pick(1, vtkDOLimits::MaximumNumberOfBricks);
    f.NearField = chance() ? pick(1, 4) * f.OcclusionStride : 0;
    // Occlusion toward lights: volumes of their own (0 to 4), or only the
    // casting lights' colours.
    f.CastingLights = (f.Occlusion || f.ViewOcclusion) && chance();
    f.ShadowingLights =
      f.CastingLights && chance() ? pick(1, vtkDOLimits::MaximumNumberOfShadowingLights) : 0;
    Volume& first = f.Volumes.front();
    first.Preintegrated = volumes == 1 && first.Components == 1 && !first.GradientOpacity &&
      !first.TransferFunction2D && chance();
    ok = ok && out.Add(f);
  }

  if (!ok)
  {
    std::cerr << "dovr-shader-variants: error: could not write to " << out.Folder << "\n";
    return 1;
  }
  if (out.Refused > 0)
  {
    std::cerr << "dovr-shader-variants: error: " << out.Refused
              << " feature sets the mapper can ask for were refused\n";
    return 1;
  }
  if (out.KeyClashes > 0 || out.Keys.size() != out.Seen.size())
  {
    std::cerr << "dovr-shader-variants: error: " << out.KeyClashes << " cache keys stand for "
              << "more than one source (" << out.Keys.size() << " keys, " << out.Seen.size()
              << " sources)\n";
    return 1;
  }
  std::cout << out.Seen.size() << " programs written to " << out.Folder
            << " (as many cache keys)\n";
  return 0;
}
