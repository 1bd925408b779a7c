# Normal-map storage formats on the CPU: error bounds, mip chains, odd inputs.
add_executable(test_normal_formats test_normal_formats.c)
target_compile_options(test_normal_formats PRIVATE ${BV_WARNINGS})
target_include_directories(test_normal_formats PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(test_normal_formats PRIVATE bumpview_core m)
add_test(NAME normals.formats COMMAND test_normal_formats)

# Toksvig's factor against a supersampled truth (renders: EGL and Mesa).
add_executable(test_toksvig test_toksvig.c)
target_compile_options(test_toksvig PRIVATE ${BV_WARNINGS})
target_include_directories(test_toksvig PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_toksvig PRIVATE bumpview_core m)
add_test(NAME normals.toksvig COMMAND test_toksvig)
