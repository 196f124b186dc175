# Soak run: randomized frames, checking OpenGL errors, the heap, VmRSS and live
# OpenGL objects (docs/soak.md). scripts/soak.sh runs thousands of frames; ctest
# runs a short one: a 128-frame warm-up, then 472 more frames sampled every
# 50, on a 32^3 volume (40 s to 90 s on 2 llvmpipe cores, docs/soak.md).
add_executable(dovr-soak dovr-soak.cxx)
target_link_libraries(dovr-soak
  PRIVATE
    DOVR::DirectionalOcclusion
    dovrSyntheticVolumes
    dovrProgress
    VTK::FiltersSources
    VTK::RenderingOpenGL2
    VTK::opengl
    VTK::glew)
target_compile_options(dovr-soak PRIVATE ${DOVR_WARNING_FLAGS})
vtk_module_autoinit(TARGETS dovr-soak MODULES VTK::RenderingOpenGL2)

add_test(NAME dovr-soak
  COMMAND dovr-soak --frames 600 --warmup 128 --every 50 --size 32)
set_tests_properties(dovr-soak PROPERTIES TIMEOUT 300 LABELS soak)
# Under ASan, once in three sanitized suites on 2026-12-18 (ctest -j2, not in
# runs alone), LeakSanitizer reported two 56-byte blocks calloc'ed from an
# address past the end of every loaded library (llvmpipe's JIT code, which
# has no frame pointers): Mesa's, not ours, but no suppression can name it.
# The soak runs alone in the sanitized tree, where that was not seen.
if (DOVR_SANITIZE)
  set_tests_properties(dovr-soak PROPERTIES RUN_SERIAL ON)
endif ()
