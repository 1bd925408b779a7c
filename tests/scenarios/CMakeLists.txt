# `bumpview batch --scenarios` on a small Render Fidelity config of our own (config.json): sizes,
# alpha, the camera against `bumpview shot`, skipped models, environments found by file name.
# Skipped (77) without the shared assets.
set(BV_ENVIRONMENTS_DIR "${CMAKE_SOURCE_DIR}/../shared/environments" CACHE PATH
    "the shared HDR environments")
add_test(NAME scenarios.render
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios_check.py
                 $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR} ${BV_ENVIRONMENTS_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(scenarios.render PROPERTIES SKIP_RETURN_CODE 77)
