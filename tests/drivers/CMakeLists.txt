# SPDX-License-Identifier: BSD-3-Clause
# Regression tests: the real driver on small decks (Debian's python3, which has PyYAML).
find_program(ISPH_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME driver.operators_scene
         COMMAND ${ISPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_operators_scene.py $<TARGET_FILE:isph>
                 ${PROJECT_SOURCE_DIR}/drivers/scenes/operators_2d.yaml)
set_tests_properties(driver.operators_scene PROPERTIES LABELS "driver;mpi" PROCESSORS 2 ENVIRONMENT "${ISPH_TEST_ENV}")
