# Small internal pieces, one concept each; only the mapper is public.
set(private_classes
  vtkDOConeKernel
  vtkDODistributedOcclusion
  vtkDOEmptySpaceGrid
  vtkDOExtinctionVolume
  vtkDOInputAdaptor
  vtkDOLabelMap
  vtkDOLightVisibility
  vtkDOOcclusionBuffers
  vtkDOShaderPrograms
  vtkDOShaderSource
  vtkDOSliceGeometry
  vtkDOSweep
  vtkDOTransferFunctionTables
  vtkDOVolumeInput
  vtkDOVolumeTexture)

# GLSL sources live as real files in Shaders/ and become C strings here.
set(dovr_shaders
  vtkDOQuadVS
  vtkDOSliceVS
  vtkDOCommon
  vtkDOVolume
  vtkDOOcclusionFS
  vtkDOEyeFS
  vtkDOLightFS
  vtkDOCompositeFS)
set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS dovr_shaders)
  vtk_encode_string(
    INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/../Shaders/${shader}.glsl"
    NAME          "${shader}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(DOVR::DirectionalOcclusion
  CLASSES          vtkDirectionalOcclusionVolumeMapper vtkDirectionalOcclusionMultiVolume
  PRIVATE_CLASSES  ${private_classes}
  # Plain constants and a struct: installed, not wrapped (Python reads the
  # statistics through GetLastRenderStatistic(name)).
  NOWRAP_HEADERS   vtkDOLimits.h vtkDORenderStatistics.h
  SOURCES          ${shader_sources} vtkDOTextures.cxx vtkDOBlendParameters.cxx
                   vtkDORenderToImage.cxx
  PRIVATE_HEADERS  ${shader_headers} vtkDOTextures.h vtkDOBlendParameters.h vtkDOScalarNormalization.h vtkDOUniforms.h
                   vtkDOUploadProgress.h vtkDORenderToImage.h)
vtk_module_link(DOVR::DirectionalOcclusion PRIVATE glm::glm)
vtk_module_compile_options(DOVR::DirectionalOcclusion PRIVATE ${DOVR_WARNING_FLAGS})
# GetLastRenderStatistic(name): the statistics struct field by field, for Python.
vtk_module_sources(DOVR::DirectionalOcclusion
  PRIVATE vtkDirectionalOcclusionVolumeMapperStatistics.cxx)
