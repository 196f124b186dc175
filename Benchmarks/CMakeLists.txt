# Run time against error: the DO mapper's two occlusion modes and VTK's ray
# caster, each against the CPU reference of the model (Accuracy/). A program,
# not a test: run it with scripts/bench-accuracy.sh.
add_executable(dovr-accuracy-bench dovrAccuracyBenchmark.cxx)
target_link_libraries(dovr-accuracy-bench
  PRIVATE
    DOVR::DirectionalOcclusion
    dovrAccuracy
    dovrExampleSupport
    dovrProgress
    VTK::RenderingVolumeOpenGL2
    VTK::RenderingOpenGL2
    VTK::IOImage
    VTK::ChartsCore
    VTK::ViewsContext2D
    VTK::RenderingContextOpenGL2
    VTK::opengl
    VTK::glew)
target_compile_options(dovr-accuracy-bench PRIVATE ${DOVR_WARNING_FLAGS})
vtk_module_autoinit(TARGETS dovr-accuracy-bench
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingContextOpenGL2
    VTK::IOImage)

# Large volumes (bricking): first-frame and per-frame time and peak memory. A
# program, not a test: run it with scripts/bench-large.sh.
add_executable(dovr-large-bench dovr-large-bench.cxx)
target_link_libraries(dovr-large-bench
  PRIVATE
    DOVR::DirectionalOcclusion
    dovrProgress
    VTK::RenderingOpenGL2
    VTK::opengl
    VTK::glew)
target_compile_options(dovr-large-bench PRIVATE ${DOVR_WARNING_FLAGS})
vtk_module_autoinit(TARGETS dovr-large-bench MODULES VTK::RenderingOpenGL2)

# What each kind of skipping saves, and that it leaves the picture alone. A
# program, not a test: run it with scripts/bench-skip.sh.
add_executable(dovr-skip-bench dovr-skip-bench.cxx)
target_link_libraries(dovr-skip-bench
  PRIVATE
    DOVR::DirectionalOcclusion
    dovrAccuracy
    dovrExampleSupport
    VTK::RenderingOpenGL2
    VTK::opengl
    VTK::glew)
target_compile_options(dovr-skip-bench PRIVATE ${DOVR_WARNING_FLAGS})
vtk_module_autoinit(TARGETS dovr-skip-bench MODULES VTK::RenderingOpenGL2 VTK::IOImage)

# What more volumes (one multi-volume) and more components cost, on one
# screen footprint. A program, not a test: run it with scripts/bench-multi.sh.
add_executable(dovr-multi-bench dovr-multi-bench.cxx)
target_link_libraries(dovr-multi-bench
  PRIVATE
    DOVR::DirectionalOcclusion
    dovrExampleSupport
    VTK::RenderingOpenGL2
    VTK::opengl
    VTK::glew)
target_compile_options(dovr-multi-bench PRIVATE ${DOVR_WARNING_FLAGS})
vtk_module_autoinit(TARGETS dovr-multi-bench MODULES VTK::RenderingOpenGL2 VTK::IOImage)
