# dovr-render: command-line renderer for the directional-occlusion mapper and
# VTK's GPU ray caster (see dovr-render --help).

# Readers and transfer-function presets, shared with the benchmarks, and the
# interactive viewer of dovr-render --interactive (dovrViewer.h), shared with
# its test (Testing/Cxx/TestDOViewerInteraction.cxx).
add_library(dovrExampleSupport STATIC
  dovrApplyTransferFunction.cxx
  dovrDataDirectory.h
  dovrInput.cxx
  dovrInput.h
  dovrPresets.cxx
  dovrPresets.h
  dovrVolumeHeaders.cxx
  dovrVolumeHeaders.h
  dovrViewer.cxx
  dovrViewer.h)
target_include_directories(dovrExampleSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dovrExampleSupport
  PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
  PRIVATE
    DOVR::DirectionalOcclusion
    dovrProgress
    VTK::CommonExecutionModel
    VTK::ImagingCore
    VTK::IOImage
    VTK::IOXML
    VTK::InteractionStyle
    VTK::InteractionWidgets
    VTK::RenderingFreeType
    VTK::RenderingOpenGL2
    VTK::RenderingVolume)
target_compile_options(dovrExampleSupport PRIVATE ${DOVR_WARNING_FLAGS})

# Only dovr-render writes EXR (--exr, dovrExrWriter.cxx).
find_package(OpenEXR REQUIRED)
add_executable(dovr-render
  dovr-render.cxx
  dovrExrWriter.cxx
  dovrExrWriter.h
  dovrOptions.cxx
  dovrOptions.h)

# Only the reader modules needed: linking VTK::IOMPIImage would let the
# object factory hand out an MPI nrrd reader (docs/datasets.md).
set(dovr_render_vtk_modules
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::ImagingCore
  VTK::IOImage
  VTK::IOXML
  VTK::InteractionStyle
  VTK::InteractionWidgets
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2
  VTK::opengl
  VTK::glew)

target_link_libraries(dovr-render
  PRIVATE
    DOVR::DirectionalOcclusion
    dovrExampleSupport
    dovrProgress
    ${dovr_render_vtk_modules}
    OpenEXR::OpenEXR)
target_compile_definitions(dovr-render
  PRIVATE
    "DOVR_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_compile_options(dovr-render PRIVATE ${DOVR_WARNING_FLAGS})

vtk_module_autoinit(
  TARGETS dovr-render
  MODULES ${dovr_render_vtk_modules})

# dovr-multivolume: a CT and a segmentation made from it, in one multi-volume.
add_executable(dovr-multivolume dovr-multivolume.cxx)
target_link_libraries(dovr-multivolume
  PRIVATE
    DOVR::DirectionalOcclusion
    dovrExampleSupport
    ${dovr_render_vtk_modules})
target_compile_options(dovr-multivolume PRIVATE ${DOVR_WARNING_FLAGS})
vtk_module_autoinit(
  TARGETS dovr-multivolume
  MODULES ${dovr_render_vtk_modules})

install(TARGETS dovr-render dovr-multivolume RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
set_target_properties(dovr-render dovr-multivolume PROPERTIES
  INSTALL_RPATH "${DOVR_INSTALL_BIN_RPATH}")

if (DOVR_BUILD_TESTING)
  # Good and bad command lines; the script says what each case checks.
  add_test(NAME dovr-render-cli
    COMMAND bash "${PROJECT_SOURCE_DIR}/Testing/CLI/TestDovrRender.sh" "$<TARGET_FILE:dovr-render>")
  set_tests_properties(dovr-render-cli PROPERTIES TIMEOUT 300)
  add_test(NAME dovr-multivolume-cli
    COMMAND bash "${PROJECT_SOURCE_DIR}/Testing/CLI/TestDovrMultivolume.sh"
      "$<TARGET_FILE:dovr-multivolume>")
  set_tests_properties(dovr-multivolume-cli PROPERTIES TIMEOUT 300)
  # Headers that claim more than their data holds, truncated data files, the
  # new mapper options (Testing/CLI/TestDovrInput.sh says what each checks).
  add_test(NAME dovr-render-input
    COMMAND bash "${PROJECT_SOURCE_DIR}/Testing/CLI/TestDovrInput.sh" "$<TARGET_FILE:dovr-render>")
  set_tests_properties(dovr-render-input PROPERTIES TIMEOUT 300)
  # Progress on stderr: plain lines when it is a file or pipe, one line
  # redrawn with \r on a terminal (Testing/CLI/TestDovrProgress.sh).
  add_test(NAME dovr-render-progress
    COMMAND bash "${PROJECT_SOURCE_DIR}/Testing/CLI/TestDovrProgress.sh" "$<TARGET_FILE:dovr-render>")
  set_tests_properties(dovr-render-progress PROPERTIES TIMEOUT 120)
  # dovr-render --print-data-dir and scripts/common.sh's dovr_data_dir agree.
  add_test(NAME dovr-data-dir
    COMMAND bash "${PROJECT_SOURCE_DIR}/Testing/CLI/TestDataDirectory.sh" "$<TARGET_FILE:dovr-render>"
      "${PROJECT_SOURCE_DIR}/scripts/common.sh")

  # The fuzz targets (Testing/Fuzz) without libFuzzer, replayed over their
  # seeds and the inputs that once crashed them; scripts/run-fuzz.sh fuzzes.
  foreach (fuzz_target IN ITEMS TransferFunction:tf CommandLine:cli VolumeHeaders:headers)
    string(REPLACE ":" ";" fuzz_target "${fuzz_target}")
    list(GET fuzz_target 0 fuzz_name)
    list(GET fuzz_target 1 fuzz_dir)
    add_executable(dovr-fuzz-replay-${fuzz_dir}
      "${PROJECT_SOURCE_DIR}/Testing/Fuzz/Fuzz${fuzz_name}.cxx"
      "${PROJECT_SOURCE_DIR}/Testing/Fuzz/FuzzReplayMain.cxx"
      dovrOptions.cxx
      dovrPresets.cxx
      dovrVolumeHeaders.cxx)
    target_include_directories(dovr-fuzz-replay-${fuzz_dir} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_compile_options(dovr-fuzz-replay-${fuzz_dir} PRIVATE ${DOVR_WARNING_FLAGS})
    add_test(NAME dovr-fuzz-replay-${fuzz_dir}
      COMMAND dovr-fuzz-replay-${fuzz_dir}
        "${PROJECT_SOURCE_DIR}/Testing/Fuzz/corpus/${fuzz_dir}"
        "${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions/${fuzz_dir}")
  endforeach ()
endif ()
