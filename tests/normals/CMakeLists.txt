# Normal-map storage formats on the CPU: error bounds, mip chains, odd inputs.
add_executable(test_normal_formats test_normal_formats.c)
target_compile_options(test_normal_formats PRIVATE ${BV_WARNINGS})
target_include_directories(test_normal_formats PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(test_normal_formats PRIVATE bumpview_core m)
add_test(NAME normals.formats COMMAND test_normal_formats)
