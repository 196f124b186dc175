# Accuracy tooling: a CPU reference renderer of the optical model
# (docs/model.md equations (1)-(4), conventions of docs/shading.md) and error
# metrics on linear float images. Independent of the OpenGL code path.

# Volumes made in code (soft ball, plate and backdrop, Marschner-Lobb): plain
# VTK, built whatever DOVR_BUILD_ACCURACY says, for the tests and the soak.
add_library(dovrSyntheticVolumes STATIC dovrSyntheticVolumes.cxx)
target_include_directories(dovrSyntheticVolumes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dovrSyntheticVolumes PUBLIC VTK::CommonCore VTK::CommonDataModel)
target_compile_options(dovrSyntheticVolumes PRIVATE ${DOVR_WARNING_FLAGS})
set_target_properties(dovrSyntheticVolumes PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The progress line of the command-line tools (dovrProgress.h): dovr-render,
# dovr-reference, the benchmarks and the soak. Also built without
# DOVR_BUILD_ACCURACY, for the soak.
add_library(dovrProgress STATIC dovrProgress.cxx)
target_include_directories(dovrProgress PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dovrProgress PRIVATE VTK::CommonCore)
target_compile_options(dovrProgress PRIVATE ${DOVR_WARNING_FLAGS})
set_target_properties(dovrProgress PROPERTIES POSITION_INDEPENDENT_CODE ON)

if (NOT DOVR_BUILD_ACCURACY)
  return ()
endif ()

# The metrics read and write EXR (dovrImageMetrics.cxx, the reference's cache):
# the only use of OpenEXR in Accuracy/.
find_package(OpenEXR REQUIRED)
find_package(Threads REQUIRED)

add_library(dovrAccuracy STATIC
  dovrImageMetrics.cxx
  dovrReferenceRenderer.cxx
  vtkDOInputOnlyVolumeMapper.cxx)
target_include_directories(dovrAccuracy PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dovrAccuracy
  PUBLIC
    dovrSyntheticVolumes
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
target_link_libraries(dovr-reference PRIVATE dovrAccuracy dovrProgress VTK::IOImage VTK::IOXML)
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
