# A project of its own that uses the installed mapper (scripts/test-install.sh
# builds it against an install prefix only):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>   (or -DDOVR_DIR=<prefix>/lib/cmake/dovr)
cmake_minimum_required(VERSION 3.16)
project(DovrDownstream LANGUAGES CXX)

# Finds ParaView's VTK too (hint: DOVR_VTK_DIR); then VTK_DIR is set, and the
# program's own VTK modules come from the same VTK.
find_package(DOVR CONFIG REQUIRED)
find_package(VTK REQUIRED COMPONENTS ImagingCore IOImage RenderingOpenGL2)

add_executable(dovr-downstream dovr-downstream.cxx)
target_link_libraries(dovr-downstream
  PRIVATE DOVR::DirectionalOcclusion VTK::ImagingCore VTK::IOImage VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS dovr-downstream
  MODULES DOVR::DirectionalOcclusion VTK::ImagingCore VTK::IOImage VTK::RenderingOpenGL2)
