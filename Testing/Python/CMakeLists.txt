# Tests of the Python package, the plugin's Python side and the README's
# snippets (label python; those with the plugin also paraview). Added by the
# top-level CMakeLists.txt. Pictures go to <build>/Testing/Temporary/python/.
#   dovr-python-render-{python3,pvpython,pvbatch}  Examples/Python/dovr_render_ct.py
#       on the CT head in that interpreter, pictures checked (TestDovrPythonRender.py)
#   dovr-python-render-synthetic   the same on the synthetic volume (python3)
#   dovr-python-api                every Set/Get of the mapper (TestDovrPythonAPI.py)
#   dovr-paraview-import           import dovr after LoadPlugin, no PYTHONPATH
#   dovr-paraview-example          Examples/ParaView/dovr_paraview.py, picture checked
#   dovr-readme-snippets           the README quotes the example files verbatim
# scripts/test-install.sh runs the same scripts against an install prefix.

if (NOT Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif ()
set(dovr_py_out "${CMAKE_BINARY_DIR}/Testing/Temporary/python")
set(dovr_py_tests "${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME dovr-readme-snippets
  COMMAND "${Python3_EXECUTABLE}" "${dovr_py_tests}/TestReadmeSnippets.py"
    "${PROJECT_SOURCE_DIR}/README.md"
    Examples/Downstream/CMakeLists.txt
    Examples/Downstream/dovr-downstream.cxx
    Examples/Python/dovr_render_ct.py
    Examples/ParaView/dovr_paraview.py)
set_tests_properties(dovr-readme-snippets PROPERTIES LABELS python)

if (NOT TARGET dovrDirectionalOcclusionPython)
  return ()
endif ()

set(dovr_pythonpath "${CMAKE_BINARY_DIR}/${DOVR_PYTHON_DESTINATION}")
find_program(DOVR_PVPYTHON_EXECUTABLE pvpython)
find_program(DOVR_PVBATCH_EXECUTABLE pvbatch)
set(dovr_render_test "${dovr_py_tests}/TestDovrPythonRender.py"
  --example "${PROJECT_SOURCE_DIR}/Examples/Python/dovr_render_ct.py" --out "${dovr_py_out}")

add_test(NAME dovr-python-render-python3
  COMMAND "${Python3_EXECUTABLE}" ${dovr_render_test} --label python3)
add_test(NAME dovr-python-render-synthetic
  COMMAND "${Python3_EXECUTABLE}" ${dovr_render_test} --label python3 --synthetic)
add_test(NAME dovr-python-api
  COMMAND "${Python3_EXECUTABLE}" "${dovr_py_tests}/TestDovrPythonAPI.py"
    "${PROJECT_SOURCE_DIR}/Mapper/vtkDirectionalOcclusionVolumeMapper.h"
    "${PROJECT_SOURCE_DIR}/Mapper/vtkDORenderStatistics.h")
set(dovr_py_tests_run dovr-python-render-python3 dovr-python-render-synthetic dovr-python-api)
if (DOVR_PVPYTHON_EXECUTABLE)
  add_test(NAME dovr-python-render-pvpython
    COMMAND "${DOVR_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering ${dovr_render_test}
      --label pvpython)
  list(APPEND dovr_py_tests_run dovr-python-render-pvpython)
endif ()
if (DOVR_PVBATCH_EXECUTABLE)
  add_test(NAME dovr-python-render-pvbatch
    COMMAND "${DOVR_PVBATCH_EXECUTABLE}" --force-offscreen-rendering ${dovr_render_test}
      --label pvbatch)
  list(APPEND dovr_py_tests_run dovr-python-render-pvbatch)
endif ()
set_tests_properties(${dovr_py_tests_run} PROPERTIES
  ENVIRONMENT "PYTHONPATH=${dovr_pythonpath}"
  LABELS      python
  TIMEOUT     300)

if (TARGET DirectionalOcclusionPlugin AND DOVR_PVPYTHON_EXECUTABLE)
  # No PYTHONPATH: the plugin alone must make dovr importable.
  add_test(NAME dovr-paraview-import
    COMMAND "${CMAKE_COMMAND}" -E env --unset=PYTHONPATH
      "${DOVR_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${dovr_py_tests}/TestDovrParaView.py" import "$<TARGET_FILE:DirectionalOcclusionPlugin>")
  add_test(NAME dovr-paraview-example
    COMMAND "${DOVR_PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${dovr_py_tests}/TestDovrParaView.py" example "$<TARGET_FILE:DirectionalOcclusionPlugin>"
      "${PROJECT_SOURCE_DIR}/Examples/ParaView/dovr_paraview.py" cranium_ct.mhd
      "${dovr_py_out}/paraview-example.png")
  set_tests_properties(dovr-paraview-import dovr-paraview-example PROPERTIES
    LABELS  "python;paraview"
    TIMEOUT 300)
endif ()
