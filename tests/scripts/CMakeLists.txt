# The results scripts' own logic (no server, no game): Debian's python3, found by tests/real_kernel.
add_test(NAME table2_merged_runs COMMAND ${RCRS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/table2_test.py)
set_tests_properties(table2_merged_runs PROPERTIES ENVIRONMENT "RCRS_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 60)
