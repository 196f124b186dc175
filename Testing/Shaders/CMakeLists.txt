# Every shader variant the mapper can ask for, checked by glslangValidator
# (Debian's glslang-tools) at the GLSL version the shaders declare: Mesa's
# compiler accepts things other drivers refuse.
add_executable(dovr-shader-variants dovr-shader-variants.cxx)
target_link_libraries(dovr-shader-variants PRIVATE DOVR::DirectionalOcclusion)
target_compile_options(dovr-shader-variants PRIVATE ${DOVR_WARNING_FLAGS})

find_program(DOVR_GLSLANG_VALIDATOR glslangValidator)
if (DOVR_GLSLANG_VALIDATOR)
  add_test(NAME dovr-shader-variants
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestShaderVariants.sh"
      "$<TARGET_FILE:dovr-shader-variants>" "${DOVR_GLSLANG_VALIDATOR}"
      "${CMAKE_CURRENT_BINARY_DIR}/variants")
else ()
  message(WARNING "glslangValidator not found (Debian: glslang-tools): "
    "the shader-variant test is left out")
endif ()
