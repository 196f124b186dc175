# Headless tests of the ParaView plugin (run under Xvfb by scripts/run-tests.sh):
#   DOParaView-pvpython       pvpython, built-in server, against the baseline
#   DOParaView-blend-modes    pvpython: every DOBlendMode against ParaView's Volume
#                             representation in the same mode
#   DOParaView-lights         pvpython: the representation follows the Light Kit's
#                             key light and a Light Inspector light
#   DOParaView-convert-data   fixture: the CT head as .vti (which pvbatch splits
#                             over ranks; ParaView 5.11's MetaImage reader does not)
#   DOParaView-pvbatch-mpi    pvbatch on 1 rank, then mpirun -np 2 with the image
#                             split over both ranks; 2-rank image against 1-rank image
#   DOParaView-client-server  pvpython client against a pvserver it starts on loopback
#   DOParaView-client-server-mpi  the same with the pvserver on 2 MPI ranks, the
#                             image split over both, against the baseline
#   DOParaView-distributed    pvbatch on 2, 3, 4 ranks, each drawing its own piece
#                             with the occlusion shared: images against 1 rank and
#                             the gather, per-rank memory, the disk blur's gather
#   DOParaView-memory-limit   TextureMemoryLimit under the whole volume: refused on
#                             1 rank, drawn on 4
# Baseline: ParaViewPlugin/Testing/Baseline/TestDirectionalOcclusionRepresentation.png
# (300x300). Images are written to build/Testing/Temporary/paraview/.
set(dovr_pv_driver "${CMAKE_CURRENT_SOURCE_DIR}/run-paraview-test.sh")
set(dovr_pv_plugin "$<TARGET_FILE:DirectionalOcclusionPlugin>")
set(dovr_pv_out "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
set(dovr_pv_baseline
  "${CMAKE_CURRENT_SOURCE_DIR}/Baseline/TestDirectionalOcclusionRepresentation.png")

add_test(NAME DOParaView-pvpython
  COMMAND bash "${dovr_pv_driver}" pvpython "${dovr_pv_plugin}" cranium_ct.mhd
    "${dovr_pv_out}" "${dovr_pv_baseline}")
add_test(NAME DOParaView-blend-modes
  COMMAND bash "${dovr_pv_driver}" blend "${dovr_pv_plugin}" cranium_ct.mhd "${dovr_pv_out}")
add_test(NAME DOParaView-lights
  COMMAND bash "${dovr_pv_driver}" lights "${dovr_pv_plugin}" cranium_ct.mhd "${dovr_pv_out}")
add_test(NAME DOParaView-convert-data
  COMMAND bash "${dovr_pv_driver}" convert "${dovr_pv_plugin}" cranium_ct.mhd "${dovr_pv_out}")
add_test(NAME DOParaView-pvbatch-mpi
  COMMAND bash "${dovr_pv_driver}" mpi "${dovr_pv_plugin}" "${dovr_pv_out}/cranium_ct.vti"
    "${dovr_pv_out}")
add_test(NAME DOParaView-client-server
  COMMAND bash "${dovr_pv_driver}" cs "${dovr_pv_plugin}" cranium_ct.mhd
    "${dovr_pv_out}" "${dovr_pv_baseline}")
add_test(NAME DOParaView-client-server-mpi
  COMMAND bash "${dovr_pv_driver}" cs-mpi "${dovr_pv_plugin}" "${dovr_pv_out}/cranium_ct.vti"
    "${dovr_pv_out}" "${dovr_pv_baseline}")

add_test(NAME DOParaView-distributed
  COMMAND bash "${dovr_pv_driver}" distributed "${dovr_pv_plugin}" "${dovr_pv_out}/cranium_ct.vti"
    "${dovr_pv_out}")
add_test(NAME DOParaView-memory-limit
  COMMAND bash "${dovr_pv_driver}" limit "${dovr_pv_plugin}" "${dovr_pv_out}/cranium_ct.vti"
    "${dovr_pv_out}")

set_tests_properties(DOParaView-convert-data PROPERTIES
  FIXTURES_SETUP dovr_pv_vti TIMEOUT 300)
set_tests_properties(DOParaView-pvbatch-mpi DOParaView-client-server-mpi
  DOParaView-distributed DOParaView-memory-limit PROPERTIES FIXTURES_REQUIRED dovr_pv_vti)
# The MPI tests run two ranks on this 2-core machine: nothing else beside them.
set_tests_properties(DOParaView-pvbatch-mpi DOParaView-client-server-mpi
  DOParaView-distributed DOParaView-memory-limit PROPERTIES RUN_SERIAL ON)
set_tests_properties(DOParaView-pvpython DOParaView-blend-modes DOParaView-lights DOParaView-pvbatch-mpi
  DOParaView-client-server
  DOParaView-client-server-mpi PROPERTIES TIMEOUT 600 LABELS paraview)
set_tests_properties(DOParaView-distributed DOParaView-memory-limit PROPERTIES
  TIMEOUT 1200 LABELS paraview)
