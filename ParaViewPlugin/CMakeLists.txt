# ParaView plugin: the "Directional Occlusion" volume representation.
# Built by the top-level CMakeLists.txt when find_package(ParaView) succeeds.
# With the Python package built, the plugin embeds dovr/__init__.py, which
# makes `import dovr` work after LoadPlugin without PYTHONPATH.
set(dovr_plugin_python)
if (TARGET dovrDirectionalOcclusionPython)
  set(dovr_plugin_python PYTHON_MODULES dovr/__init__.py)
endif ()
paraview_add_plugin(DirectionalOcclusionPlugin
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES DOVR::DirectionalOcclusionRepresentation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  ${dovr_plugin_python}
  XML_DOCUMENTATION OFF)
