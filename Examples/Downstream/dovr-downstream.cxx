// Renders VTK's wavelet source with the directional-occlusion mapper off
// screen, writes the picture to the PNG named on the command line, and exits
// 1 unless the middle shows the volume and the corners the background.
#include <vtkColorTransferFunction.h>
#include <vtkDirectionalOcclusionVolumeMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRTAnalyticSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <iostream>

int main(int argc, char* argv[])
{
  vtkNew<vtkRTAnalyticSource> source; // scalars about 40 to 280
  source->SetWholeExtent(-32, 32, -32, 32, -32, 32);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(100.0, 0.0);
  opacity->AddPoint(280.0, 0.8);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(100.0, 0.3, 0.5, 1.0);
  colour->AddRGBPoint(280.0, 1.0, 0.8, 0.5);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(colour);

  vtkNew<vtkDirectionalOcclusionVolumeMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetConeAngle(30.0);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(128, 128);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  const double centre = image->GetScalarComponentAsDouble(64, 64, 0, 0) +
    image->GetScalarComponentAsDouble(64, 64, 0, 2);
  const double corner = image->GetScalarComponentAsDouble(0, 0, 0, 0) +
    image->GetScalarComponentAsDouble(127, 127, 0, 2);
  std::cout << "dovr-downstream: " << mapper->GetLastRenderStatistics().NumberOfSlices
            << " slices, centre " << centre << ", corners " << corner << "\n";
  if (argc > 1)
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(argv[1]);
    writer->Write();
  }
  return centre > 20.0 && corner == 0.0 ? 0 : 1;
}
