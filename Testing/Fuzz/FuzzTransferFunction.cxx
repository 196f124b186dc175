// libFuzzer target: the transfer-function file parser (docs/tf-format.md).
// Whatever the text, ParseTransferFunction returns; a refusal is one line, and
// what it accepts is in the documented ranges.
#include "dovrPresets.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

namespace
{
bool InUnit(double v)
{
  return v >= 0.0 && v <= 1.0;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  dovr::TransferFunction tf;
  std::string error;
  if (!dovr::ParseTransferFunction(in, "fuzz.tf", tf, error))
  {
    if (error.empty() || error.find('\n') != std::string::npos)
    {
      __builtin_trap();
    }
    return 0;
  }
  bool good = !tf.Color.empty() || !tf.Opacity.empty() || !tf.Gradient.empty() || tf.UnitDistance ||
    tf.Shade || tf.Ambient || tf.Diffuse || tf.Specular || tf.SpecularPower;
  for (const auto& p : tf.Color)
  {
    good = good && std::isfinite(p[0]) && InUnit(p[1]) && InUnit(p[2]) && InUnit(p[3]);
  }
  for (const auto& p : tf.Opacity)
  {
    good = good && std::isfinite(p[0]) && InUnit(p[1]);
  }
  for (const auto& p : tf.Gradient)
  {
    good = good && std::isfinite(p[0]) && p[0] >= 0.0 && InUnit(p[1]);
  }
  good = good && (!tf.UnitDistance || (*tf.UnitDistance > 0.0 && std::isfinite(*tf.UnitDistance)));
  good = good && (!tf.Ambient || InUnit(*tf.Ambient)) && (!tf.Diffuse || InUnit(*tf.Diffuse)) &&
    (!tf.Specular || InUnit(*tf.Specular)) &&
    (!tf.SpecularPower || (*tf.SpecularPower >= 0.0 && *tf.SpecularPower <= 128.0));
  if (!good)
  {
    __builtin_trap();
  }
  // Layering over a preset keeps the preset's parts the file leaves out.
  const double range[2] = { -1024.0, 3000.0 };
  dovr::TransferFunction layered = dovr::MakePreset("ct-skin", range);
  dovr::LayerTransferFunction(layered, tf);
  if (layered.Color.empty() || layered.Opacity.empty())
  {
    __builtin_trap();
  }
  return 0;
}
