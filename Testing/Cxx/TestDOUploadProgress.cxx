// The mapper reports the upload of a volume through VTK's ProgressEvent
// (vtkAlgorithm::UpdateProgress), so applications can show it: a 128^3
// volume (8 MiB of floats, several vtkDOVolumeTexture::UploadChunkBytes slabs)
// gives several rising values from 0 that end at exactly 1.0, between a
// StartEvent and an EndEvent; a render with nothing to upload fires no event,
// nor does a transfer-function change; new scalars upload and report again.
// Before the upload, VTK's executive runs the mapper's (empty) pipeline
// request when its input changed and fires its own StartEvent, 0, 1,
// EndEvent: only the last StartEvent's run is the upload.
#include "dovrTestScene.h"

#include "vtkDOVolumeTexture.h"

#include <cstdio>

namespace
{
struct Recorder
{
  struct Event
  {
    unsigned long Id;
    double Value;
  };
  std::vector<Event> Events;
  vtkNew<vtkCallbackCommand> Callback;

  explicit Recorder(vtkObject* watched)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long id, void* self, void* data)
      {
        const double value =
          id == vtkCommand::ProgressEvent && data ? *static_cast<double*>(data) : -1.0;
        static_cast<Recorder*>(self)->Events.push_back({ id, value });
      });
    for (unsigned long id :
      { vtkCommand::ProgressEvent, vtkCommand::StartEvent, vtkCommand::EndEvent })
    {
      watched->AddObserver(id, this->Callback);
    }
  }

  // The progress values of the last StartEvent .. EndEvent run; false (with
  // a message) when there is none or it is not closed by an EndEvent.
  bool LastRun(std::vector<double>& values) const
  {
    values.clear();
    size_t start = this->Events.size();
    for (size_t i = 0; i < this->Events.size(); ++i)
    {
      if (this->Events[i].Id == vtkCommand::StartEvent)
      {
        start = i;
      }
    }
    if (start == this->Events.size() || this->Events.back().Id != vtkCommand::EndEvent)
    {
      std::cerr << "ERROR: no StartEvent .. EndEvent run among " << this->Events.size()
                << " events\n";
      return false;
    }
    for (size_t i = start + 1; i + 1 < this->Events.size(); ++i)
    {
      if (this->Events[i].Id != vtkCommand::ProgressEvent)
      {
        std::cerr << "ERROR: event " << this->Events[i].Id << " inside the run\n";
        return false;
      }
      values.push_back(this->Events[i].Value);
    }
    return true;
  }
};

// A run of the upload: from exactly 0, strictly rising, at least `least`
// values, at most about a hundred, ending at exactly 1.
int CheckUpload(const Recorder& recorder, const char* what, size_t least)
{
  std::vector<double> values;
  if (!recorder.LastRun(values))
  {
    std::cerr << "  (" << what << ")\n";
    return 1;
  }
  std::cout << what << ": " << values.size() << " progress values:";
  for (double v : values)
  {
    std::printf(" %.3f", v);
  }
  std::cout << std::endl;
  bool rising = true;
  for (size_t i = 1; i < values.size(); ++i)
  {
    rising = rising && values[i] > values[i - 1];
  }
  if (values.size() < least || values.size() > 110 || values.front() != 0.0 ||
    values.back() != 1.0 || !rising)
  {
    std::cerr << "ERROR: " << what << ": want " << least
              << " to 110 values rising from 0 to exactly 1\n";
    return 1;
  }
  return 0;
}
}

int TestDOUploadProgress(int, char*[])
{
  // 8 MiB of floats: the texture goes up in several slabs.
  const int n = 128;
  const double textureBytes = 4.0 * n * n * n;
  if (textureBytes < 4 * vtkDOVolumeTexture::UploadChunkBytes)
  {
    std::cerr << "ERROR: the test volume no longer takes several upload slabs\n";
    return 1;
  }
  auto ball = dovrTest::MakeBall(n);
  dovrTest::Scene scene(ball, 64, 64);
  dovrTest::ApplyWhite(scene.Property);
  scene.FrontView();
  Recorder recorder(scene.Mapper);
  int failures = 0;

  scene.Window->Render();
  failures += CheckUpload(recorder, "first render", 8);
  const int uploads = scene.Mapper->GetLastRenderStatistics().NumberOfSlices > 0 ? 1 : 0;
  if (!uploads)
  {
    std::cerr << "ERROR: nothing was drawn\n";
    ++failures;
  }

  recorder.Events.clear();
  scene.Window->Render();
  scene.Property->GetScalarOpacity()->AddPoint(0.5, 0.1);
  scene.Window->Render();
  if (!recorder.Events.empty())
  {
    std::cerr << "ERROR: " << recorder.Events.size()
              << " events from renders without upload (the second, a new opacity)\n";
    ++failures;
  }

  recorder.Events.clear();
  ball->GetPointData()->GetScalars()->Modified();
  scene.Window->Render();
  failures += CheckUpload(recorder, "new scalars", 8);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
