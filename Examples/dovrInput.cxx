#include "dovrInput.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageCast.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkImageWriter.h"
#include "vtkLogger.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPointData.h"
#include "vtkSLCReader.h"
#include "vtkStringOutputWindow.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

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

// Runs `reader` and returns a copy of its output, or nullptr with `error` set.
vtkSmartPointer<vtkImageData> RunReader(vtkAlgorithm* reader, std::string& error)
{
  if (!UpdateQuietly(reader, error))
  {
    return nullptr;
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
// vtkNrrdReader (VTK 9.2) loops forever on a header that neither ends with a
// blank line nor with a newline (it reads up to 4 MB, to the first NUL).
bool NrrdHeaderTerminates(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::string text(0x400000 - 1, '\0');
  file.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(file.gcount()));
  text.resize(std::min(text.size(), text.find('\0')));
  return text.find("\n\n") != std::string::npos || (!text.empty() && text.back() == '\n');
}
} // namespace

//------------------------------------------------------------------------------
bool UpdateQuietly(vtkAlgorithm* algorithm, std::string& error)
{
  ErrorTrap trap(algorithm);
  try
  {
    if (auto* writer = vtkImageWriter::SafeDownCast(algorithm))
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
vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string& error)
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

  vtkSmartPointer<vtkImageData> image;
  if (EndsWith(name, ".mhd") || EndsWith(name, ".mha"))
  {
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error);
  }
  else if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error);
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
      image = RunReader(rescale, error);
    }
  }
  else if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    if (!NrrdHeaderTerminates(path))
    {
      error = "cannot read the file: malformed NRRD header (no blank line or newline ends it)";
      return nullptr;
    }
    vtkNew<vtkNrrdReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error);
  }
  else if (EndsWith(name, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error);
  }
  else if (EndsWith(name, ".slc"))
  {
    vtkNew<vtkSLCReader> reader;
    reader->SetFileName(path.c_str());
    image = RunReader(reader, error);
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
    image = RunReader(cast, error);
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
double SmallestSpacing(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  return std::min({ std::abs(s[0]), std::abs(s[1]), std::abs(s[2]) });
}

} // namespace dovr
