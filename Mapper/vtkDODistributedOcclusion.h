/**
 * @class vtkDODistributedOcclusion
 * @brief Occlusion across processes: each MPI process draws its own piece of
 * a volume, and the straight lines' transmittance crosses the pieces.
 *
 * Along a straight line of cone direction k the transmittance is a product
 * over the pieces the line crosses, so each piece's factor is computed on its
 * own and the factors of the pieces in front are multiplied in
 * (docs/distributed.md). A frame takes two collective steps, in this order,
 * on every process of the controller:
 *
 * 1. ShareFacts: what each process knows before laying out its slices (its
 *    piece's extent and bounds, the level of detail it would pick). Every
 *    process then slices alike: the largest level of detail, the occlusion
 *    resolution picked at the pieces' joint centre, and lines named where
 *    they cross the reference update (the eye depth of that centre).
 * 2. ExchangeLines: each process sends the line states its piece alone
 *    leaves (1 - T_k per occlusion texel of its screen rectangle, and the
 *    lines' shift from the reference update), receives everyone's, and
 *    multiplies into F_k, per line, the factors of the pieces in front of its
 *    own for direction k. F_k goes to the GPU (IncomingTextures) for the
 *    sweep that draws the piece.
 *
 * A process that cannot draw this frame still takes part (Abstain), so no
 * process waits for one that returned early.
 */
#ifndef vtkDODistributedOcclusion_h
#define vtkDODistributedOcclusion_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOLimits.h"                    // for the most state targets
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDOOcclusionBuffers;
class vtkMultiProcessController;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDODistributedOcclusion : public vtkObject
{
public:
  static vtkDODistributedOcclusion* New();
  vtkTypeMacro(vtkDODistributedOcclusion, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController() const { return this->Controller; }

  /// Whether there are other processes to share with.
  bool IsActive() const;

  /// What one process brings to a frame.
  struct Facts
  {
    bool Valid = false;                         ///< it draws a piece this frame
    double LODFactor = 1.0;                     ///< the slices' spread it would pick
    int Extent[6] = { 0, -1, 0, -1, 0, -1 };    ///< its piece, point indices of the whole image
    double Bounds[6] = { 0, -1, 0, -1, 0, -1 }; ///< world bounds of its piece
  };

  /// Starts a frame: no collective step done yet.
  void BeginFrame();

  /**
   * Collective step 1. Returns false (with an error) when the communication
   * failed; then the frame draws the piece without the others' occlusion.
   */
  bool ShareFacts(const Facts& local);
  const std::vector<Facts>& GetAllFacts() const { return this->All; }
  ///@{
  /// Agreed over the processes that draw (after ShareFacts).
  double GetLODFactor() const { return this->LODFactor; }
  /// The world box around every piece; false when no process draws.
  bool GetJointBounds(double bounds[6]) const;
  ///@}

  /// How this process's piece sits in the frame, for the front tests.
  struct View
  {
    /// Index coordinates (of the whole image) to eye coordinates.
    double IndexToEye[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    bool Parallel = false;
    /// Lateral offset per unit depth of each direction (x, y), toward the viewer.
    std::vector<float> Lateral;
    /// Occlusion texel coordinates (texel m's centre at m + 1/2) to a frame
    /// the camera alone fixes: u = Origin + Scale t, with u the eye-space
    /// (x, y) over the depth (perspective) or (x, y) itself (parallel).
    /// Processes may project differently (IceT shifts each one's
    /// projection to its piece), so states travel in u.
    double Origin[2] = { 0.0, 0.0 };
    double Scale[2] = { 1.0, 1.0 };
    /// Eye depth of the reference update, where the lines are named.
    double ReferenceDepth = 1.0;
    /// Eye depths of this piece's first and last slices.
    double NearDepth = 0.0;
    double FarDepth = 0.0;
  };

  /**
   * Collective step 2. `stateSet` is the buffers' state set the sweep of
   * this piece alone left, `written` whether any of its updates ran,
   * `rect` its occlusion rectangle (texels) and `shifts` its lines' shift
   * from the reference update (texels, x and y per direction). Fills the
   * incoming textures; false (with an error) when the frame cannot use them.
   */
  bool ExchangeLines(vtkOpenGLRenderWindow* context, vtkDOOcclusionBuffers* buffers, int stateSet,
    bool written, const std::array<int, 4>& rect, const std::vector<double>& shifts,
    const View& view);

  /**
   * Where this piece's lines can hold its occlusion at the sweep's last
   * update: `footprint` (x0, y0, x1, y1 texels, the piece's screen
   * rectangle) swept by each direction's drift from the first update to the
   * last (`firstShifts` to the ExchangeLines shifts). Outside, a state is
   * only the spread of the updates' bilinear reads, not the piece's
   * material: the pieces beside this one leave it out. Set before
   * ExchangeLines.
   */
  void SetFootprint(const std::array<double, 4>& footprint, const std::vector<double>& firstShifts)
  {
    this->Footprint = footprint;
    this->FootprintShifts = firstShifts;
  }

  /// F_k textures, LineDirections / 4 of them (after ExchangeLines).
  vtkTextureObject* const* GetIncomingTextures() const { return this->IncomingPointers.data(); }

  /// Takes part in whatever collective steps of this frame are left, with nothing.
  void Abstain();

  /**
   * The plane of the index grid that separates piece `other` from piece
   * `self`, as an eye-space normal pointing toward `other`, and the eye
   * depth of the middle of `self`'s face on it; false when the pieces
   * overlap. A line leaving `self` toward the viewer meets `other` in front
   * only if it crosses the plane toward `other`: any separating plane
   * decides, as a line that crosses `other` at all crosses each of them.
   */
  static bool Separation(
    const int self[6], const int other[6], const View& view, double normal[3], double& faceDepth);
  /**
   * The line test toward a piece across the separating plane of eye-space
   * `normal` (Separation): the line of lateral offset (lx, ly) through
   * occlusion texel (m, n) runs toward that piece going toward the viewer
   * where g0 + gm m + gn n > 0. Returns whether the test depends on the
   * texel (a perspective camera).
   */
  static bool LineTest(const double normal[3], double faceDepth, const View& view, double lx,
    double ly, double& g0, double& gm, double& gn);

  /**
   * After ShareFacts: whether some other piece may have this one in front
   * of it for some line on a `width` x `height` texel buffer. When none has,
   * this piece's own lines need not be computed nor sent.
   */
  bool NeededBehind(const View& view, int width, int height) const;

  ///@{
  /// What the last frame's exchange cost this process.
  vtkGetMacro(BytesSent, double);
  vtkGetMacro(BytesReceived, double);
  vtkGetMacro(Messages, int);
  vtkGetMacro(ExchangeSeconds, double);
  /// Of ExchangeSeconds, the time inside the collective calls (transfer and
  /// waiting for the slowest process).
  vtkGetMacro(CommunicationSeconds, double);
  vtkGetMacro(PiecesInFront, int);
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDODistributedOcclusion();
  ~vtkDODistributedOcclusion() override;

private:
  vtkDODistributedOcclusion(const vtkDODistributedOcclusion&) = delete;
  void operator=(const vtkDODistributedOcclusion&) = delete;

  bool SendAndReceive(const std::vector<float>& mine, std::vector<float>& all,
    std::vector<vtkIdType>& lengths, std::vector<vtkIdType>& offsets);

  vtkSmartPointer<vtkMultiProcessController> Controller;
  std::vector<Facts> All;
  double LODFactor = 1.0;
  int Stage = 0; // collective steps done in this frame
  std::array<double, 4> Footprint{};
  std::vector<double> FootprintShifts;
  std::vector<float> Factors; // F_k of the last exchange, four directions a texel per target
  vtkNew<vtkTextureObject> Incoming[vtkDOLimits::MaximumNumberOfLineTargets];
  std::array<vtkTextureObject*, vtkDOLimits::MaximumNumberOfLineTargets> IncomingPointers{};
  double BytesSent = 0.0;
  double BytesReceived = 0.0;
  int Messages = 0;
  double ExchangeSeconds = 0.0;
  double CommunicationSeconds = 0.0;
  int PiecesInFront = 0;
};

#endif
