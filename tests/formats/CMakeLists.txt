# Texture formats: our BC5 (RGTC2) encoder. formats.bc5_assets reads the shared normal maps in
# place (BV_ASSETS_DIR) and exits 77 (skipped) when they are absent.

add_executable(test_bc5 test_bc5.c)
target_compile_options(test_bc5 PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_bc5 PRIVATE _POSIX_C_SOURCE=200809L)
target_include_directories(test_bc5 PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_bc5 PRIVATE bumpview_core m)

# The same checks on bc5.c without its SSE2 path (the code that machines without SSE2 run), so
# that both paths are held to the same answers.
add_executable(test_bc5_scalar test_bc5.c ${PROJECT_SOURCE_DIR}/viewer/src/normalmap/bc5.c
               ${PROJECT_SOURCE_DIR}/viewer/src/util/parallel.c)
target_compile_options(test_bc5_scalar PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_bc5_scalar PRIVATE _POSIX_C_SOURCE=200809L BV_BC5_SCALAR)
target_include_directories(test_bc5_scalar PRIVATE ${PROJECT_SOURCE_DIR}/viewer/include
                           ${PROJECT_SOURCE_DIR}/viewer/src ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_bc5_scalar PRIVATE Threads::Threads m)

foreach(group IN ITEMS known_answers decoder never_worse image)
    add_test(NAME formats.bc5_${group} COMMAND test_bc5 ${group})
    add_test(NAME formats.bc5_scalar_${group} COMMAND test_bc5_scalar ${group})
endforeach()
add_test(NAME formats.bc5_assets COMMAND test_bc5 assets ${BV_ASSETS_DIR})
set_tests_properties(formats.bc5_assets PROPERTIES SKIP_RETURN_CODE 77)
# The SSE2 and AVX2 builds in one binary encode every block alike (skipped without AVX2).
add_test(NAME formats.bc5_paths_match COMMAND test_bc5 paths ${BV_ASSETS_DIR})
set_tests_properties(formats.bc5_paths_match PROPERTIES SKIP_RETURN_CODE 77)
# The scalar and SSE2 builds encode every block alike, bit for bit.
add_test(NAME formats.bc5_scalar_matches
         COMMAND bash -c "test \"$($0 digest)\" = \"$($1 digest)\"" $<TARGET_FILE:test_bc5> $<TARGET_FILE:test_bc5_scalar>)
