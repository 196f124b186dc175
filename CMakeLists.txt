cmake_minimum_required(VERSION 3.16)
project(DirectionalOcclusion VERSION 0.1.0 LANGUAGES C CXX)

# Slice-based directional-occlusion volume mapper (Schott et al. 2009) as a VTK
# external module, built against the VTK that ships inside ParaView 5.11
# (Debian bookworm: paraview-dev).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build the module as a shared library" ON)
option(DOVR_BUILD_TESTING "Build the regression tests" ON)
option(DOVR_BUILD_EXAMPLES "Build the dovr-render command-line renderer" ON)
option(DOVR_BUILD_ACCURACY
  "Build the CPU reference renderer and image metrics (Accuracy/; needs OpenEXR)" ON)
# The benchmarks use the examples' readers and presets (dovrExampleSupport) and
# the accuracy library (dovrAccuracy); without both they are not built.
include(CMakeDependentOption)
cmake_dependent_option(DOVR_BUILD_BENCHMARKS "Build the benchmark programs (Benchmarks/)" ON
  "DOVR_BUILD_EXAMPLES;DOVR_BUILD_ACCURACY" OFF)
if (NOT (DOVR_BUILD_EXAMPLES AND DOVR_BUILD_ACCURACY) AND
    (NOT DEFINED CACHE{DOVR_BUILD_BENCHMARKS} OR "$CACHE{DOVR_BUILD_BENCHMARKS}"))
  message(STATUS "Not building the benchmarks: DOVR_BUILD_BENCHMARKS needs "
    "DOVR_BUILD_EXAMPLES and DOVR_BUILD_ACCURACY")
endif ()
option(DOVR_BUILD_PARAVIEW_PLUGIN
  "Build the ParaView plugin (ParaViewPlugin/) when find_package(ParaView) succeeds" ON)
option(DOVR_WRAP_PYTHON "Build the Python package dovr (Python/)" ON)

set(DOVR_VTK_DIR "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk"
  CACHE PATH "Folder holding vtk-config.cmake (ParaView's VTK)")
find_package(VTK REQUIRED
  COMPONENTS
    CommonCore
    CommonDataModel
    CommonMath
    CommonMisc
    CommonTransforms
    CommonExecutionModel
    RenderingCore
    RenderingOpenGL2
    RenderingVolume
    RenderingVolumeOpenGL2
    opengl
    glew
    IOImage
    IOXML
    ImagingCore
    InteractionStyle
    InteractionWidgets
    RenderingFreeType
    FiltersSources
    ChartsCore
    ViewsContext2D
    RenderingContextOpenGL2
    TestingRendering
  PATHS "${DOVR_VTK_DIR}"
  NO_DEFAULT_PATH)
message(STATUS "Building against VTK ${VTK_VERSION}")

# The Python that VTK was built for (Debian's /usr/bin/python3, in VTK's
# prefix), not the first python3 on PATH (pyenv, a venv): the wrapping compiles
# against its headers. Every find_package(Python3) below takes it.
if (NOT DEFINED CACHE{Python3_EXECUTABLE} AND EXISTS "${VTK_PREFIX_PATH}/bin/python3")
  set(Python3_EXECUTABLE "${VTK_PREFIX_PATH}/bin/python3" CACHE FILEPATH
    "Python 3 interpreter (default: the one in VTK's prefix)")
endif ()

find_package(glm REQUIRED)

# Warnings for our own code only.
set(DOVR_WARNING_FLAGS -Wall -Wextra -Wshadow -Wnon-virtual-dtor)

# Sanitized build (scripts/run-sanitized-tests.sh): DOVR_SANITIZE lists
# sanitizers, e.g. "address;undefined". Set here, before any target exists, the
# flags reach every target this project defines (mapper module, Accuracy,
# Examples, Benchmarks, tests) and none of the imported VTK ones. Empty (the
# default) adds nothing. UBSan errors abort instead of printing and going on.
set(DOVR_SANITIZE "" CACHE STRING
  "Sanitizers for the project's own targets, e.g. address;undefined (empty: none)")
if (DOVR_SANITIZE)
  string(REPLACE "," ";" dovr_sanitizers "${DOVR_SANITIZE}")
  foreach (san IN LISTS dovr_sanitizers)
    if (NOT san MATCHES "^(address|undefined|leak)$")
      message(FATAL_ERROR "DOVR_SANITIZE: '${san}' is not one of address, undefined, leak")
    endif ()
  endforeach ()
  list(JOIN dovr_sanitizers "," dovr_sanitizers)
  set(dovr_sanitize_flags "-fsanitize=${dovr_sanitizers}" -fno-omit-frame-pointer)
  if (dovr_sanitizers MATCHES "undefined")
    list(APPEND dovr_sanitize_flags -fno-sanitize-recover=undefined)
  endif ()
  add_compile_options(${dovr_sanitize_flags} -g)
  add_link_options(${dovr_sanitize_flags})
  message(STATUS "Sanitizers for the project's targets: ${dovr_sanitizers}")
endif ()

if (DOVR_BUILD_TESTING)
  include(CTest)
  include(ExternalData)
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
  set(ExternalData_BINARY_ROOT "${CMAKE_BINARY_DIR}/ExternalData")
endif ()

vtk_module_find_modules(dovr_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Mapper")
vtk_module_scan(
  MODULE_FILES        ${dovr_module_files}
  REQUEST_MODULES     DOVR::DirectionalOcclusion
  PROVIDES_MODULES    dovr_modules
  ENABLE_TESTS        "${DOVR_BUILD_TESTING}")

# The tests live in the top-level Testing/ folder rather than Mapper/Testing.
vtk_module_build(
  MODULES                    ${dovr_modules}
  INSTALL_EXPORT             DirectionalOcclusion
  ARCHIVE_DESTINATION        "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION        "${CMAKE_INSTALL_INCLUDEDIR}/dovr"
  CMAKE_DESTINATION          "${CMAKE_INSTALL_LIBDIR}/cmake/dovr"
  LICENSE_DESTINATION        "${CMAKE_INSTALL_DATADIR}/licenses/dovr"
  TEST_DIRECTORY_NAME        "../Testing"
  TEST_DATA_TARGET           dovr-data
  TEST_OUTPUT_DIRECTORY      "${CMAKE_BINARY_DIR}/Testing/Temporary"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Data")

# The project's license where vtk_module_build puts licenses. (VTK 9.2's
# vtk.module LICENSE_FILES would install it one folder deeper, under the
# library's name.)
install(FILES LICENSE
  DESTINATION "${CMAKE_INSTALL_DATADIR}/licenses/dovr"
  COMPONENT   licenses)

if (DOVR_BUILD_TESTING)
  ExternalData_Add_Target(dovr-data)
endif ()

# The Python package dovr. An instrumented extension module cannot load into
# the uninstrumented python3/pvpython either, so a sanitized build leaves it out.
set(DOVR_PYTHON_DESTINATION "${VTK_PYTHONPATH}" CACHE STRING
  "Where the Python package dovr goes, relative to the prefix (default: beside ParaView's vtkmodules)")
if (DOVR_WRAP_PYTHON AND DOVR_SANITIZE)
  message(STATUS "DOVR_SANITIZE is set: not building the Python package")
elseif (DOVR_WRAP_PYTHON AND NOT VTK_WRAP_PYTHON)
  message(STATUS "VTK (${DOVR_VTK_DIR}) has no Python wrapping: not building the Python package")
elseif (DOVR_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()

# Always: the synthetic volumes of the tests live there too; DOVR_BUILD_ACCURACY
# decides on the rest.
add_subdirectory(Accuracy)

# The ParaView plugin: a "Directional Occlusion" volume representation. It needs
# ParaView's own CMake package, which (unlike the VTK one) also wants Qt 5's
# CMake packages (scripts/install-deps.sh installs them).
# An instrumented plugin cannot load into the uninstrumented pvpython/pvbatch
# (the sanitizer runtime must come first), so a sanitized build leaves it out.
if (DOVR_BUILD_PARAVIEW_PLUGIN AND DOVR_SANITIZE)
  message(STATUS "DOVR_SANITIZE is set: not building the ParaView plugin")
elseif (DOVR_BUILD_PARAVIEW_PLUGIN)
  set(DOVR_PARAVIEW_DIR "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11"
    CACHE PATH "Folder holding paraview-config.cmake")
  # VTK::Python (pulled in through ParaView's remoting modules) links
  # Python3::Module; VTK's own find of it does not run when VTK was found first.
  find_package(Python3 QUIET COMPONENTS Interpreter Development)
  find_package(ParaView CONFIG QUIET
    COMPONENTS RemotingViews VTKExtensionsMisc
    PATHS "${DOVR_PARAVIEW_DIR}" NO_DEFAULT_PATH)
  if (ParaView_FOUND)
    message(STATUS "Building the ParaView plugin against ParaView ${ParaView_VERSION}")
    paraview_plugin_scan(
      PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
      PROVIDES_PLUGINS  dovr_plugins
      ENABLE_BY_DEFAULT ON)
    # The plugin lands in build/lib/paraview-5.11/plugins/DirectionalOcclusionPlugin/;
    # its build RPATH names build/lib, where the mapper's library is.
    set(dovr_plugins_subdir "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
    paraview_plugin_build(
      PLUGINS              ${dovr_plugins}
      RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
      LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
      LIBRARY_SUBDIRECTORY "${dovr_plugins_subdir}"
      PLUGINS_FILE_NAME    "dovr.plugins.xml"
      AUTOLOAD             ${dovr_plugins}
      # The representation's headers are no SDK: only include/dovr is installed.
      INSTALL_HEADERS      OFF)
    # The plugin embeds a module `dovr` (ParaViewPlugin/dovr/__init__.py) that
    # loads the real package; this file beside the plugin says where that is,
    # relative to the plugin's folder (the same in the build and install trees).
    set(dovr_plugin_dir "${CMAKE_INSTALL_LIBDIR}/${dovr_plugins_subdir}/DirectionalOcclusionPlugin")
    if (TARGET dovrDirectionalOcclusionPython)
      file(RELATIVE_PATH dovr_plugin_to_python
        "/prefix/${dovr_plugin_dir}" "/prefix/${DOVR_PYTHON_DESTINATION}")
      file(WRITE "${CMAKE_BINARY_DIR}/${dovr_plugin_dir}/dovr-python-path.txt"
        "${dovr_plugin_to_python}\n")
      install(
        FILES       "${CMAKE_BINARY_DIR}/${dovr_plugin_dir}/dovr-python-path.txt"
        DESTINATION "${dovr_plugin_dir}"
        COMPONENT   python)
    endif ()
    if (DOVR_BUILD_TESTING)
      add_subdirectory(ParaViewPlugin/Testing)
    endif ()
  else ()
    message(STATUS "ParaView not found (${DOVR_PARAVIEW_DIR}): not building the ParaView plugin")
  endif ()
endif ()

# Installed programs find the project's libraries in their own prefix
# (relative RPATH; the plugin and the Python module get theirs from ParaView's
# and VTK's CMake functions).
file(RELATIVE_PATH dovr_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set(DOVR_INSTALL_BIN_RPATH "$ORIGIN/${dovr_bin_to_lib}")

if (DOVR_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()
if (DOVR_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()

# find_package(DOVR CONFIG) for the install tree (cmake/dovr-config.cmake.in).
include(cmake/dovrPackage.cmake)

# The Python package's, the plugin's Python and the README snippets' tests.
if (DOVR_BUILD_TESTING)
  add_subdirectory(Testing/Python)
endif ()
