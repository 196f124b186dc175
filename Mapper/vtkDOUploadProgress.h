/**
 * @class vtkDOUploadProgress
 * @brief The mapper's ProgressEvent over one volume upload: the pieces of
 * work (finite range, conversion to float and 3D texture, empty-space grid,
 * extinction volume) as one fraction that rises from 0 to exactly 1.
 *
 * A first upload of a large volume takes seconds; VTK and ParaView
 * applications show vtkAlgorithm progress (vtkCommand::ProgressEvent, a
 * double* in [0, 1]), so the mapper, a vtkAlgorithm, reports it through its
 * own UpdateProgress. The pieces announce their work first (AddWork, in
 * voxel-sized units, so that each volume and piece gets the share of the
 * time it takes) and report it as they go (Advance). Begin fires StartEvent
 * and progress 0, End progress 1 and EndEvent; both do nothing when no work
 * was announced (a frame without upload fires no event). Reports closer than
 * a hundredth apart are dropped, so a volume of any size fires at most about
 * a hundred events. Only on the thread that renders: VTK observers are not
 * thread-safe, so parallel pieces report between their parallel sections.
 * (When the mapper's input changed, VTK's executive has run the mapper's
 * pipeline request before, with its own StartEvent, 0, 1 and EndEvent.)
 */

#ifndef vtkDOUploadProgress_h
#define vtkDOUploadProgress_h

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkSMPTools.h"

#include <algorithm> // for std::min

class vtkDOUploadProgress
{
public:
  /// Reports through `reporter`'s UpdateProgress (the mapper).
  explicit vtkDOUploadProgress(vtkAlgorithm* reporter)
    : Reporter(reporter)
  {
  }

  /// Ends the progress (at 1.0) if it was begun: also on early returns.
  ~vtkDOUploadProgress() { this->End(); }

  vtkDOUploadProgress(const vtkDOUploadProgress&) = delete;
  vtkDOUploadProgress& operator=(const vtkDOUploadProgress&) = delete;

  /// Announces `units` more work (before Begin).
  void AddWork(double units) { this->Total += std::max(0.0, units); }

  /// StartEvent and progress 0, when any work was announced.
  void Begin()
  {
    if (this->Active || !(this->Total > 0.0) || !this->Reporter)
    {
      return;
    }
    this->Active = true;
    this->Done = 0.0;
    this->Reported = 0.0;
    this->Reporter->InvokeEvent(vtkCommand::StartEvent, nullptr);
    this->Reporter->UpdateProgress(0.0);
  }

  /// `units` of the announced work done. Never reports 1 (End does).
  void Advance(double units)
  {
    if (!this->Active)
    {
      return;
    }
    this->Done += units;
    const double fraction = std::min(1.0, this->Done / this->Total);
    if (fraction >= this->Reported + MinimumStep && fraction < 1.0)
    {
      this->Reported = fraction;
      this->Reporter->UpdateProgress(fraction);
    }
  }

  /// Progress 1 and EndEvent, once, if begun.
  void End()
  {
    if (!this->Active)
    {
      return;
    }
    this->Active = false;
    this->Total = 0.0;
    this->Reporter->UpdateProgress(1.0);
    this->Reporter->InvokeEvent(vtkCommand::EndEvent, nullptr);
  }

  /// Whether reports reach the mapper now (between Begin and End).
  bool IsActive() const { return this->Active; }

  /**
   * vtkSMPTools::For over [0, n) for a piece of per-voxel work whose items
   * cost `unitsPerItem` each: with an active `progress`, in Parts ranges one
   * after the other, advancing it after each (from this thread); otherwise
   * in one.
   */
  template<typename Functor>
  static void For(vtkDOUploadProgress* progress, vtkIdType n, double unitsPerItem, Functor&& body)
  {
    const vtkIdType parts = progress && progress->IsActive() ? std::min<vtkIdType>(Parts, n) : 1;
    for (vtkIdType p = 0; p < parts; ++p)
    {
      const vtkIdType first = n * p / parts, end = n * (p + 1) / parts;
      vtkSMPTools::For(first, end, body);
      if (progress)
      {
        progress->Advance(unitsPerItem * static_cast<double>(end - first));
      }
    }
  }

  /**
   * For over the rows (along x) of a grid of blocks[0] x blocks[1] x
   * blocks[2] blocks covering a volume of dims voxels, each voxel costing
   * `unitsPerVoxel`: body(bj, bk) for the row of blocks (., bj, bk).
   */
  template<typename Functor>
  static void ForBlockRows(vtkDOUploadProgress* progress, const int dims[3], const int blocks[3],
    double unitsPerVoxel, Functor&& body)
  {
    const double voxelsPerRow = static_cast<double>(dims[0]) * dims[1] * dims[2] /
      (static_cast<double>(blocks[1]) * blocks[2]);
    For(progress, static_cast<vtkIdType>(blocks[1]) * blocks[2], unitsPerVoxel * voxelsPerRow,
      [&](vtkIdType firstRow, vtkIdType endRow)
      {
        for (vtkIdType row = firstRow; row < endRow; ++row)
        {
          body(static_cast<int>(row % blocks[1]), static_cast<int>(row / blocks[1]));
        }
      });
  }

  /// Smallest rise between two reports.
  static constexpr double MinimumStep = 0.01;

  /// Ranges a reporting For runs one after the other.
  static constexpr vtkIdType Parts = 16;

  ///@{
  /**
   * Work of each piece per voxel and component: about its nanoseconds on a
   * 512^3 unsigned short volume (Mesa llvmpipe, 2 cores, VTK's Sequential
   * SMP backend). The finite range, the texture's allocation, its
   * conversion and upload, the empty-space grid's block ranges and the
   * extinction volume's block means (one component only, and only when
   * the occlusion passes are coarse).
   */
  static constexpr double RangeCost = 2.5;
  static constexpr double AllocationCost = 2.5;
  static constexpr double TextureCost = 6.0;
  static constexpr double GridCost = 3.0;
  static constexpr double ExtinctionCost = 6.0;
  ///@}

private:
  vtkAlgorithm* Reporter;
  double Total = 0.0;
  double Done = 0.0;
  double Reported = 0.0;
  bool Active = false;
};

#endif
