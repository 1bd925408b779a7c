# "bumpview inspect" and bv_inspect_file: the shared Khronos models without false alarms, broken
# variants made from them at test time (each problem found), the green-convention detector on the
# maps where the convention is known, and the measures on synthetic meshes and maps.

find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(map_variant map_variant.c)
target_compile_options(map_variant PRIVATE ${BV_WARNINGS})
target_link_libraries(map_variant PRIVATE bumpview_core)

set(BV_INSPECT_CASES
    khronos green_known flipped_green height_map srgb_tagged zero_uvs missing_uvs missing_normals
    scaled_normals bad_tangents extensions text bad_input)
foreach(case IN LISTS BV_INSPECT_CASES)
    add_test(NAME inspect.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/inspect_test.py ${case}
                     $<TARGET_FILE:bumpview> $<TARGET_FILE:map_variant> ${BV_ASSETS_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/work)
    set_tests_properties(inspect.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

add_executable(test_inspect_api test_inspect_api.c)
target_compile_options(test_inspect_api PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_inspect_api PRIVATE _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
target_include_directories(test_inspect_api PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(test_inspect_api PRIVATE bumpview_core bv_unused_scene m)
add_test(NAME inspect.api COMMAND test_inspect_api ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(inspect.api PROPERTIES SKIP_RETURN_CODE 77)
