# VTK-style regression tests: images against Testing/Data/Baseline/<Test>.png,
# plus tests that assert properties of the rendering no baseline can fake.

set(DOVR_DATA_DIR "$ENV{DOVR_DATA_DIR}" CACHE PATH
  "Folder with the fetched volumes (scripts/fetch-data.sh); empty: ~/.cache/dovr")

# The viewer of dovr-render --interactive lives in Examples/ (dovrExampleSupport).
set(dovr_viewer_tests)
if (DOVR_BUILD_EXAMPLES)
  set(dovr_viewer_tests TestDOViewerInteraction.cxx)
endif ()

# The comparison with the CPU reference needs dovrAccuracy (Accuracy/).
set(dovr_reference_tests)
if (DOVR_BUILD_ACCURACY)
  set(dovr_reference_tests TestDOAgainstReference.cxx TestDOAccuracyDefaults.cxx TestDOLights.cxx
    TestDOLightOcclusion.cxx)
else ()
  message(STATUS "DOVR_BUILD_ACCURACY is off: not building TestDOAgainstReference "
    "and the Accuracy/ tests (they need dovrAccuracy)")
endif ()

vtk_add_test_cxx(dovrCxxTests tests
  TestDOCTHead.cxx
  TestDOCTHeadKeyLight.cxx
  TestDOOff.cxx
  TestDOClipPlane.cxx
  TestDOTransferFunctionChange.cxx
  TestDOParallel.cxx
  TestDOCameraInside.cxx
  TestDOOpaqueSphere.cxx
  TestDOShade.cxx
  TestDOCropping.cxx
  TestDOTwoComponents.cxx
  TestDOFourComponents.cxx
  TestDOTransferFunction2D.cxx
  TestDOMultiVolume.cxx)

vtk_add_test_cxx(dovrCxxTests tests
  NO_VALID
  TestDOOcclusionDarkens.cxx
  TestDOConeAngle.cxx
  TestDOEmptyTransferFunction.cxx
  TestDODeterminism.cxx
  TestDOScalarTypes.cxx
  TestDOBadInput.cxx
  TestDOSliceGeometry.cxx
  TestDOUserMatrix.cxx
  TestDOStateRestore.cxx
  TestDOClippedOcclusion.cxx
  TestDOGradientOpacityAndInterpolation.cxx
  TestDOOddInput.cxx
  TestDOBricks.cxx
  TestDOStressSlices.cxx
  TestDOStressScenes.cxx
  TestDOInvariants.cxx
  TestDOSkipping.cxx
  TestDOLevelOfDetail.cxx
  TestDOComponentsAndVolumes.cxx
  TestDODepthPeeling.cxx
  TestDOMultiVolumeCycle.cxx
  TestDOContracts.cxx
  TestDOPrefilterSwitch.cxx
  TestDOBlendModes.cxx
  TestDOCellAndGhostData.cxx
  TestDOLabelMap.cxx
  TestDOUploadProgress.cxx
  TestDORenderToImage.cxx
  TestDODistributedPieces.cxx
  ${dovr_reference_tests}
  ${dovr_viewer_tests})

vtk_test_cxx_executable(dovrCxxTests tests
  RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)
target_compile_options(dovrCxxTests PRIVATE ${DOVR_WARNING_FLAGS})
target_link_libraries(dovrCxxTests PRIVATE glm::glm dovrSyntheticVolumes VTK::opengl VTK::glew)
# dovrDataDirectory.h (header-only), also without DOVR_BUILD_EXAMPLES.
target_include_directories(dovrCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Examples")
if (DOVR_BUILD_ACCURACY)
  target_link_libraries(dovrCxxTests PRIVATE dovrAccuracy)
endif ()
if (DOVR_BUILD_EXAMPLES)
  target_link_libraries(dovrCxxTests PRIVATE dovrExampleSupport VTK::InteractionWidgets)
endif ()

get_property(dovr_tests DIRECTORY PROPERTY TESTS)
if (DOVR_DATA_DIR)
  set_tests_properties(${dovr_tests} PROPERTIES ENVIRONMENT "DOVR_DATA_DIR=${DOVR_DATA_DIR}")
endif ()
