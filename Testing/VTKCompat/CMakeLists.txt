# VTK compatibility suite (docs/vtk-compat.md): VTK 9.2.6's TestGPURayCast*
# scenes that need no external data, rendered by vtkOpenGLGPUVolumeRayCastMapper
# and by this mapper in one process and compared.
add_executable(dovr-vtk-compat dovr-vtk-compat.cxx)
target_link_libraries(dovr-vtk-compat
  PRIVATE
    DOVR::DirectionalOcclusion
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersSources
    VTK::ImagingCore
    VTK::IOImage
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2)
target_compile_options(dovr-vtk-compat PRIVATE ${DOVR_WARNING_FLAGS})
vtk_module_autoinit(TARGETS dovr-vtk-compat
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

add_test(NAME dovr-vtk-compat
  COMMAND dovr-vtk-compat "${CMAKE_CURRENT_BINARY_DIR}/vtk-compat.md")
set_tests_properties(dovr-vtk-compat PROPERTIES
  LABELS vtkcompat
  TIMEOUT 300)
