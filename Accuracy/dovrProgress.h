/**
 * @file dovrProgress.h
 * @brief The progress line of the command-line tools (dovr-render,
 * dovr-reference, the benchmarks, the soak) on stderr.
 *
 * On a terminal (isatty(stderr)) one line, rewritten in place with '\r' at
 * most ten times a second: the label, the items done when they are counted
 * ("frame 3 of 10"), the percentage and the estimated time left, e.g.
 *
 *     reference ct 128x128  42%  ETA 1m12s
 *
 * finished by a last "100%  done in 3.2s" and a newline. Elsewhere (a pipe,
 * a file, a CI log) plain lines instead, one each time the work passes
 * another tenth (so at most eleven, or one per item when there are fewer
 * than ten), the last "100%  done in 3.2s"; never a '\r'. With a delay,
 * nothing at all is shown of work that ends sooner (reading a small file).
 * The lines go to the C stream stderr, not std::cerr, which the tools
 * redirect while VTK readers run to catch their messages.
 *
 * Advance and Set may be called from any thread at once (an atomic count;
 * whichever caller finds the line due draws it, the others go on).
 */

#ifndef dovrProgress_h
#define dovrProgress_h

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

class vtkObject;

namespace dovr
{
class Progress
{
public:
  /// How the progress shows: by isatty(stderr), or as given (tests).
  enum class Style
  {
    Automatic,
    Terminal,
    Plain
  };

  /**
   * Work of `total` items (frames, rows; or 1000 for a fraction through
   * SetFraction). A non-empty `unit` shows the count ("frame 3 of 10").
   * Nothing shows before `delaySeconds` have passed.
   */
  Progress(std::string label, long long total, std::string unit = std::string(),
    double delaySeconds = 0.0, Style style = Style::Automatic, std::FILE* stream = stderr);

  /// Finish()es a progress that was not: a partial line ends with a newline.
  ~Progress();

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// `items` more done (thread-safe).
  void Advance(long long items = 1);

  /// `done` items done in all (thread-safe; never goes back).
  void Set(long long done);

  /// A fraction in [0, 1] of the total done (thread-safe; never goes back).
  void SetFraction(double fraction);

  /// A new label from the next line on (e.g. the next scene).
  void SetLabel(const std::string& label);

  /**
   * All done: the final line ("100%  done in 3.2s") and a newline, if the
   * progress was shown at all. Later calls do nothing.
   */
  void Finish();

  /**
   * All done, without the final line: a terminal line is taken away (work
   * whose result line follows at once, such as a table row).
   */
  void Dismiss();

  /**
   * Takes a terminal line away (before other output to the terminal, such
   * as a result line on stdout); the next update draws it again.
   */
  void Clear();

  /**
   * On a terminal, redraw the line four times a second even without
   * updates (the elapsed time while no estimate can be made), so that work
   * which reports rarely still shows it is running: vtkMetaImageReader
   * reports 0, then 1. Stops at Finish or destruction.
   */
  void KeepAlive();

  /// Whether this progress draws a terminal line ('\r') or plain lines.
  bool IsTerminal() const { return this->Terminal; }

  /// Whether stderr is a terminal (the Automatic style's choice).
  static bool StderrIsTerminal();

  /// "12s", "1m12s", "2h05m".
  static std::string FormatDuration(double seconds);

private:
  void Update(bool final);
  void StopKeepingAlive();
  std::string Text(long long done, double elapsed, bool final) const;
  void Write(const std::string& text);

  std::string Label;
  const std::string Unit;
  const long long Total;
  const double Delay;
  const bool Terminal;
  std::FILE* const Stream;
  const std::chrono::steady_clock::time_point Start;

  std::atomic<long long> Done{ 0 };
  std::mutex Mutex;         // the fields below and the stream
  bool Shown = false;       // anything drawn yet
  bool LineVisible = false; // a terminal line without its newline
  bool Finished = false;
  int PlainTenth = -1; // the last tenth a plain line was written for
  double LastDraw = -1.0;
  size_t LastLength = 0;

  std::thread Ticker; // KeepAlive's
  std::mutex TickMutex;
  std::condition_variable Wake;
  bool StopTicking = false;
};

/**
 * Shows the progress events of a VTK object (vtkCommand::ProgressEvent with
 * a double* in [0, 1], between StartEvent and EndEvent: a reader's, or the
 * directional-occlusion mapper's volume upload) as a Progress of `label`,
 * nothing of work shorter than `delaySeconds`. `perRun`: each StartEvent ..
 * EndEvent run is a progress of its own, finished at its EndEvent (the
 * mapper, whose pipeline request and upload are two runs); otherwise one
 * progress over all events, finished by Finish() (a reader, whose failure
 * is known only after its update: then it is not "done").
 */
class ProgressObserver
{
public:
  ProgressObserver(vtkObject* watched, std::string label, double delaySeconds, bool perRun);
  /// Removes the observers; a progress not finished ends without "done".
  ~ProgressObserver();

  ProgressObserver(const ProgressObserver&) = delete;
  ProgressObserver& operator=(const ProgressObserver&) = delete;

  /// Finishes the current progress ("done"), if any.
  void Finish();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
} // namespace dovr

#endif
