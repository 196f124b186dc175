# Accuracy tooling: a CPU reference renderer of the optical model
# (docs/shading.md, ../shared/docs/model.md eq. 1-4) and error metrics on linear
# float images. Independent of the OpenGL code path.

find_package(OpenEXR REQUIRED)
find_package(Threads REQUIRED)

add_library(dovrAccuracy STATIC
  dovrImageMetrics.cxx
  dovrReferenceRenderer.cxx
  dovrSyntheticVolumes.cxx
  vtkDOInputOnlyVolumeMapper.cxx)
target_include_directories(dovrAccuracy PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dovrAccuracy
  PUBLIC
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonMath
    VTK::RenderingCore
    VTK::RenderingVolume
  PRIVATE
    VTK::IOImage
    OpenEXR::OpenEXR
    Threads::Threads)
target_compile_options(dovrAccuracy PRIVATE ${DOVR_WARNING_FLAGS})
set_target_properties(dovrAccuracy PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Renders the reference of a scene to EXR + PNG (cached by a hash of the inputs).
add_executable(dovr-reference dovr-reference.cxx)
target_link_libraries(dovr-reference PRIVATE dovrAccuracy VTK::IOImage VTK::IOXML)
target_compile_options(dovr-reference PRIVATE ${DOVR_WARNING_FLAGS})
vtk_module_autoinit(TARGETS dovr-reference MODULES VTK::IOImage VTK::IOXML VTK::RenderingCore)

if (DOVR_BUILD_TESTING)
  add_executable(dovrAccuracyTests
    dovrAccuracyTests.cxx
    TestImageMetrics.cxx
    TestReferenceRenderer.cxx)
  target_link_libraries(dovrAccuracyTests PRIVATE dovrAccuracy VTK::IOImage)
  target_compile_options(dovrAccuracyTests PRIVATE ${DOVR_WARNING_FLAGS})
  vtk_module_autoinit(TARGETS dovrAccuracyTests MODULES VTK::IOImage VTK::RenderingCore)
  foreach (test IN ITEMS ImageMetrics ReferenceRenderer)
    add_test(NAME dovrAccuracy-${test} COMMAND dovrAccuracyTests ${test})
  endforeach ()
endif ()
