# `sdnav reproduce --scheduler slurm` against a real one-node Slurm that the test starts itself
# (tools/slurm/local_cluster.sh), and the scheduler's bad-input errors. Label `slurm`; part of the
# full ctest run of .ci/run. Included from tests/tools/CMakeLists.txt.
add_test(NAME reproduce_slurm
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/reproduce_slurm.sh $<TARGET_FILE:sdnav> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/reproduce_slurm)
# Tiny reproductions, locally and on the cluster; measured wall time in docs/cluster.md.
set_tests_properties(reproduce_slurm PROPERTIES LABELS slurm TIMEOUT 900)
