#include "dovrPresets.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dovr
{
namespace
{
// Phong coefficients used by every preset when shading is on.
void SetDefaultLighting(TransferFunction& tf)
{
  tf.Shade = false;
  tf.Ambient = 0.2;
  tf.Diffuse = 0.8;
  tf.Specular = 0.2;
  tf.SpecularPower = 15.0;
}

// Strict number parsing: the whole token, finite.
bool ParseNumber(const std::string& token, double& value)
{
  if (token.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(token.c_str(), &end);
  return errno == 0 && end == token.c_str() + token.size() && std::isfinite(value);
}
} // namespace

//------------------------------------------------------------------------------
const std::vector<std::string>& PresetNames()
{
  static const std::vector<std::string> names = { "ct-skin", "ct-bone", "mri" };
  return names;
}

//------------------------------------------------------------------------------
std::string DefaultPresetName(const double scalarRange[2])
{
  return scalarRange[0] < -500.0 ? "ct-skin" : "mri";
}

//------------------------------------------------------------------------------
TransferFunction MakePreset(const std::string& name, const double scalarRange[2])
{
  TransferFunction tf;
  SetDefaultLighting(tf);
  if (name == "ct-skin")
  {
    // A thin, semi-transparent skin shell (the air/skin partial-volume band),
    // soft tissue left clear, opaque bone underneath.
    tf.Color = { { -1024.0, 0.0, 0.0, 0.0 }, { -600.0, 0.80, 0.55, 0.42 },
      { -300.0, 0.93, 0.70, 0.58 }, { 100.0, 0.90, 0.62, 0.52 }, { 250.0, 0.95, 0.88, 0.75 },
      { 1000.0, 1.0, 0.98, 0.92 }, { 3000.0, 1.0, 1.0, 1.0 } };
    tf.Opacity = { { -1024.0, 0.0 }, { -700.0, 0.0 }, { -500.0, 0.3 }, { -200.0, 0.3 },
      { -80.0, 0.0 }, { 180.0, 0.0 }, { 400.0, 0.6 }, { 1200.0, 0.9 }, { 3000.0, 0.95 } };
  }
  else if (name == "ct-bone")
  {
    tf.Color = { { -1024.0, 0.0, 0.0, 0.0 }, { 150.0, 0.75, 0.55, 0.40 },
      { 400.0, 0.95, 0.88, 0.75 }, { 1000.0, 1.0, 0.98, 0.92 }, { 3000.0, 1.0, 1.0, 1.0 } };
    tf.Opacity = { { -1024.0, 0.0 }, { 150.0, 0.0 }, { 350.0, 0.5 }, { 1000.0, 0.9 },
      { 3000.0, 0.95 } };
  }
  else // mri: relative to the scalar range
  {
    const double lo = scalarRange[0];
    const double span = scalarRange[1] > scalarRange[0] ? scalarRange[1] - scalarRange[0] : 1.0;
    auto at = [lo, span](double f) { return lo + f * span; };
    tf.Color = { { at(0.0), 0.0, 0.0, 0.0 }, { at(0.15), 0.55, 0.35, 0.30 },
      { at(0.4), 0.90, 0.75, 0.65 }, { at(0.7), 1.0, 0.95, 0.90 }, { at(1.0), 1.0, 1.0, 1.0 } };
    tf.Opacity = { { at(0.0), 0.0 }, { at(0.1), 0.0 }, { at(0.3), 0.05 }, { at(0.6), 0.3 },
      { at(1.0), 0.6 } };
  }
  return tf;
}

//------------------------------------------------------------------------------
bool ReadTransferFunctionFile(const std::string& path, TransferFunction& tf, std::string& error)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    error = path +
      (std::filesystem::exists(path, ec) ? ": not a regular file"
                                         : ": no such transfer-function file");
    return false;
  }
  std::ifstream in(path);
  if (!in)
  {
    error = path + ": cannot open the transfer-function file";
    return false;
  }
  return ParseTransferFunction(in, path, tf, error);
}

//------------------------------------------------------------------------------
bool ParseTransferFunction(
  std::istream& in, const std::string& path, TransferFunction& tf, std::string& error)
{
  TransferFunction parsed;
  std::string line;
  int lineNumber = 0;
  int entries = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    auto fail = [&](const std::string& message)
    {
      error = path + ":" + std::to_string(lineNumber) + ": " + message;
      return false;
    };

    const auto hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    std::istringstream fields(line);
    std::string keyword;
    if (!(fields >> keyword))
    {
      continue; // blank or comment
    }
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;)
    {
      tokens.push_back(token);
    }
    static const char* const keywords[] = { "color", "opacity", "gradient", "unit-distance",
      "shade", "ambient", "diffuse", "specular", "specular-power" };
    if (std::find(std::begin(keywords), std::end(keywords), keyword) == std::end(keywords))
    {
      return fail("unknown keyword '" + keyword + "'");
    }
    if (keyword == "shade")
    {
      if (tokens.size() != 1 || (tokens[0] != "on" && tokens[0] != "off"))
      {
        return fail("'shade' takes on or off");
      }
      parsed.Shade = tokens[0] == "on";
      ++entries;
      continue;
    }
    std::vector<double> values;
    for (const auto& token : tokens)
    {
      double v = 0.0;
      if (!ParseNumber(token, v))
      {
        return fail("'" + token + "' is not a number");
      }
      values.push_back(v);
    }

    auto expect = [&](size_t n)
    {
      if (values.size() != n)
      {
        return fail("'" + keyword + "' takes " + std::to_string(n) + " number" +
          (n == 1 ? "" : "s") + ", got " + std::to_string(values.size()));
      }
      return true;
    };
    auto inUnit = [&](double v, const char* what)
    {
      if (v < 0.0 || v > 1.0)
      {
        return fail(std::string(what) + " must be in [0, 1]");
      }
      return true;
    };

    if (keyword == "color")
    {
      if (!expect(4) || !inUnit(values[1], "r") || !inUnit(values[2], "g") ||
        !inUnit(values[3], "b"))
      {
        return false;
      }
      parsed.Color.push_back({ values[0], values[1], values[2], values[3] });
    }
    else if (keyword == "opacity")
    {
      if (!expect(2) || !inUnit(values[1], "opacity"))
      {
        return false;
      }
      parsed.Opacity.push_back({ values[0], values[1] });
    }
    else if (keyword == "gradient")
    {
      if (!expect(2) || !inUnit(values[1], "opacity"))
      {
        return false;
      }
      if (values[0] < 0.0)
      {
        return fail("gradient magnitude must be >= 0");
      }
      parsed.Gradient.push_back({ values[0], values[1] });
    }
    else if (keyword == "unit-distance")
    {
      if (!expect(1))
      {
        return false;
      }
      if (values[0] <= 0.0)
      {
        return fail("unit-distance must be > 0");
      }
      parsed.UnitDistance = values[0];
    }
    else if (keyword == "ambient" || keyword == "diffuse" || keyword == "specular")
    {
      if (!expect(1) || !inUnit(values[0], keyword.c_str()))
      {
        return false;
      }
      (keyword == "ambient"      ? parsed.Ambient
          : keyword == "diffuse" ? parsed.Diffuse
                                 : parsed.Specular) = values[0];
    }
    else // specular-power
    {
      if (!expect(1))
      {
        return false;
      }
      if (values[0] < 0.0 || values[0] > 128.0)
      {
        return fail("specular-power must be in [0, 128]");
      }
      parsed.SpecularPower = values[0];
    }
    ++entries;
  }
  if (in.bad())
  {
    error = path + ": read error";
    return false;
  }
  if (entries == 0)
  {
    error = path + ": no entries";
    return false;
  }
  tf = parsed;
  return true;
}

//------------------------------------------------------------------------------
void LayerTransferFunction(TransferFunction& base, const TransferFunction& overrides)
{
  if (!overrides.Color.empty())
  {
    base.Color = overrides.Color;
  }
  if (!overrides.Opacity.empty())
  {
    base.Opacity = overrides.Opacity;
  }
  if (!overrides.Gradient.empty())
  {
    base.Gradient = overrides.Gradient;
  }
  auto layer = [](auto& to, const auto& from)
  {
    if (from)
    {
      to = from;
    }
  };
  layer(base.UnitDistance, overrides.UnitDistance);
  layer(base.Shade, overrides.Shade);
  layer(base.Ambient, overrides.Ambient);
  layer(base.Diffuse, overrides.Diffuse);
  layer(base.Specular, overrides.Specular);
  layer(base.SpecularPower, overrides.SpecularPower);
}

} // namespace dovr
