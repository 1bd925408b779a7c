# Tangent generation: MikkTSpace agreement (against the npm reference) and numerical stability.

add_library(bv_test_meshes STATIC meshes.c)
target_include_directories(bv_test_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/viewer/src)
target_compile_options(bv_test_meshes PRIVATE ${BV_WARNINGS})
target_link_libraries(bv_test_meshes PUBLIC bumpview_core m)

add_executable(tangent_dump tangent_dump.c)
target_compile_options(tangent_dump PRIVATE ${BV_WARNINGS})
target_link_libraries(tangent_dump PRIVATE bv_test_meshes)
add_test(NAME tangents.oracle
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oracle_test.sh $<TARGET_FILE:tangent_dump>
                 ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/oracle)
set_tests_properties(tangents.oracle PROPERTIES SKIP_RETURN_CODE 77)

add_executable(test_tangents test_tangents.c)
target_compile_options(test_tangents PRIVATE ${BV_WARNINGS})
target_include_directories(test_tangents PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_tangents PRIVATE bv_test_meshes)
add_test(NAME tangents.stability COMMAND test_tangents)

add_executable(test_tangent_modes test_tangent_modes.c)
target_compile_options(test_tangent_modes PRIVATE ${BV_WARNINGS})
target_include_directories(test_tangent_modes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_tangent_modes PRIVATE bumpview_core)
add_test(NAME tangents.modes COMMAND test_tangent_modes ${BV_ASSETS_DIR})
set_tests_properties(tangents.modes PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME tangents.export_validator
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_test.sh $<TARGET_FILE:bumpview>
                 $<TARGET_FILE:write_sample_glb> ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/export)
set_tests_properties(tangents.export_validator PROPERTIES SKIP_RETURN_CODE 77)
