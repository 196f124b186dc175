#include "vtkDODistributedOcclusion.h"

#include "vtkDOOcclusionBuffers.h"
#include "vtkDOTextures.h"
#include "vtkLogger.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

vtkStandardNewMacro(vtkDODistributedOcclusion);

namespace
{
constexpr int FactsLength = 14; // valid, LOD, extent (6), bounds (6)
// valid, x0, y0, width, height, directions, origin (2), scale (2), footprint
// (4), near and far depth of the piece's slices; then per direction its shift
// at the last update and at the first (x, y), then the states.
constexpr int HeaderLength = 16;

glm::dmat4 RowMajor(const double m[16])
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m[4 * r + c];
    }
  }
  return g;
}
}

vtkDODistributedOcclusion::vtkDODistributedOcclusion()
{
  for (int t = 0; t < vtkDOLimits::MaximumNumberOfLineTargets; ++t)
  {
    this->IncomingPointers[t] = this->Incoming[t];
  }
}

vtkDODistributedOcclusion::~vtkDODistributedOcclusion() = default;

void vtkDODistributedOcclusion::SetController(vtkMultiProcessController* controller)
{
  if (this->Controller != controller)
  {
    this->Controller = controller;
    this->Modified();
  }
}

bool vtkDODistributedOcclusion::IsActive() const
{
  return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
}

void vtkDODistributedOcclusion::BeginFrame()
{
  this->Stage = 0;
  this->BytesSent = this->BytesReceived = 0.0;
  this->Messages = 0;
  this->ExchangeSeconds = 0.0;
  this->CommunicationSeconds = 0.0;
  this->PiecesInFront = 0;
}

bool vtkDODistributedOcclusion::ShareFacts(const Facts& local)
{
  const auto start = std::chrono::steady_clock::now();
  this->Stage = 1;
  const int processes = this->Controller->GetNumberOfProcesses();
  double mine[FactsLength] = { local.Valid ? 1.0 : 0.0, local.LODFactor };
  for (int i = 0; i < 6; ++i)
  {
    mine[2 + i] = local.Extent[i];
    mine[8 + i] = local.Bounds[i];
  }
  std::vector<double> all(static_cast<size_t>(FactsLength) * processes);
  const bool ok = this->Controller->AllGather(mine, all.data(), FactsLength) != 0;
  this->CommunicationSeconds +=
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->Messages += processes - 1;
  this->BytesSent += sizeof(mine);
  this->BytesReceived += sizeof(mine) * (processes - 1.0);
  this->All.assign(processes, Facts());
  this->LODFactor = local.LODFactor;
  for (int p = 0; ok && p < processes; ++p)
  {
    const double* f = all.data() + static_cast<size_t>(FactsLength) * p;
    Facts& facts = this->All[p];
    facts.Valid = f[0] != 0.0;
    facts.LODFactor = f[1];
    for (int i = 0; i < 6; ++i)
    {
      facts.Extent[i] = static_cast<int>(f[2 + i]);
      facts.Bounds[i] = f[8 + i];
    }
    if (facts.Valid)
    {
      this->LODFactor = std::max(this->LODFactor, facts.LODFactor);
    }
  }
  this->ExchangeSeconds +=
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!ok)
  {
    vtkErrorMacro("Could not share the frame with the other processes.");
  }
  return ok;
}

bool vtkDODistributedOcclusion::GetJointBounds(double bounds[6]) const
{
  bool any = false;
  for (const Facts& f : this->All)
  {
    if (!f.Valid)
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = any ? std::min(bounds[2 * a], f.Bounds[2 * a]) : f.Bounds[2 * a];
      bounds[2 * a + 1] =
        any ? std::max(bounds[2 * a + 1], f.Bounds[2 * a + 1]) : f.Bounds[2 * a + 1];
    }
    any = true;
  }
  return any;
}

bool vtkDODistributedOcclusion::Separation(
  const int self[6], const int other[6], const View& view, double normal[3], double& faceDepth)
{
  const glm::dmat4 toEye = RowMajor(view.IndexToEye);
  const glm::dmat3 normalToEye = glm::transpose(glm::inverse(glm::dmat3(toEye)));
  for (int a = 0; a < 3; ++a)
  {
    double side = 0.0;
    if (other[2 * a + 1] <= self[2 * a])
    {
      side = -1.0;
    }
    else if (other[2 * a] >= self[2 * a + 1])
    {
      side = 1.0;
    }
    else
    {
      continue;
    }
    glm::dvec3 face(
      0.5 * (self[0] + self[1]), 0.5 * (self[2] + self[3]), 0.5 * (self[4] + self[5]));
    face[a] = side > 0.0 ? self[2 * a + 1] : self[2 * a];
    const glm::dvec4 eye = toEye * glm::dvec4(face, 1.0);
    faceDepth = -eye.z / eye.w;
    glm::dvec3 n(0.0);
    n[a] = side;
    n = normalToEye * n;
    normal[0] = n.x;
    normal[1] = n.y;
    normal[2] = n.z;
    return true;
  }
  return false;
}

bool vtkDODistributedOcclusion::LineTest(const double normal[3], double faceDepth, const View& view,
  double lx, double ly, double& g0, double& gm, double& gn)
{
  // Toward the viewer a line of lateral offset l at screen position u (eye x,
  // y over the depth) runs along (l - u, 1) per unit depth; with a parallel
  // projection along (l, 1). u is taken where the line meets the depth of
  // the face: the lines drift by l ln(reference / depth).
  const bool perspective = !view.Parallel && faceDepth > 0.0 && view.ReferenceDepth > 0.0;
  g0 = lx * normal[0] + ly * normal[1] + normal[2];
  gm = gn = 0.0;
  if (perspective)
  {
    const double drift = std::log(view.ReferenceDepth / faceDepth);
    const double ux = view.Origin[0] + 0.5 * view.Scale[0] + lx * drift;
    const double uy = view.Origin[1] + 0.5 * view.Scale[1] + ly * drift;
    g0 -= ux * normal[0] + uy * normal[1];
    gm = -view.Scale[0] * normal[0];
    gn = -view.Scale[1] * normal[1];
  }
  return perspective;
}

bool vtkDODistributedOcclusion::NeededBehind(const View& view, int width, int height) const
{
  const int self = this->Controller->GetLocalProcessId();
  if (self >= static_cast<int>(this->All.size()))
  {
    return true;
  }
  for (int p = 0; p < static_cast<int>(this->All.size()); ++p)
  {
    double normal[3], faceDepth = 0.0;
    if (p == self || !this->All[p].Valid ||
      !Separation(this->All[p].Extent, this->All[self].Extent, view, normal, faceDepth))
    {
      continue;
    }
    for (size_t k = 0; 2 * k + 1 < view.Lateral.size(); ++k)
    {
      double g0, gm, gn;
      LineTest(normal, faceDepth, view, view.Lateral[2 * k], view.Lateral[2 * k + 1], g0, gm, gn);
      // Linear over the screen: largest at a corner of the buffer.
      const double most = g0 + std::max(0.0, gm * width) + std::max(0.0, gn * height);
      if (most > 0.0)
      {
        return true;
      }
    }
  }
  return false;
}

bool vtkDODistributedOcclusion::SendAndReceive(const std::vector<float>& mine,
  std::vector<float>& all, std::vector<vtkIdType>& lengths, std::vector<vtkIdType>& offsets)
{
  const auto start = std::chrono::steady_clock::now();
  const int processes = this->Controller->GetNumberOfProcesses();
  const vtkIdType length = static_cast<vtkIdType>(mine.size());
  lengths.assign(processes, 0);
  offsets.assign(processes, 0);
  if (!this->Controller->AllGather(&length, lengths.data(), 1))
  {
    return false;
  }
  vtkIdType total = 0;
  for (int p = 0; p < processes; ++p)
  {
    offsets[p] = total;
    total += lengths[p];
  }
  all.resize(static_cast<size_t>(total));
  const bool ok = this->Controller->AllGatherV(
                    mine.data(), all.data(), length, lengths.data(), offsets.data()) != 0;
  this->Messages += 2 * (processes - 1);
  this->BytesSent += sizeof(float) * static_cast<double>(length) + sizeof(vtkIdType);
  this->BytesReceived +=
    sizeof(float) * static_cast<double>(total - length) + sizeof(vtkIdType) * (processes - 1.0);
  this->CommunicationSeconds +=
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return ok;
}

bool vtkDODistributedOcclusion::ExchangeLines(vtkOpenGLRenderWindow* context,
  vtkDOOcclusionBuffers* buffers, int stateSet, bool written, const std::array<int, 4>& rect,
  const std::vector<double>& shifts, const View& view)
{
  const auto start = std::chrono::steady_clock::now();
  this->Stage = 2;
  const int directions = static_cast<int>(view.Lateral.size() / 2);
  const int targets = directions / vtkDOLimits::LineDirectionsPerTarget;
  const int width = buffers->GetOcclusionWidth();
  const int height = buffers->GetOcclusionHeight();

  // This piece's line states, 1 - T_k, over its rectangle.
  std::vector<float> mine(HeaderLength, 0.0f);
  if (written && rect[2] > 0 && rect[3] > 0 && static_cast<int>(shifts.size()) == 2 * directions)
  {
    mine = { 1.0f, float(rect[0]), float(rect[1]), float(rect[2]), float(rect[3]),
      float(directions), float(view.Origin[0]), float(view.Origin[1]), float(view.Scale[0]),
      float(view.Scale[1]), float(this->Footprint[0]), float(this->Footprint[1]),
      float(this->Footprint[2]), float(this->Footprint[3]), float(view.NearDepth),
      float(view.FarDepth) };
    for (double s : shifts)
    {
      mine.push_back(static_cast<float>(s));
    }
    const bool drifts = static_cast<int>(this->FootprintShifts.size()) == 2 * directions;
    for (int k = 0; k < 2 * directions; ++k)
    {
      mine.push_back(static_cast<float>(drifts ? this->FootprintShifts[k] : shifts[k]));
    }
    std::vector<float> rgba;
    for (int t = 0; t < targets; ++t)
    {
      buffers->ReadState(stateSet, t, rect, rgba);
      mine.insert(mine.end(), rgba.begin(), rgba.end());
    }
  }
  std::vector<float> all;
  std::vector<vtkIdType> lengths, offsets;
  const bool ok = this->SendAndReceive(mine, all, lengths, offsets);

  // F_k: the product over the pieces in front, per line (texel of the
  // reference update), four directions to a texel of each target.
  std::vector<float>& incoming = this->Factors; // kept: one allocation, not one a frame
  incoming.assign(static_cast<size_t>(4) * width * height * targets, 1.0f);
  const int self = this->Controller->GetLocalProcessId();
  const int processes = this->Controller->GetNumberOfProcesses();
  for (int p = 0; ok && p < processes; ++p)
  {
    const float* piece = all.data() + offsets[p];
    if (p == self || lengths[p] < HeaderLength || piece[0] == 0.0f ||
      static_cast<int>(piece[5]) != directions || p >= static_cast<int>(this->All.size()))
    {
      continue;
    }
    const int x0 = static_cast<int>(piece[1]), y0 = static_cast<int>(piece[2]);
    const int w = static_cast<int>(piece[3]), h = static_cast<int>(piece[4]);
    if (lengths[p] != HeaderLength + 4 * directions + static_cast<vtkIdType>(w) * h * directions)
    {
      continue;
    }
    const double origin[2] = { piece[6], piece[7] };
    const double scale[2] = { piece[8], piece[9] };
    if (!(scale[0] != 0.0 && scale[1] != 0.0))
    {
      continue;
    }
    // This process's texel coordinate t -> the piece's: t' = ta + tb t.
    const double ta[2] = { (view.Origin[0] - origin[0]) / scale[0],
      (view.Origin[1] - origin[1]) / scale[1] };
    const double tb[2] = { view.Scale[0] / scale[0], view.Scale[1] / scale[1] };
    const float* pieceShifts = piece + HeaderLength;
    const float* firstShifts = pieceShifts + 2 * directions;
    const float* states = firstShifts + 2 * directions;
    // The piece's lines hold its material only over its footprint swept by
    // their drift; beyond, a state is the spread of the sweep's bilinear
    // reads. Pieces wholly behind it (all their slices deeper) see that
    // spread in one process's sweep too, so it stays; pieces beside it see
    // it only partly (as deep as their samples), and not at all here.
    const bool besides = view.NearDepth < piece[15];
    double normal[3], faceDepth = 0.0;
    if (!Separation(this->All[self].Extent, this->All[p].Extent, view, normal, faceDepth))
    {
      continue; // overlapping pieces: the representation gathers those
    }
    bool counted = false;
    for (int k = 0; k < directions; ++k)
    {
      const double lx = view.Lateral[2 * k], ly = view.Lateral[2 * k + 1];
      double g0, gm, gn;
      const bool perspective = LineTest(normal, faceDepth, view, lx, ly, g0, gm, gn);
      if (!perspective && !(g0 > 0.0))
      {
        continue;
      }
      counted = true;
      const int t = k / 4, c = k % 4;
      const float* state = states + static_cast<size_t>(4) * w * h * t;
      const double sx = pieceShifts[2 * k], sy = pieceShifts[2 * k + 1];
      const double dx = sx - firstShifts[2 * k], dy = sy - firstShifts[2 * k + 1];
      // The swept footprint in the piece's texels (lines move by minus their
      // shift's growth, going deeper), relative to its rectangle.
      const double fx0 = piece[10] - std::max(0.0, dx) - x0;
      const double fx1 = piece[12] - std::min(0.0, dx) - x0;
      const double fy0 = piece[11] - std::max(0.0, dy) - y0;
      const double fy1 = piece[13] - std::min(0.0, dy) - y0;
      // Texel m of F is the line crossing the reference update at m + 1/2
      // (here), at t' = ta + tb (m + 1/2) in the piece's texels; its state
      // holds that line at t' - shift, texel index t' - shift - 1/2.
      // F's texels whose lines reach the piece's rectangle (one texel more around).
      auto texels = [](double a, double b, double from, double to, int size, int& first, int& last)
      {
        const double m0 = (from - a) / b - 0.5, m1 = (to - a) / b - 0.5;
        first = std::max(0, static_cast<int>(std::floor(std::min(m0, m1))) - 1);
        last = std::min(size - 1, static_cast<int>(std::ceil(std::max(m0, m1))) + 1);
      };
      int m0, m1, n0, n1;
      texels(ta[0], tb[0], x0 + sx, x0 + w + sx, width, m0, m1);
      texels(ta[1], tb[1], y0 + sy, y0 + h + sy, height, n0, n1);
      auto at = [&](int i, int j) -> double
      {
        if (i < 0 || j < 0 || i >= w || j >= h ||
          (besides && (i + 0.5 < fx0 || i + 0.5 > fx1 || j + 0.5 < fy0 || j + 0.5 > fy1)))
        {
          return 0.0;
        }
        return state[4 * (static_cast<size_t>(j) * w + i) + c];
      };
      for (int n = n0; n <= n1; ++n)
      {
        const double y = ta[1] + tb[1] * (n + 0.5) - sy - 0.5 - y0;
        const int j = static_cast<int>(std::floor(y));
        const double fy = y - j;
        for (int m = m0; m <= m1; ++m)
        {
          if (!(g0 + gm * m + gn * n > 0.0))
          {
            continue; // this line meets the piece behind, if at all
          }
          const double x = ta[0] + tb[0] * (m + 0.5) - sx - 0.5 - x0;
          const int i = static_cast<int>(std::floor(x));
          const double fx = x - i;
          const double occlusion = (1 - fy) * ((1 - fx) * at(i, j) + fx * at(i + 1, j)) +
            fy * ((1 - fx) * at(i, j + 1) + fx * at(i + 1, j + 1));
          float& f = incoming[4 * ((static_cast<size_t>(t) * height + n) * width + m) + c];
          f = static_cast<float>(f * (1.0 - occlusion));
        }
      }
    }
    this->PiecesInFront += counted ? 1 : 0;
  }
  if (!ok)
  {
    vtkErrorMacro("Could not exchange the occlusion with the other processes.");
  }

  bool uploaded = true;
  for (int t = 0; t < targets; ++t)
  {
    vtkTextureObject* texture = this->Incoming[t];
    if (texture->GetWidth() != static_cast<unsigned int>(width) ||
      texture->GetHeight() != static_cast<unsigned int>(height) || !texture->GetHandle() ||
      texture->GetContext() != context)
    {
      texture->ReleaseGraphicsResources(context);
      vtkDOTextures::SetSampling(texture, context, true);
      uploaded = texture->Create2DFromRaw(width, height, 4, VTK_FLOAT,
                   incoming.data() + static_cast<size_t>(4) * width * height * t) &&
        uploaded;
      vtkDOTextures::SendParameters(texture);
    }
    else
    {
      texture->Activate();
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_FLOAT,
        incoming.data() + static_cast<size_t>(4) * width * height * t);
      texture->Deactivate();
    }
  }
  this->ExchangeSeconds +=
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return ok && uploaded;
}

void vtkDODistributedOcclusion::Abstain()
{
  if (!this->IsActive())
  {
    return;
  }
  if (this->Stage < 1)
  {
    this->ShareFacts(Facts());
  }
  if (this->Stage < 2)
  {
    this->Stage = 2;
    std::vector<float> all, mine(HeaderLength, 0.0f);
    std::vector<vtkIdType> lengths, offsets;
    this->SendAndReceive(mine, all, lengths, offsets);
  }
}

void vtkDODistributedOcclusion::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& texture : this->Incoming)
  {
    texture->ReleaseGraphicsResources(window);
  }
}

void vtkDODistributedOcclusion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller.Get() << "\n";
  os << indent << "Processes: " << this->All.size() << "\n";
  os << indent << "LODFactor: " << this->LODFactor << "\n";
  os << indent << "BytesSent: " << this->BytesSent << "\n";
  os << indent << "BytesReceived: " << this->BytesReceived << "\n";
  os << indent << "Messages: " << this->Messages << "\n";
  os << indent << "ExchangeSeconds: " << this->ExchangeSeconds << "\n";
  os << indent << "CommunicationSeconds: " << this->CommunicationSeconds << "\n";
  os << indent << "PiecesInFront: " << this->PiecesInFront << "\n";
}
