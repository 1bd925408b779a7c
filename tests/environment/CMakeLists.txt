# Environments on the CPU: furnace, LUT, orientation, lobes, cache and bad files (environment/).
set(BV_ENVIRONMENTS_DIR "${CMAKE_SOURCE_DIR}/../shared/environments" CACHE PATH "the shared HDR environments")
add_executable(test_environment environment_test.c)
target_include_directories(test_environment PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(test_environment PRIVATE _POSIX_C_SOURCE=200809L)
target_compile_options(test_environment PRIVATE ${BV_WARNINGS})
target_link_libraries(test_environment PRIVATE bumpview_core m)
add_test(NAME environment.cpu COMMAND test_environment ${BV_ENVIRONMENTS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(environment.cpu PROPERTIES SKIP_RETURN_CODE 77)
