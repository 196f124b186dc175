// dovr-multivolume: a CT and its segmentation, overlapping, in one slice
// sweep (vtkDirectionalOcclusionMultiVolume), so each occludes and shadows
// the other. The segmentation is made here from the CT itself, as a label
// volume on a grid of its own (half the resolution, unsigned char labels:
// 1 bone above 300 HU, 2 dense bone above 1200 HU), coloured by label. The CT
// keeps only its skin. Labels interpolate linearly here, for smooth label
// surfaces (label 2 lies inside label 1, so no false label appears between
// them); SetInterpolationTypeToNearest shows the voxels instead.
//
// Usage: dovr-multivolume [--data DIR] [-o FILE.png] [--size W H] [--interactive]
//   --data DIR     folder with cranium_ct.mhd (default: dovr::DataDirectory(),
//                  as scripts/fetch-data.sh uses it)
//   -o FILE.png    where to write the picture (default: multivolume.png)
//   --size W H     window size (default: 512 512)
//   --interactive  open the viewer of dovr-render --interactive (keys: h)

#include "dovrDataDirectory.h"
#include "dovrInput.h"
#include "dovrPresets.h"
#include "dovrViewer.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDirectionalOcclusionMultiVolume.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkImageResample.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
int Usage(const std::string& message)
{
  std::cerr << "dovr-multivolume: " << message << "\n"
            << "Usage: dovr-multivolume [--data DIR] [-o FILE.png] [--size W H] [--interactive]\n";
  return 2;
}

// Labels on a grid of half the CT's resolution: 1 bone, 2 dense bone
// (teeth, the petrous bones).
vtkSmartPointer<vtkImageData> Segment(vtkImageData* ct)
{
  vtkNew<vtkImageResample> coarse;
  coarse->SetInputData(ct);
  coarse->SetMagnificationFactors(0.5, 0.5, 0.5);
  coarse->SetInterpolationModeToLinear();
  coarse->Update();
  vtkImageData* hu = coarse->GetOutput();
  auto labels = vtkSmartPointer<vtkImageData>::New();
  labels->CopyStructure(hu);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkDataArray* in = hu->GetPointData()->GetScalars();
  vtkDataArray* out = labels->GetPointData()->GetScalars();
  for (vtkIdType id = 0; id < labels->GetNumberOfPoints(); ++id)
  {
    const double v = in->GetComponent(id, 0);
    out->SetComponent(id, 0, v > 1200.0 ? 2.0 : (v > 300.0 ? 1.0 : 0.0));
  }
  return labels;
}
}

int main(int argc, char* argv[])
{
  std::string data = dovr::DataDirectory();
  std::string png = "multivolume.png";
  int width = 512, height = 512;
  bool interactive = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--data" && i + 1 < argc)
    {
      data = argv[++i];
    }
    else if (arg == "-o" && i + 1 < argc)
    {
      png = argv[++i];
    }
    else if (arg == "--size" && i + 2 < argc)
    {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
      if (width < 16 || height < 16 || width > 8192 || height > 8192)
      {
        return Usage("--size needs two numbers in [16, 8192]");
      }
    }
    else if (arg == "--interactive")
    {
      interactive = true;
    }
    else if (arg == "-h" || arg == "--help")
    {
      std::cout << "Usage: dovr-multivolume [--data DIR] [-o FILE.png] [--size W H] "
                   "[--interactive]\n";
      return 0;
    }
    else
    {
      return Usage("unknown argument '" + arg + "'");
    }
  }

  std::string error;
  vtkSmartPointer<vtkImageData> ct = dovr::ReadVolume(data + "/cranium_ct.mhd", error);
  if (!ct)
  {
    std::cerr << "dovr-multivolume: " << error << " (run scripts/fetch-data.sh)\n";
    return 1;
  }
  vtkSmartPointer<vtkImageData> labels = Segment(ct);

  // The CT's skin only: the skin preset without its bone.
  const double range[2] = { -1024.0, 3071.0 };
  vtkNew<vtkVolumeProperty> skin;
  dovr::ApplyTransferFunction(dovr::MakePreset("ct-skin", range), dovr::SmallestSpacing(ct), skin);
  vtkNew<vtkPiecewiseFunction> skinOpacity;
  skinOpacity->AddPoint(-1024.0, 0.0);
  skinOpacity->AddPoint(-650.0, 0.0);
  skinOpacity->AddPoint(-450.0, 0.12);
  skinOpacity->AddPoint(-250.0, 0.12);
  skinOpacity->AddPoint(-100.0, 0.0);
  skinOpacity->AddPoint(3071.0, 0.0);
  skin->SetScalarOpacity(skinOpacity);

  // Labels: a colour and opacity per label.
  vtkNew<vtkVolumeProperty> segmentation;
  vtkNew<vtkColorTransferFunction> labelColor;
  labelColor->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  labelColor->AddRGBPoint(1.0, 0.85, 0.2, 0.15);
  labelColor->AddRGBPoint(2.0, 1.0, 0.85, 0.2);
  vtkNew<vtkPiecewiseFunction> labelOpacity;
  labelOpacity->AddPoint(0.0, 0.0);
  labelOpacity->AddPoint(0.5, 0.0);
  labelOpacity->AddPoint(1.0, 0.8);
  labelOpacity->AddPoint(2.0, 0.9);
  segmentation->SetColor(labelColor);
  segmentation->SetScalarOpacity(labelOpacity);
  segmentation->SetScalarOpacityUnitDistance(dovr::SmallestSpacing(labels));
  segmentation->SetInterpolationTypeToLinear();

  vtkNew<vtkDirectionalOcclusionVolumeMapper> mapper;
  mapper->SetInputDataObject(0, ct);
  mapper->SetInputDataObject(1, labels);
  vtkNew<vtkVolume> ctVolume;
  ctVolume->SetProperty(skin);
  vtkNew<vtkVolume> labelVolume;
  labelVolume->SetProperty(segmentation);
  vtkNew<vtkDirectionalOcclusionMultiVolume> multi;
  multi->SetMapper(mapper);
  multi->SetVolume(ctVolume, 0);
  multi->SetVolume(labelVolume, 1);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->AddVolume(multi);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->SetWindowName("dovr-multivolume");
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Azimuth(30.0);
  camera->Zoom(1.3);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkRenderWindowInteractor> interactor;
  std::unique_ptr<dovr::Viewer> viewer;
  if (interactive)
  {
    interactor->SetRenderWindow(window);
    viewer = std::make_unique<dovr::Viewer>(
      renderer, multi, mapper, mapper, range, dovr::SmallestSpacing(ct), "ct-skin");
    viewer->SetUp(interactor);
  }
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(png.c_str());
  if (!dovr::UpdateQuietly(writer, error))
  {
    std::cerr << "dovr-multivolume: cannot write " << png << ": " << error << "\n";
    return 1;
  }
  std::cout << "wrote " << png << " (" << width << "x" << height
            << ", volumes=2, slices=" << mapper->GetLastRenderStatistics().NumberOfSlices << ")\n";
  if (interactive)
  {
    interactor->Start();
  }
  return 0;
}
