/**
 * @struct vtkDORenderStatistics
 * @brief What the last render of a vtkDirectionalOcclusionVolumeMapper did:
 * counters for tests, benchmarks and applications that show them.
 *
 * Per-frame fields are reset at the start of every Render; the counts of
 * uploads, table builds and compiled programs accumulate over the mapper's
 * life.
 */

#ifndef vtkDORenderStatistics_h
#define vtkDORenderStatistics_h

struct vtkDORenderStatistics
{
  /// Slices drawn (0 when nothing was drawn).
  int NumberOfSlices = 0;
  /// Distance between slices, world units (the level of detail included).
  double SampleDistance = 0.0;
  /// Spread of the slices under interactive level of detail (1: full quality).
  double LODFactor = 1.0;
  /// Pixels per occlusion texel and near-field slabs this frame used (what
  /// the automatic settings chose; 1 and 0 without occlusion passes).
  int OcclusionImageSampleDistance = 1;
  int NearFieldSlices = 0;
  /// Whether the eye pass classified slabs pre-integrated.
  bool PreIntegrated = false;
  /// Eye and occlusion passes drawn.
  int EyePasses = 0;
  int OcclusionPasses = 0;
  /// Screen-rectangle area times slices, summed over the eye passes.
  double PixelSlices = 0.0;
  /// Slices not drawn because every ray had stopped.
  int SkippedSlices = 0;
  /// Straight-line occlusion updates and eye passes skipped because their
  /// slabs were empty everywhere (EmptySpaceSkipping).
  int SkippedOcclusionUpdates = 0;
  int SkippedEyePasses = 0;
  /// Lights with a visibility volume this frame (docs/lights.md), and the
  /// layers of those volumes filled (0 when every volume was still valid).
  int ShadowingLights = 0;
  int LightLayers = 0;
  /// Empty-space blocks: fully transparent ones, and all of them.
  int EmptyBlocks = 0;
  int Blocks = 0;
  /// Bricks of the first volume's texture (0 before the first upload).
  int Bricks = 0;
  /// Bytes of the volume textures this process holds (the scalars as floats).
  double VolumeTextureBytes = 0.0;
  /// Occlusion shared across processes (SetController): processes in the
  /// frame (0: not shared), pieces in front of this one for some direction,
  /// the exchange's bytes sent and received, messages (point to point, as
  /// all-gathers of P processes cost P - 1 each) and seconds (communication
  /// and the product of the factors, read-back and upload included), and the
  /// seconds of the pass computing this piece's own line states.
  int SharingProcesses = 0;
  int PiecesInFront = 0;
  double ExchangeBytesSent = 0.0;
  double ExchangeBytesReceived = 0.0;
  int ExchangeMessages = 0;
  double ExchangeSeconds = 0.0;
  double CommunicationSeconds = 0.0; ///< of ExchangeSeconds, inside the collectives (waits too)
  double OwnLinesSeconds = 0.0;
  /// Pass programs compiled by this render, and those kept compiled after it.
  int ProgramsCompiled = 0;
  int CachedPrograms = 0;
  /// Wall-clock seconds the render took (also the mapper's TimeToDraw).
  double Seconds = 0.0;
  /// Since the mapper was made: volume uploads, transfer-function table
  /// builds, pass programs compiled.
  int TotalVolumeUploads = 0;
  int TotalTableBuilds = 0;
  int TotalProgramsCompiled = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkDORenderStatistics.h
