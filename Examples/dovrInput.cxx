#include "dovrInput.h"

#include "dovrProgress.h"
#include "dovrVolumeHeaders.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageCast.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkImageWriter.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPointData.h"
#include "vtkSLCReader.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringOutputWindow.h"
#include "vtkTypeTraits.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <sys/resource.h>
#include <unistd.h>

namespace dovr
{
namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "ERROR: In file.cxx, line 12\nvtkFoo (0x1234): text\n\n" -> "text".
std::string CleanMessage(std::string text)
{
  if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0 ||
    text.rfind("Generic Warning: In ", 0) == 0)
  {
    const auto eol = text.find('\n');
    text = eol == std::string::npos ? std::string() : text.substr(eol + 1);
  }
  const auto tag = text.find("): ");
  if (tag != std::string::npos && text.compare(0, 3, "vtk") == 0 && tag < text.find('\n'))
  {
    text = text.substr(tag + 3);
  }
  std::string flat;
  for (char c : text)
  {
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    if (!space || (!flat.empty() && flat.back() != ' '))
    {
      flat += space ? ' ' : c;
    }
  }
  while (!flat.empty() && flat.back() == ' ')
  {
    flat.pop_back();
  }
  return flat;
}

// While alive: records an algorithm's ErrorEvents (and its executive's), and
// keeps any other VTK or MetaIO text away from the terminal.
class ErrorTrap
{
public:
  explicit ErrorTrap(vtkAlgorithm* algorithm)
    : Algorithm(algorithm)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(&ErrorTrap::OnError);
    this->AlgorithmTag = algorithm->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    this->ExecutiveTag =
      algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    this->PreviousWindow = vtkOutputWindow::GetInstance();
    vtkOutputWindow::SetInstance(this->Window);
    // vtkLogger prints errors of objects without observers straight to stderr.
    this->PreviousVerbosity = vtkLogger::GetCurrentVerbosityCutoff();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    this->PreviousCerr = std::cerr.rdbuf(this->Cerr.rdbuf());
  }

  ~ErrorTrap()
  {
    std::cerr.rdbuf(this->PreviousCerr);
    vtkLogger::SetStderrVerbosity(this->PreviousVerbosity);
    vtkOutputWindow::SetInstance(this->PreviousWindow);
    this->Algorithm->RemoveObserver(this->AlgorithmTag);
    this->Algorithm->GetExecutive()->RemoveObserver(this->ExecutiveTag);
  }

  ErrorTrap(const ErrorTrap&) = delete;
  ErrorTrap& operator=(const ErrorTrap&) = delete;

  // An ErrorEvent, or anything on std::cerr (MetaIO reports a truncated data
  // file only there, and leaves the rest of the image zero).
  bool HasError() const
  {
    return !this->AlgorithmError.empty() || !this->ExecutiveError.empty() ||
      !this->Cerr.str().empty();
  }

  // The most telling message captured, one line ("" when none).
  std::string Message() const
  {
    for (const std::string* text : { &this->AlgorithmError, &this->ExecutiveError })
    {
      if (!text->empty())
      {
        return CleanMessage(*text);
      }
    }
    const std::string cerrText = this->Cerr.str();
    return CleanMessage(cerrText.empty() ? this->Window->GetOutput() : cerrText);
  }

private:
  static void OnError(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorTrap*>(clientData);
    std::string& slot = caller == self->Algorithm ? self->AlgorithmError : self->ExecutiveError;
    if (slot.empty() && callData)
    {
      slot = static_cast<const char*>(callData);
    }
  }

  vtkAlgorithm* Algorithm;
  vtkNew<vtkCallbackCommand> Callback;
  vtkNew<vtkStringOutputWindow> Window;
  vtkSmartPointer<vtkOutputWindow> PreviousWindow;
  std::ostringstream Cerr;
  std::streambuf* PreviousCerr = nullptr;
  vtkLogger::Verbosity PreviousVerbosity = vtkLogger::VERBOSITY_ERROR;
  unsigned long AlgorithmTag = 0;
  unsigned long ExecutiveTag = 0;
  std::string AlgorithmError;
  std::string ExecutiveError;
};

// Bytes a new allocation may take now: the least of MemAvailable, what the
// cgroup (v2 or v1) leaves and what RLIMIT_AS leaves; UINT64_MAX if unknown.
std::uint64_t AvailableMemory()
{
  // The first number in `path`, or the one after the word `key`.
  auto readNumber = [](const char* path, const char* key, std::uint64_t& value)
  {
    std::ifstream in(path);
    for (std::string word; in >> word;)
    {
      if (key && word != key)
      {
        continue;
      }
      if (key && !(in >> word))
      {
        return false;
      }
      char* end = nullptr;
      value = std::strtoull(word.c_str(), &end, 10);
      return end != word.c_str() && *end == '\0'; // cgroup's "max" is no limit
    }
    return false;
  };
  std::uint64_t available = UINT64_MAX, value = 0, used = 0;
  if (readNumber("/proc/meminfo", "MemAvailable:", value))
  {
    available = std::min(available, value * 1024);
  }
  if ((readNumber("/sys/fs/cgroup/memory.max", nullptr, value) &&
        readNumber("/sys/fs/cgroup/memory.current", nullptr, used)) ||
    (readNumber("/sys/fs/cgroup/memory/memory.limit_in_bytes", nullptr, value) &&
      readNumber("/sys/fs/cgroup/memory/memory.usage_in_bytes", nullptr, used)))
  {
    available = std::min(available, value > used ? value - used : 0);
  }
  struct rlimit limit;
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
    readNumber("/proc/self/statm", nullptr, used))
  {
    const std::uint64_t mapped = used * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
    available =
      std::min<std::uint64_t>(available, limit.rlim_cur > mapped ? limit.rlim_cur - mapped : 0);
  }
  return available;
}

std::string MiB(std::uint64_t bytes)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.0f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

// What a reader will allocate, from its information after UpdateInformation:
// the whole extent times each point and cell array's components and type size.
// Refuses a size that overflows, more than `bound` lets the file hold, or more
// than half the available memory (the image and one copy, its texture, must fit).
bool CheckClaimedSize(vtkInformation* info, const DataBound& bound, std::string& error)
{
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return true;
  }
  int extent[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  std::uint64_t points = 1, cells = 1;
  std::string dims;
  for (int i = 0; i < 3; ++i)
  {
    const long long n = static_cast<long long>(extent[2 * i + 1]) - extent[2 * i] + 1;
    if (n <= 0)
    {
      return true; // empty: ValidateVolume says so
    }
    dims += (i ? "x" : "") + std::to_string(n);
    if (__builtin_mul_overflow(points, static_cast<std::uint64_t>(n), &points))
    {
      error = "the header claims " + dims + "... voxels, too many to address";
      return false;
    }
    cells *= static_cast<std::uint64_t>(std::max(1LL, n - 1)); // <= points
  }

  std::uint64_t values = 0, bytes = 0;
  bool overflow = false;
  auto add = [&](std::uint64_t count, int components, int type)
  {
    const auto size = static_cast<std::uint64_t>(std::max(1, vtkDataArray::GetDataTypeSize(type)));
    std::uint64_t v = 0, b = 0;
    overflow = overflow || components < 0 ||
      __builtin_mul_overflow(count, static_cast<std::uint64_t>(components), &v) ||
      __builtin_mul_overflow(v, size, &b) || __builtin_add_overflow(values, v, &values) ||
      __builtin_add_overflow(bytes, b, &bytes);
  };
  int arrays = 0;
  for (auto* key : { vtkDataObject::POINT_DATA_VECTOR(), vtkDataObject::CELL_DATA_VECTOR() })
  {
    vtkInformationVector* fields = info->Get(key);
    for (int i = 0; fields && i < fields->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* field = fields->GetInformationObject(i);
      if (field && field->Has(vtkDataObject::FIELD_ARRAY_TYPE()))
      {
        const int components = field->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
          ? field->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
          : 1;
        add(key == vtkDataObject::POINT_DATA_VECTOR() ? points : cells, components,
          field->Get(vtkDataObject::FIELD_ARRAY_TYPE()));
        ++arrays;
      }
    }
  }
  if (arrays == 0)
  {
    add(points, vtkImageData::GetNumberOfScalarComponents(info), vtkImageData::GetScalarType(info));
  }
  if (overflow)
  {
    error = "the header claims " + dims + " voxels and a data size too large to address";
    return false;
  }
  const std::string claim =
    "the header claims " + dims + " voxels (" + std::to_string(bytes) + " bytes)";
  if (bytes > bound.MaxBytes || values > bound.MaxValues)
  {
    error = claim + ", more than " + bound.What + " can hold";
    return false;
  }
  const std::uint64_t memory = AvailableMemory();
  if (bytes > memory / 2)
  {
    error = claim + ", more than half of the " + MiB(memory) + " of memory available";
    return false;
  }
  return true;
}

// Seconds a read must take before its progress shows: small files stay quiet.
constexpr double ProgressDelay = 1.0;

// Runs `reader` and returns a copy of its output, or nullptr with `error` set.
// With `bound`, the size its header claims is checked before it allocates.
// A non-empty `progressLabel` shows its progress.
vtkSmartPointer<vtkImageData> RunReader(vtkAlgorithm* reader, std::string& error,
  const DataBound* bound = nullptr, const std::string& progressLabel = std::string())
{
  if (bound &&
    (!UpdateQuietly(reader, error, true) ||
      !CheckClaimedSize(reader->GetOutputInformation(0), *bound, error)))
  {
    return nullptr;
  }
  std::unique_ptr<ProgressObserver> progress;
  if (!progressLabel.empty())
  {
    progress = std::make_unique<ProgressObserver>(reader, progressLabel, ProgressDelay, false);
  }
  if (!UpdateQuietly(reader, error))
  {
    return nullptr; // the progress, if shown, ends without "done"
  }
  if (progress)
  {
    progress->Finish();
  }
  auto* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!output)
  {
    error = "the reader produced no image";
    return nullptr;
  }
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(output);
  return copy;
}
} // namespace

//------------------------------------------------------------------------------
bool UpdateQuietly(vtkAlgorithm* algorithm, std::string& error, bool informationOnly)
{
  ErrorTrap trap(algorithm);
  try
  {
    if (informationOnly)
    {
      algorithm->UpdateInformation();
    }
    else if (auto* writer = vtkImageWriter::SafeDownCast(algorithm))
    {
      writer->Write(); // Update() alone writes raw data
    }
    else
    {
      algorithm->Update();
    }
  }
  catch (const std::exception& e)
  {
    error = e.what();
    return false;
  }
  if (trap.HasError())
  {
    error = trap.Message();
    if (error.empty())
    {
      error = "unknown error";
    }
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
const char* SupportedExtensions()
{
  return ".mhd, .mha, .nii, .nii.gz, .nrrd, .nhdr, .vti, .slc";
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> ReadVolume(
  const std::string& path, std::string& error, const std::string& progressLabel)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    error = "no such file";
    return nullptr;
  }
  if (!std::filesystem::is_regular_file(path, ec))
  {
    error = "not a regular file";
    return nullptr;
  }

  std::string name = std::filesystem::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });

  // Our own look at the header first: VTK's readers trust it (see
  // dovrVolumeHeaders.h), and allocate what it claims before they read.
  DataBound bound;
  const bool known = EndsWith(name, ".mhd") || EndsWith(name, ".mha") || EndsWith(name, ".nii") ||
    EndsWith(name, ".nii.gz") || EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr") ||
    EndsWith(name, ".vti") || EndsWith(name, ".slc");
  if (known && !InspectVolumeFile(path, bound, error))
  {
    error = "cannot read the file: " + error;
    return nullptr;
  }

  vtkSmartPointer<vtkImageData> image;
  if (EndsWith(name, ".mhd") || EndsWith(name, ".mha"))
  {
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error, &bound, progressLabel);
  }
  else if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error, &bound, progressLabel);
    const double slope = reader->GetRescaleSlope();
    const double intercept = reader->GetRescaleIntercept();
    // scl_slope == 0 means "no scaling" in NIfTI.
    if (image && slope != 0.0 && (slope != 1.0 || intercept != 0.0))
    {
      vtkNew<vtkImageShiftScale> rescale;
      rescale->SetInputData(image);
      rescale->SetShift(intercept / slope);
      rescale->SetScale(slope);
      rescale->SetOutputScalarTypeToFloat();
      rescale->ClampOverflowOff();
      image = RunReader(
        rescale, error, nullptr, progressLabel.empty() ? "" : progressLabel + " (scaling)");
    }
  }
  else if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    vtkNew<vtkNrrdReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error, &bound, progressLabel);
  }
  else if (EndsWith(name, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error, &bound, progressLabel);
  }
  else if (EndsWith(name, ".slc"))
  {
    vtkNew<vtkSLCReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error, &bound, progressLabel);
  }
  else
  {
    error = std::string("unknown file type (supported: ") + SupportedExtensions() + ")";
    return nullptr;
  }
  if (!image)
  {
    error = "cannot read the file: " + error;
    return nullptr;
  }

  // 64-bit integers are not among the types the GPU mappers upload.
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (scalars && scalars->GetDataTypeSize() == 8 && scalars->GetDataType() != VTK_DOUBLE)
  {
    vtkNew<vtkImageCast> cast;
    cast->SetInputData(image);
    cast->SetOutputScalarTypeToFloat();
    image =
      RunReader(cast, error, nullptr, progressLabel.empty() ? "" : progressLabel + " (to float)");
  }
  return image;
}

//------------------------------------------------------------------------------
bool ValidateVolume(vtkImageData* image, std::string& error)
{
  int dims[3];
  image->GetDimensions(dims);
  const std::string size =
    std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
  if (image->GetNumberOfPoints() <= 0 || dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
  {
    error = "the image is empty (dimensions " + size + ")";
    return false;
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    error = "a volume needs at least 2 samples along each axis (dimensions " + size + ")";
    return false;
  }
  const double* spacing = image->GetSpacing();
  for (int i = 0; i < 3; ++i)
  {
    if (!(std::abs(spacing[i]) > 0.0) || !std::isfinite(spacing[i]))
    {
      error = "invalid voxel spacing along axis " + std::to_string(i);
      return false;
    }
  }

  vtkPointData* pd = image->GetPointData();
  vtkDataArray* scalars = pd->GetScalars();
  if (!scalars)
  {
    // No active scalars: take the first one-component point array.
    for (int i = 0; i < pd->GetNumberOfArrays() && !scalars; ++i)
    {
      vtkDataArray* array = pd->GetArray(i);
      if (array && array->GetNumberOfComponents() == 1 && array->GetName())
      {
        pd->SetActiveScalars(array->GetName());
        scalars = array;
      }
    }
  }
  if (!scalars)
  {
    vtkDataArray* first = pd->GetNumberOfArrays() > 0 ? pd->GetArray(0) : nullptr;
    if (first)
    {
      error = "the mapper supports one-component scalars; the point data has " +
        std::to_string(first->GetNumberOfComponents()) + "-component arrays only";
    }
    else
    {
      error = "the image has no point scalars";
    }
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    error = "the mapper supports one-component scalars; the input has " +
      std::to_string(scalars->GetNumberOfComponents()) + " components";
    return false;
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error = "the scalars have " + std::to_string(scalars->GetNumberOfTuples()) + " values for " +
      std::to_string(image->GetNumberOfPoints()) + " points";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
namespace
{
template<typename T>
void ValueRange(const T* values, vtkIdType tuples, int components, double range[2])
{
  bool any = false;
  T lo = T(), hi = T();
  for (vtkIdType t = 0; t < tuples; ++t)
  {
    const T v = values[t * components];
    if (!(v == v))
    {
      continue; // NaN
    }
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  // Nothing but NaN: VTK's empty range, the type's largest and smallest.
  range[0] = static_cast<double>(any ? lo : vtkTypeTraits<T>::Max());
  range[1] = static_cast<double>(any ? hi : vtkTypeTraits<T>::Min());
}
}

void ScalarRange(vtkDataArray* scalars, double range[2])
{
  bool done = false;
  if (scalars->HasStandardMemoryLayout() && scalars->GetNumberOfTuples() > 0)
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(ValueRange(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
        scalars->GetNumberOfTuples(), scalars->GetNumberOfComponents(), range);
                       done = true);
    }
  }
  if (!done)
  {
    scalars->GetRange(range);
  }
}

//------------------------------------------------------------------------------
double SmallestSpacing(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  return std::min({ std::abs(s[0]), std::abs(s[1]), std::abs(s[2]) });
}

} // namespace dovr
