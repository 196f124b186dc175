# The installed CMake package: <prefix>/${CMAKE_INSTALL_LIBDIR}/cmake/dovr holds
# dovr-config.cmake (from dovr-config.cmake.in), its version file, and what
# vtk_module_build and vtk_module_wrap_python export there (targets, module
# properties). find_package(DOVR CONFIG) then gives DOVR::DirectionalOcclusion
# and finds the VTK it needs. Only the install tree is a package: the build
# tree has no dovr-config.cmake, so nothing can pick it up by mistake.
# Included at the end of the top-level CMakeLists.txt.

include(CMakePackageConfigHelpers)

set(dovr_config_package "${PROJECT_NAME}") # vtk_module_build's PACKAGE
set(dovr_config_destination "${CMAKE_INSTALL_LIBDIR}/cmake/dovr")

# The VTK modules the mapper's module depends on, public and private: the
# config finds VTK with these as COMPONENTS.
set(dovr_config_vtk_components)
foreach (dovr_property IN ITEMS INTERFACE_vtk_module_depends INTERFACE_vtk_module_private_depends)
  vtk_module_get_property(DOVR::DirectionalOcclusion
    PROPERTY "${dovr_property}"
    VARIABLE dovr_depends)
  foreach (dovr_depend IN LISTS dovr_depends)
    if (dovr_depend MATCHES "^VTK::(.+)$")
      list(APPEND dovr_config_vtk_components "${CMAKE_MATCH_1}")
    endif ()
  endforeach ()
endforeach ()
list(REMOVE_DUPLICATES dovr_config_vtk_components)

# find_package calls of the modules (vtk_module_find_package), for the config.
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${dovr_config_destination}"
  FILE_NAME         "${dovr_config_package}-vtk-module-find-packages.cmake"
  MODULES           ${dovr_modules})

set(dovr_config_python_destination "")
if (TARGET dovrDirectionalOcclusionPython)
  set(dovr_config_python_destination "${DOVR_PYTHON_DESTINATION}")
endif ()
set(dovr_config_plugin_file "")
if (TARGET DirectionalOcclusionPlugin)
  set(dovr_config_plugin_file "${dovr_plugin_dir}/DirectionalOcclusionPlugin.so")
endif ()

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/dovr-config.cmake.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/dovr-package/dovr-config.cmake"
  INSTALL_DESTINATION "${dovr_config_destination}"
  PATH_VARS dovr_config_python_destination dovr_config_plugin_file)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/CMakeFiles/dovr-package/dovr-config-version.cmake"
  VERSION       "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/CMakeFiles/dovr-package/dovr-config.cmake"
    "${CMAKE_BINARY_DIR}/CMakeFiles/dovr-package/dovr-config-version.cmake"
  DESTINATION "${dovr_config_destination}"
  COMPONENT   development)
