# Python wrapping of the mapper's module: the package `dovr`
#   from dovr import vtkDirectionalOcclusionVolumeMapper, vtkDirectionalOcclusionMultiVolume
# for the Python that ParaView's VTK was built for (Debian's /usr/bin/python3,
# which pvpython and pvbatch embed too). It lands in
# <build>/${DOVR_PYTHON_DESTINATION}/dovr and installs to
# <prefix>/${DOVR_PYTHON_DESTINATION}/dovr: that folder's parent goes on
# PYTHONPATH. The extension module finds the mapper's library through its
# RPATH ($ORIGIN/../../.. installed), VTK's in the system's library folder.

# VTK's Python component finds the Python3 it was built with (3.11; the
# top-level CMakeLists.txt points Python3_EXECUTABLE at VTK's prefix).
find_package(VTK REQUIRED
  COMPONENTS Python WrappingPythonCore
  PATHS "${DOVR_VTK_DIR}"
  NO_DEFAULT_PATH)

if (IS_ABSOLUTE "${DOVR_PYTHON_DESTINATION}")
  message(FATAL_ERROR "DOVR_PYTHON_DESTINATION must be relative to the install prefix, "
    "not '${DOVR_PYTHON_DESTINATION}'")
endif ()

vtk_module_wrap_python(
  MODULES             ${dovr_modules}
  TARGET              DOVR::dovrpython
  WRAPPED_MODULES     dovr_python_wrapped
  PYTHON_PACKAGE      dovr
  BUILD_STATIC        OFF
  MODULE_DESTINATION  "${DOVR_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/dovr"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/dovr")
if (NOT "DOVR::DirectionalOcclusion" IN_LIST dovr_python_wrapped)
  message(FATAL_ERROR "vtk_module_wrap_python did not wrap DOVR::DirectionalOcclusion")
endif ()

# The package's __init__.py beside the extension module, in the build tree and
# the install.
set(dovr_python_init "${CMAKE_BINARY_DIR}/${DOVR_PYTHON_DESTINATION}/dovr/__init__.py")
add_custom_command(
  OUTPUT  "${dovr_python_init}"
  COMMAND "${CMAKE_COMMAND}" -E copy_if_different
          "${CMAKE_CURRENT_SOURCE_DIR}/dovr/__init__.py" "${dovr_python_init}"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/dovr/__init__.py"
  COMMENT "Copying the dovr package's __init__.py")
add_custom_target(dovr-python-package ALL DEPENDS "${dovr_python_init}")
install(
  FILES       dovr/__init__.py
  DESTINATION "${DOVR_PYTHON_DESTINATION}/dovr"
  COMPONENT   python)
