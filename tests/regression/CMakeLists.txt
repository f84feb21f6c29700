# Seed-fixed reward curves: a short run per algorithm (and the variant) must reproduce
# data/regression/<level>/<algo>.csv exactly (every column but wall_seconds), <level> being this
# build's instruction-set level. Re-bless every level after an intended change with
# tools/bless_regression.sh (docs/regression.md says what the comparison guarantees).
set(SDNAV_REGRESSION_EPISODES 30)
set(SDNAV_REGRESSION_SEED 7)
foreach(algo sddpg ddpg td3 sddpg-twin)
  add_test(NAME regression_${algo}
           COMMAND ${CMAKE_COMMAND}
             -DSDNAV=$<TARGET_FILE:sdnav> -DALGO=${algo}
             -DEPISODES=${SDNAV_REGRESSION_EPISODES} -DSEED=${SDNAV_REGRESSION_SEED}
             -DREFERENCE=${PROJECT_SOURCE_DIR}/data/regression/${SDNAV_ISA_LEVEL}/${algo}.csv
             -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${algo}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/check_curve.cmake)
endforeach()
