# VTK-style regression tests: images against Testing/Data/Baseline/<Test>.png,
# plus tests that assert properties of the rendering no baseline can fake.

set(DOVR_DATA_DIR "$ENV{DOVR_DATA_DIR}" CACHE PATH
  "Folder with the fetched volumes (scripts/fetch-data.sh); empty: ~/.cache/dovr")

vtk_add_test_cxx(dovrCxxTests image_tests
  TestDOCTHead.cxx
  TestDOOff.cxx)

vtk_test_cxx_executable(dovrCxxTests image_tests
  RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)
target_compile_options(dovrCxxTests PRIVATE ${DOVR_WARNING_FLAGS})

if (DOVR_DATA_DIR)
  get_property(dovr_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${dovr_tests} PROPERTIES ENVIRONMENT "DOVR_DATA_DIR=${DOVR_DATA_DIR}")
endif ()
