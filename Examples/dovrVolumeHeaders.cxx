#include "dovrVolumeHeaders.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace dovr
{
namespace
{
namespace fs = std::filesystem;

std::string Trim(const std::string& s)
{
  size_t start = 0, end = s.size();
  while (start < end && std::isspace(static_cast<unsigned char>(s[start])))
  {
    ++start;
  }
  while (end > start && std::isspace(static_cast<unsigned char>(s[end - 1])))
  {
    --end;
  }
  return s.substr(start, end - start);
}

std::vector<std::string> Split(const std::string& s)
{
  std::vector<std::string> words;
  std::istringstream in(s);
  for (std::string w; in >> w;)
  {
    words.push_back(w);
  }
  return words;
}

// A whole token as a decimal integer in [lo, hi].
bool ToInteger(const std::string& token, long long lo, long long hi, long long& value)
{
  if (token.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(token.c_str(), &end, 10);
  return errno == 0 && end == token.c_str() + token.size() && value >= lo && value <= hi;
}

// Clips the message's quoted text so that one line stays short.
std::string Quote(const std::string& text)
{
  std::string q;
  for (char c : text.substr(0, 60))
  {
    q += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  return "'" + q + (text.size() > 60 ? "...'" : "'");
}

std::string Bytes(std::uint64_t n)
{
  return std::to_string(n) + (n == 1 ? " byte" : " bytes");
}

// a * b, saturated at DataBound::Unknown.
std::uint64_t SaturatedMul(std::uint64_t a, std::uint64_t b)
{
  std::uint64_t r = 0;
  return __builtin_mul_overflow(a, b, &r) ? DataBound::Unknown : r;
}

// A printf format with one integer conversion and nothing else to expand:
// what a NRRD data file pattern may be.
bool IsSafeIntegerFormat(const std::string& format)
{
  int conversions = 0;
  for (size_t i = 0; i < format.size(); ++i)
  {
    if (format[i] != '%')
    {
      continue;
    }
    ++i;
    if (i < format.size() && format[i] == '%')
    {
      continue;
    }
    while (i < format.size() && std::strchr("0-+ #", format[i]))
    {
      ++i;
    }
    int digits = 0;
    while (i < format.size() && std::isdigit(static_cast<unsigned char>(format[i])))
    {
      ++i;
      ++digits;
    }
    if (digits > 2 || i >= format.size() || !std::strchr("diuxXo", format[i]))
    {
      return false;
    }
    ++conversions;
  }
  return conversions == 1;
}

// vtkNrrdReader's header buffer: up to 4 MiB - 1 bytes, to the first NUL.
std::string NrrdHeaderText(const std::string& start)
{
  std::string text = start.substr(0, 0x400000 - 1);
  return text.substr(0, text.find('\0'));
}

// fscanf-like reading of an SLC file.
class Scanner
{
public:
  explicit Scanner(std::istream& in)
    : In(in)
  {
  }

  void SkipSpace()
  {
    while (std::isspace(this->In.peek()))
    {
      this->In.get();
    }
  }

  // "%d": optional sign and digits; false when there are none or they overflow.
  bool Int(long long& value)
  {
    this->SkipSpace();
    std::string token;
    if (this->In.peek() == '+' || this->In.peek() == '-')
    {
      token += static_cast<char>(this->In.get());
    }
    while (std::isdigit(this->In.peek()) && token.size() < 20)
    {
      token += static_cast<char>(this->In.get());
    }
    return ToInteger(token, INT_MIN, INT_MAX, value);
  }

  // "%lf", for plain decimal numbers.
  bool Double()
  {
    this->SkipSpace();
    std::string token;
    while (token.size() < 64 && this->In.peek() != EOF &&
      std::strchr("0123456789+-.eE", this->In.peek()))
    {
      token += static_cast<char>(this->In.get());
    }
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    return !token.empty() && end == token.c_str() + token.size() && std::isfinite(v);
  }

  // " X" after a number: blanks, then an X if there is one.
  void SkipX()
  {
    this->SkipSpace();
    if (this->In.peek() == 'X')
    {
      this->In.get();
    }
  }

  // Skips n bytes; false when the stream ends first.
  bool Skip(std::uint64_t n)
  {
    while (n > 0)
    {
      const std::streamsize chunk =
        static_cast<std::streamsize>(std::min<std::uint64_t>(n, 1u << 20));
      this->In.ignore(chunk);
      if (this->In.gcount() != chunk)
      {
        return false;
      }
      n -= static_cast<std::uint64_t>(chunk);
    }
    return true;
  }

  std::istream& In;
};

std::uint64_t FileSize(const fs::path& path, std::string& error, const std::string& what)
{
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
  {
    error = what + " " + path.string() +
      (fs::exists(path, ec) ? " is not a regular file" : " does not exist");
    return DataBound::Unknown;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec)
  {
    error = "cannot size " + what + " " + path.string() + ": " + ec.message();
    return DataBound::Unknown;
  }
  return static_cast<std::uint64_t>(size);
}

std::string ReadStart(const std::string& path, size_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  std::string text(bytes, '\0');
  in.read(&text[0], static_cast<std::streamsize>(bytes));
  text.resize(static_cast<size_t>(std::max<std::streamsize>(0, in.gcount())));
  return text;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

//------------------------------------------------------------------------------
bool ParseMetaImageHeader(const std::string& text, MetaImageHeader& header, std::string& error)
{
  header = MetaImageHeader();
  long long ndims = 0;
  size_t pos = 0;
  while (pos < text.size())
  {
    size_t eol = text.find('\n', pos);
    const size_t next = eol == std::string::npos ? text.size() : eol + 1;
    const std::string line = text.substr(pos, next - pos);
    pos = next;
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
    {
      if (!Trim(line).empty() && Trim(line)[0] != '#')
      {
        error = "malformed MetaImage header line " + Quote(Trim(line));
        return false;
      }
      continue;
    }
    const std::string key = Trim(line.substr(0, eq));
    const std::string value = Trim(line.substr(eq + 1));
    auto truth = [&value]() { return !value.empty() && std::strchr("Tt1Yy", value[0]); };
    long long n = 0;
    if (key == "NDims")
    {
      if (!ToInteger(value, 1, 10, n))
      {
        error = "MetaImage NDims " + Quote(value) + " is not an integer in [1, 10]";
        return false;
      }
      ndims = n;
    }
    else if (key == "DimSize")
    {
      const auto sizes = Split(value);
      if (ndims == 0 || static_cast<long long>(sizes.size()) != ndims)
      {
        error = "MetaImage DimSize " + Quote(value) + " does not give NDims sizes";
        return false;
      }
      for (const auto& s : sizes)
      {
        if (!ToInteger(s, 1, INT_MAX, n))
        {
          error = "MetaImage DimSize " + Quote(s) + " is not an integer in [1, 2147483647]";
          return false;
        }
      }
    }
    else if (key == "ElementNumberOfChannels")
    {
      if (!ToInteger(value, 1, 65536, n))
      {
        error =
          "MetaImage ElementNumberOfChannels " + Quote(value) + " is not an integer in [1, 65536]";
        return false;
      }
    }
    else if (key == "HeaderSize")
    {
      if (!ToInteger(value, -1, LLONG_MAX, n))
      {
        error = "MetaImage HeaderSize " + Quote(value) + " is not -1 or a byte count";
        return false;
      }
      header.HeaderSize = n;
    }
    else if (key == "CompressedData")
    {
      header.Compressed = truth();
    }
    else if (key == "BinaryData")
    {
      header.Binary = truth();
    }
    else if (key == "CompressedDataSize")
    {
      if (!ToInteger(value, 0, LLONG_MAX, n))
      {
        error = "MetaImage CompressedDataSize " + Quote(value) + " is not a byte count";
        return false;
      }
      header.CompressedDataSize = static_cast<std::uint64_t>(n);
    }
    else if (key == "ElementDataFile")
    {
      if (ndims == 0)
      {
        error = "MetaImage header without NDims";
        return false;
      }
      if (value == "LOCAL" || value == "Local" || value == "local")
      {
        header.Local = true;
        header.DataOffset = pos;
      }
      else if (value.empty())
      {
        error = "MetaImage ElementDataFile is empty";
        return false;
      }
      else if (value.compare(0, 4, "LIST") == 0 || value.find('%') != std::string::npos)
      {
        error = "MetaImage ElementDataFile " + Quote(value) +
          ": lists and patterns of files are not supported, only LOCAL or one data file";
        return false;
      }
      else
      {
        header.DataFile = value;
      }
      return true; // MetaIO stops reading the header here
    }
  }
  error = "MetaImage header without ElementDataFile";
  return false;
}

//------------------------------------------------------------------------------
bool ParseNrrdHeader(const std::string& start, NrrdHeader& header, std::string& error)
{
  header = NrrdHeader();
  std::string text = NrrdHeaderText(start);
  if (text.compare(0, 4, "NRRD") != 0)
  {
    error = "not a NRRD file (no NRRD magic)";
    return false;
  }
  // Where vtkNrrdReader ends the header: the first blank line (searched from
  // the second byte on), else the whole buffer (a detached header).
  size_t end = std::string::npos;
  for (size_t s = text.find('\n', 1); s != std::string::npos; s = text.find('\n', s + 1))
  {
    if (s + 1 < text.size() && text[s + 1] == '\n')
    {
      end = s + 2;
      break;
    }
    if (s + 2 < text.size() && text[s + 1] == '\r' && text[s + 2] == '\n')
    {
      end = s + 3;
      break;
    }
  }
  if (end == std::string::npos)
  {
    // vtkNrrdReader loops forever on a header that ends in neither.
    if (text.back() != '\n')
    {
      error = "malformed NRRD header (no blank line or newline ends it)";
      return false;
    }
    header.HeaderSize = text.size();
  }
  else
  {
    header.HeaderSize = end;
    text.resize(end);
  }

  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  long long dimension = 0;
  bool sawSizes = false;
  while (std::getline(in, line) && !line.empty())
  {
    if (line[0] == '#')
    {
      continue;
    }
    const size_t delim = line.find(": ");
    if (delim == std::string::npos)
    {
      continue;
    }
    const std::string field = line.substr(0, delim);
    const std::string value = Trim(line.substr(delim + 2));
    long long n = 0;
    if (field == "dimension" || field == "space dimension")
    {
      if (!ToInteger(Split(value).empty() ? value : Split(value)[0], 1, 16, n))
      {
        error = "NRRD " + field + " " + Quote(value) + " is not an integer in [1, 16]";
        return false;
      }
      dimension = n;
    }
    else if (field == "space")
    {
      dimension = 3;
    }
    else if (field == "sizes" || field == "spacings")
    {
      if (dimension == 0)
      {
        error = "NRRD " + field + " comes before the dimension";
        return false;
      }
      const auto words = Split(value);
      if (static_cast<long long>(words.size()) < dimension)
      {
        error = "NRRD " + field + " " + Quote(value) + " gives fewer than " +
          std::to_string(dimension) + " values";
        return false;
      }
      for (long long i = 0; i < dimension; ++i)
      {
        if (field == "sizes" && !ToInteger(words[i], 1, INT_MAX, n))
        {
          error = "NRRD size " + Quote(words[i]) + " is not an integer in [1, 2147483647]";
          return false;
        }
      }
      sawSizes = sawSizes || field == "sizes";
    }
    else if (field == "encoding")
    {
      std::string e = value;
      std::transform(e.begin(), e.end(), e.begin(),
        [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (e == "raw")
      {
        header.Encoding = NrrdHeader::Raw;
      }
      else if (e == "ascii" || e == "txt" || e == "text")
      {
        header.Encoding = NrrdHeader::Ascii;
      }
      else if (e == "gzip" || e == "gz")
      {
        header.Encoding = NrrdHeader::Gzip;
      }
      else
      {
        error = "unsupported NRRD encoding " + Quote(value) + " (raw, ascii or gzip)";
        return false;
      }
    }
    else if (field == "data file" || field == "datafile")
    {
      const auto words = Split(value);
      header.DataFiles.clear();
      if (words.empty())
      {
        error = "NRRD data file is empty";
        return false;
      }
      if (words[0] == "LIST")
      {
        // The file names follow, one a line, to the end of the header, as
        // vtkNrrdReader takes them: untrimmed (a blank line of spaces is a name).
        while (std::getline(in, line) && !line.empty())
        {
          header.DataFiles.push_back(line);
        }
        if (header.DataFiles.empty())
        {
          error = "NRRD data file LIST names no files";
          return false;
        }
        break;
      }
      if (words.size() >= 4)
      {
        long long lo = 0, hi = 0, step = 0;
        if (!IsSafeIntegerFormat(words[0]) || !ToInteger(words[1], INT_MIN, INT_MAX, lo) ||
          !ToInteger(words[2], INT_MIN, INT_MAX, hi) || !ToInteger(words[3], 1, INT_MAX, step))
        {
          error = "NRRD data file pattern " + Quote(value) +
            " is not '<format with one %d> <min> <max> <step > 0>'";
          return false;
        }
        if (hi >= lo && (hi - lo) / step >= 100000)
        {
          error = "NRRD data file pattern " + Quote(value) + " names more than 100000 files";
          return false;
        }
        for (long long i = lo; i <= hi; i += step)
        {
          char name[512];
          std::snprintf(name, sizeof(name), words[0].c_str(), static_cast<int>(i));
          header.DataFiles.push_back(name);
        }
      }
      else
      {
        header.DataFiles.push_back(value);
      }
    }
  }
  if (!sawSizes)
  {
    // vtkNrrdReader reads sizes[0] when it guesses the components.
    error = "NRRD header without sizes";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool ParseNiftiHeader(const std::string& bytes, NiftiHeader& header, std::string& error)
{
  header = NiftiHeader();
  auto u8 = [&bytes](size_t i)
  { return static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[i])); };
  auto word = [&](size_t at, size_t n, bool swap)
  {
    std::uint64_t v = 0;
    for (size_t k = 0; k < n; ++k)
    {
      v |= u8(at + (swap ? n - 1 - k : k)) << (8 * k);
    }
    return v;
  };
  if (bytes.size() < 4)
  {
    error = "not a NIfTI file (shorter than its header)";
    return false;
  }
  for (bool swap : { false, true })
  {
    const std::uint64_t size = word(0, 4, swap);
    if (size == 348 && bytes.size() >= 348)
    {
      const std::uint32_t bits = static_cast<std::uint32_t>(word(108, 4, swap));
      float offset = 0.0f;
      std::memcpy(&offset, &bits, sizeof(offset));
      if (!std::isfinite(offset) || offset < 0.0f || offset > 1.0e15f)
      {
        error = "NIfTI-1 vox_offset is not a byte offset";
        return false;
      }
      header.Version = 1;
      header.VoxOffset = std::max<std::uint64_t>(348, static_cast<std::uint64_t>(offset));
      return true;
    }
    if (size == 540 && bytes.size() >= 540)
    {
      const std::uint64_t offset = word(168, 8, swap);
      if (offset > (std::uint64_t(1) << 60))
      {
        error = "NIfTI-2 vox_offset is not a byte offset";
        return false;
      }
      header.Version = 2;
      header.VoxOffset = std::max<std::uint64_t>(540, offset);
      return true;
    }
  }
  error = "not a NIfTI-1 or NIfTI-2 file (bad header size)";
  return false;
}

//------------------------------------------------------------------------------
bool CheckSlcStream(std::istream& in, std::uint64_t& voxels, std::string& error)
{
  Scanner scan(in);
  long long magic = 0, dims[3] = { 0, 0, 0 }, value = 0;
  if (!scan.Int(magic) || magic != 11111)
  {
    error = "not an SLC file (magic number is not 11111)";
    return false;
  }
  for (long long& d : dims)
  {
    if (!scan.Int(d) || d < 1)
    {
      error = "SLC sizes are not positive integers";
      return false;
    }
  }
  if (dims[0] * dims[1] > INT_MAX)
  {
    error = "SLC slice of " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
      " voxels is too large";
    return false;
  }
  const std::uint64_t plane = static_cast<std::uint64_t>(dims[0] * dims[1]);
  voxels = plane * static_cast<std::uint64_t>(dims[2]);
  long long compression = 0;
  if (!scan.Int(value) || !scan.Double() || !scan.Double() || !scan.Double() || !scan.Int(value) ||
    !scan.Int(value) || !scan.Int(value) || !scan.Int(compression))
  {
    error = "SLC header is incomplete";
    return false;
  }
  if (compression != 0 && compression != 1)
  {
    error = "unknown SLC compression type " + std::to_string(compression);
    return false;
  }
  scan.SkipSpace();
  long long iconWidth = 0, iconHeight = 0;
  if (!scan.Int(iconWidth) || !scan.Int(iconHeight) || iconWidth < 1 || iconHeight < 1)
  {
    error = "SLC icon size is not two positive integers";
    return false;
  }
  if (iconWidth * iconHeight > INT_MAX)
  {
    error = "SLC icon of " + std::to_string(iconWidth) + "x" + std::to_string(iconHeight) +
      " pixels is too large";
    return false;
  }
  scan.SkipX();
  const std::uint64_t icon = static_cast<std::uint64_t>(iconWidth * iconHeight);
  if (!scan.Skip(3 * icon))
  {
    error = "SLC file ends in its icon";
    return false;
  }
  std::vector<unsigned char> packed;
  for (long long z = 0; z < dims[2]; ++z)
  {
    const std::string where = "SLC file ends in slice " + std::to_string(z);
    if (compression == 0)
    {
      if (!scan.Skip(plane))
      {
        error = where;
        return false;
      }
      continue;
    }
    long long size = 0;
    if (!scan.Int(size) || size < 1)
    {
      error = "SLC slice " + std::to_string(z) + " has no compressed size";
      return false;
    }
    scan.SkipX();
    packed.resize(static_cast<size_t>(std::min<long long>(size, 1 << 20)));
    // Walk the run-length codes as vtkSLCReader::Decode8BitData does.
    std::uint64_t decoded = 0;
    long long left = size; // bytes of this slice not yet read
    size_t at = 0, have = 0;
    auto next = [&](unsigned char& c)
    {
      if (at == have)
      {
        if (left == 0)
        {
          return false;
        }
        const std::streamsize chunk =
          static_cast<std::streamsize>(std::min<long long>(left, 1 << 20));
        in.read(reinterpret_cast<char*>(packed.data()), chunk);
        if (in.gcount() != chunk)
        {
          return false;
        }
        left -= chunk;
        at = 0;
        have = static_cast<size_t>(chunk);
      }
      c = packed[at++];
      return true;
    };
    while (true)
    {
      unsigned char code = 0, c = 0;
      if (!next(code))
      {
        error = in ? "SLC slice " + std::to_string(z) + " has no end code" : where;
        return false;
      }
      const unsigned run = code & 0x7f;
      if (run == 0)
      {
        break;
      }
      for (unsigned k = 0; k < ((code & 0x80) ? run : 1u); ++k)
      {
        if (!next(c))
        {
          error = in ? "SLC slice " + std::to_string(z) + " has a run past its end" : where;
          return false;
        }
      }
      decoded += run;
      if (decoded > plane)
      {
        error = "SLC slice " + std::to_string(z) + " decodes to more than " +
          std::to_string(plane) + " voxels";
        return false;
      }
    }
    // The rest of the slice's bytes are read and ignored.
    if (!scan.Skip(static_cast<std::uint64_t>(left)))
    {
      error = where;
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool InspectVolumeFile(const std::string& path, DataBound& bound, std::string& error)
{
  bound = DataBound();
  std::string name = fs::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const fs::path dir = fs::path(path).parent_path();
  const std::uint64_t fileSize = FileSize(path, error, "the file");
  if (fileSize == DataBound::Unknown)
  {
    return false;
  }
  auto limit = [&bound](std::uint64_t bytes, bool text, bool deflated, const std::string& what)
  {
    if (text)
    {
      bound.MaxValues = bytes / 2 + 1; // a value and its separator
    }
    else
    {
      bound.MaxBytes = deflated ? SaturatedMul(bytes, DeflateMaxRatio) : bytes;
    }
    bound.What = what + " (" + Bytes(bytes) +
      (text          ? ", text"
          : deflated ? ", deflated: at most 1033 times as much"
                     : "") +
      ")";
  };

  if (EndsWith(name, ".mhd") || EndsWith(name, ".mha"))
  {
    MetaImageHeader header;
    if (!ParseMetaImageHeader(ReadStart(path, 1 << 20), header, error))
    {
      return false;
    }
    // MetaIO skips HeaderSize bytes (> 0) from the start of the data's file.
    const std::uint64_t skip =
      header.HeaderSize > 0 ? static_cast<std::uint64_t>(header.HeaderSize) : 0;
    std::uint64_t size = fileSize;
    std::string what = "the data after the header";
    if (header.Local)
    {
      size -= std::min<std::uint64_t>(size, skip > 0 ? skip : header.DataOffset);
    }
    else
    {
      const fs::path data =
        fs::path(header.DataFile).is_absolute() ? fs::path(header.DataFile) : dir / header.DataFile;
      size = FileSize(data, error, "the MetaImage data file");
      if (size == DataBound::Unknown)
      {
        return false;
      }
      size -= std::min(size, skip);
      what = "the data file " + data.filename().string();
    }
    if (header.Compressed && header.CompressedDataSize > 0)
    {
      size = std::min(size, header.CompressedDataSize);
    }
    limit(size, !header.Binary, header.Compressed, what);
  }
  else if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    NrrdHeader header;
    if (!ParseNrrdHeader(ReadStart(path, 0x400000), header, error))
    {
      return false;
    }
    std::uint64_t size = 0;
    std::string what = "the data after the header";
    if (header.DataFiles.empty())
    {
      size = fileSize - std::min<std::uint64_t>(fileSize, header.HeaderSize);
    }
    for (const auto& file : header.DataFiles)
    {
      const fs::path data = fs::path(file).is_absolute() ? fs::path(file) : dir / file;
      const std::uint64_t n = FileSize(data, error, "the NRRD data file");
      if (n == DataBound::Unknown)
      {
        return false;
      }
      size += n;
      what = header.DataFiles.size() == 1 ? "the data file " + data.filename().string()
                                          : std::to_string(header.DataFiles.size()) + " data files";
    }
    limit(size, header.Encoding == NrrdHeader::Ascii, header.Encoding == NrrdHeader::Gzip, what);
  }
  else if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    // vtkNIFTIImageReader reads through zlib, which takes a gzip stream
    // whatever the file's name says.
    const std::string start = ReadStart(path, 540);
    if (start.size() >= 2 && static_cast<unsigned char>(start[0]) == 0x1f &&
      static_cast<unsigned char>(start[1]) == 0x8b)
    {
      limit(fileSize, false, true, "the gzip-compressed file");
    }
    else
    {
      NiftiHeader header;
      if (!ParseNiftiHeader(start, header, error))
      {
        return false;
      }
      limit(
        fileSize - std::min(fileSize, header.VoxOffset), false, false, "the data after the header");
    }
  }
  else if (EndsWith(name, ".vti"))
  {
    // Compressed blocks (zlib, LZ4 or LZMA) have no useful ratio limit; other
    // encodings (raw, base64, ascii) take at least one byte per value.
    const std::string start = ReadStart(path, 1 << 16);
    const size_t tag = start.find("<VTKFile");
    const size_t close = start.find('>', tag == std::string::npos ? 0 : tag);
    if (tag != std::string::npos &&
      start.substr(tag, close == std::string::npos ? std::string::npos : close - tag)
          .find("compressor") == std::string::npos)
    {
      bound.MaxValues = fileSize;
      bound.What = "the file (" + Bytes(fileSize) + ", uncompressed: at least a byte a value)";
    }
  }
  else if (EndsWith(name, ".slc"))
  {
    std::ifstream in(path, std::ios::binary);
    std::uint64_t voxels = 0;
    if (!CheckSlcStream(in, voxels, error))
    {
      return false;
    }
    bound.MaxBytes = voxels; // every slice is there
    bound.What = "the slices of the file";
  }
  return true;
}

} // namespace dovr
