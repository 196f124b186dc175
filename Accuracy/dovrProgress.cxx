#include "dovrProgress.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <unistd.h> // isatty

namespace dovr
{
namespace
{
bool IsTerminalStream(std::FILE* stream)
{
  return stream && ::isatty(::fileno(stream)) == 1;
}

// Least seconds between two terminal lines: ten a second at most.
constexpr double TerminalInterval = 0.1;
}

//------------------------------------------------------------------------------
Progress::Progress(std::string label, long long total, std::string unit, double delaySeconds,
  Style style, std::FILE* stream)
  : Label(std::move(label))
  , Unit(std::move(unit))
  , Total(std::max(0LL, total))
  , Delay(delaySeconds)
  , Terminal(style == Style::Terminal || (style == Style::Automatic && IsTerminalStream(stream)))
  , Stream(stream)
  , Start(std::chrono::steady_clock::now())
{
}

Progress::~Progress()
{
  this->StopKeepingAlive();
  std::lock_guard<std::mutex> lock(this->Mutex);
  if (!this->Finished && this->LineVisible)
  {
    // Abandoned (an error on the way): keep the line, end it.
    this->Write("\n");
  }
  this->Finished = true;
}

bool Progress::StderrIsTerminal()
{
  return IsTerminalStream(stderr);
}

//------------------------------------------------------------------------------
void Progress::Advance(long long items)
{
  this->Done.fetch_add(items);
  this->Update(false);
}

void Progress::Set(long long done)
{
  long long now = this->Done.load();
  while (done > now && !this->Done.compare_exchange_weak(now, done))
  {
  }
  this->Update(false);
}

void Progress::SetFraction(double fraction)
{
  const double f = std::isfinite(fraction) ? std::min(1.0, std::max(0.0, fraction)) : 0.0;
  this->Set(std::llround(f * static_cast<double>(this->Total)));
}

void Progress::SetLabel(const std::string& label)
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  this->Label = label;
}

void Progress::Finish()
{
  this->StopKeepingAlive();
  this->Update(true);
}

void Progress::KeepAlive()
{
  if (!this->Terminal || this->Ticker.joinable())
  {
    return;
  }
  this->Ticker = std::thread(
    [this]()
    {
      std::unique_lock<std::mutex> lock(this->TickMutex);
      while (!this->StopTicking)
      {
        this->Wake.wait_for(lock, std::chrono::milliseconds(250));
        if (!this->StopTicking)
        {
          this->Update(false);
        }
      }
    });
}

void Progress::StopKeepingAlive()
{
  {
    std::lock_guard<std::mutex> lock(this->TickMutex);
    this->StopTicking = true;
  }
  this->Wake.notify_all();
  if (this->Ticker.joinable())
  {
    this->Ticker.join();
  }
}

void Progress::Dismiss()
{
  this->StopKeepingAlive();
  this->Clear();
  std::lock_guard<std::mutex> lock(this->Mutex);
  this->Finished = true;
}

void Progress::Clear()
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  if (this->Terminal && this->LineVisible)
  {
    this->Write("\r" + std::string(this->LastLength, ' ') + "\r");
    this->LineVisible = false;
    this->LastLength = 0;
    this->LastDraw = -1.0; // the next update draws at once
  }
}

//------------------------------------------------------------------------------
std::string Progress::FormatDuration(double seconds)
{
  const long long s = std::llround(std::max(0.0, seconds));
  char text[32];
  if (seconds < 10.0)
  {
    std::snprintf(text, sizeof text, "%.1fs", std::max(0.0, seconds));
  }
  else if (s < 60)
  {
    std::snprintf(text, sizeof text, "%llds", s);
  }
  else if (s < 3600)
  {
    std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
  }
  else
  {
    std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, (s / 60) % 60);
  }
  return text;
}

std::string Progress::Text(long long done, double elapsed, bool final) const
{
  std::string text = this->Label;
  if (!this->Unit.empty())
  {
    text += " " + this->Unit + " " + std::to_string(done) + " of " + std::to_string(this->Total);
  }
  const double fraction =
    this->Total > 0 ? static_cast<double>(done) / static_cast<double>(this->Total) : 1.0;
  char percent[16];
  std::snprintf(percent, sizeof percent, "  %d%%", static_cast<int>(std::floor(100.0 * fraction)));
  text += percent;
  if (final)
  {
    text += "  done in " + FormatDuration(elapsed);
  }
  else if (done > 0 && (fraction >= 0.01 || elapsed >= 1.0))
  {
    text += "  ETA " + FormatDuration(elapsed * (1.0 - fraction) / fraction);
  }
  else if (elapsed >= 1.0)
  {
    text += "  elapsed " + FormatDuration(elapsed);
  }
  return text;
}

void Progress::Write(const std::string& text)
{
  std::fputs(text.c_str(), this->Stream);
  std::fflush(this->Stream);
}

void Progress::Update(bool final)
{
  // Workers that find the line being drawn go on: it is drawn often enough.
  std::unique_lock<std::mutex> lock(this->Mutex, std::defer_lock);
  if (final)
  {
    lock.lock();
  }
  else if (!lock.try_lock())
  {
    return;
  }
  if (this->Finished)
  {
    return;
  }
  const double elapsed =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  const long long done = final ? this->Total : std::min(this->Done.load(), this->Total);
  if (final)
  {
    this->Finished = true;
    if (!this->Shown && elapsed < this->Delay)
    {
      return; // over before it was worth showing
    }
  }
  else if (elapsed < this->Delay || done >= this->Total)
  {
    return; // not yet worth showing; or all done, which Finish shows
  }

  if (this->Terminal)
  {
    if (!final && this->LastDraw >= 0.0 && elapsed - this->LastDraw < TerminalInterval)
    {
      return;
    }
    const std::string text = this->Text(done, elapsed, final);
    // Spaces over what is left of a longer previous line.
    const size_t padding = this->LastLength > text.size() ? this->LastLength - text.size() : 0;
    this->Write("\r" + text + std::string(padding, ' ') + (final ? "\n" : ""));
    this->LastLength = final ? 0 : text.size();
    this->LineVisible = !final;
    this->LastDraw = elapsed;
    this->Shown = true;
    return;
  }

  // Plain lines: one per tenth passed.
  const int tenth = this->Total > 0 ? static_cast<int>(10 * done / this->Total) : 10;
  if (!final && tenth <= this->PlainTenth)
  {
    return;
  }
  this->PlainTenth = tenth;
  this->Write(this->Text(done, elapsed, final) + "\n");
  this->Shown = true;
}

//------------------------------------------------------------------------------
struct ProgressObserver::Internals
{
  vtkObject* Watched = nullptr;
  std::string Label;
  double Delay = 0.0;
  bool PerRun = false;
  vtkNew<vtkCallbackCommand> Callback;
  unsigned long Tags[3] = { 0, 0, 0 };
  std::unique_ptr<Progress> Current;

  void Start()
  {
    this->Current = std::make_unique<Progress>(this->Label, 1000, std::string(), this->Delay);
    this->Current->KeepAlive();
  }

  static void OnEvent(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<Internals*>(clientData);
    if (event == vtkCommand::StartEvent && self->PerRun)
    {
      self->Current.reset(); // a run that did not end: abandoned
      self->Start();
    }
    else if (event == vtkCommand::ProgressEvent && callData)
    {
      if (!self->Current)
      {
        self->Start();
      }
      self->Current->SetFraction(*static_cast<double*>(callData));
    }
    else if (event == vtkCommand::EndEvent && self->PerRun && self->Current)
    {
      self->Current->Finish();
      self->Current.reset();
    }
  }
};

ProgressObserver::ProgressObserver(
  vtkObject* watched, std::string label, double delaySeconds, bool perRun)
  : Impl(std::make_unique<Internals>())
{
  this->Impl->Watched = watched;
  this->Impl->Label = std::move(label);
  this->Impl->Delay = delaySeconds;
  this->Impl->PerRun = perRun;
  this->Impl->Callback->SetClientData(this->Impl.get());
  this->Impl->Callback->SetCallback(&Internals::OnEvent);
  const unsigned long events[3] = { vtkCommand::StartEvent, vtkCommand::ProgressEvent,
    vtkCommand::EndEvent };
  for (int i = 0; i < 3; ++i)
  {
    this->Impl->Tags[i] = watched->AddObserver(events[i], this->Impl->Callback);
  }
}

ProgressObserver::~ProgressObserver()
{
  for (unsigned long tag : this->Impl->Tags)
  {
    this->Impl->Watched->RemoveObserver(tag);
  }
}

void ProgressObserver::Finish()
{
  if (this->Impl->Current)
  {
    this->Impl->Current->Finish();
    this->Impl->Current.reset();
  }
}
} // namespace dovr
