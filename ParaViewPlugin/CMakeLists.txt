# ParaView plugin: the "Directional Occlusion" volume representation.
# Built by the top-level CMakeLists.txt when find_package(ParaView) succeeds.
paraview_add_plugin(DirectionalOcclusionPlugin
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES DOVR::DirectionalOcclusionRepresentation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  XML_DOCUMENTATION OFF)
