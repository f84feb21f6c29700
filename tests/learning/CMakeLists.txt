# Behavioural tests: each trains an agent for about a minute, so each is its own CTest and runs
# in parallel with the rest under `ctest -j`.
sdnav_add_test_suite(learning_tests sdnav_nets)
