# ctest suites. Each test that renders needs only EGL and Mesa (no GPU, no display).

add_executable(test_render test_render.c)
target_compile_options(test_render PRIVATE ${BV_WARNINGS})
target_link_libraries(test_render PRIVATE bumpview_core m)
add_test(NAME api.render COMMAND test_render ${CMAKE_CURRENT_BINARY_DIR})

# A context made on one thread renders on another after bv_context_detach, and not before.
add_executable(test_context_thread test_context_thread.c)
target_compile_options(test_context_thread PRIVATE ${BV_WARNINGS})
target_link_libraries(test_context_thread PRIVATE bumpview_core pthread)
add_test(NAME api.context_detach COMMAND test_context_thread)

add_executable(test_sample_glb test_sample_glb.c)
target_compile_options(test_sample_glb PRIVATE ${BV_WARNINGS})
add_test(NAME sample.write_glb COMMAND write_sample_glb ${CMAKE_CURRENT_BINARY_DIR}/sample.glb)
add_test(NAME sample.glb_contents COMMAND test_sample_glb ${CMAKE_CURRENT_BINARY_DIR}/sample.glb)
set_tests_properties(sample.glb_contents PROPERTIES DEPENDS sample.write_glb)

# Command-line behaviour: one ctest test per case of tests/cli/cli_test.sh.
set(BV_CLI_CASES
    help version no_arguments unknown_command unknown_option bad_size missing_output
    shot_size shot_from_other_directory deterministic_files verbose_info platform_device
    platform_bad_environment unwritable_directory output_is_directory unknown_extension_no_partial
    oiio_only_when_needed no_egl_vendor reference_same reference_different reference_size_mismatch reference_missing
    diff_command batch_run batch_bad_jobs orbit_target tone_map_options transparent_background help_names_commands help_not_refused command_help
    camera_error_names_file batch_lighting batch_scenarios_usage)
foreach(case IN LISTS BV_CLI_CASES)
    add_test(NAME cli.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh ${case}
                     $<TARGET_FILE:bumpview> ${CMAKE_CURRENT_BINARY_DIR}/cli-work)
endforeach()

# The shared Khronos sample models (read in place, never copied). Tests that need them exit 77,
# which ctest reports as skipped with the reason; .ci/run refuses to run without them.
set(BV_ASSETS_DIR "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH "the shared Khronos sample models")

# samples/render_to_png: its PNG against the golden of the same asset, size and (default) view.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME sample.render_to_png
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sample_render_check.py
                 $<TARGET_FILE:render_to_png> $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/golden ${CMAKE_CURRENT_BINARY_DIR}/sample-render)
set_tests_properties(sample.render_to_png PROPERTIES SKIP_RETURN_CODE 77)

add_subdirectory(assets)
add_subdirectory(corpus)
add_subdirectory(formats)
add_subdirectory(tangents)
add_subdirectory(environment)
add_subdirectory(normals)
add_subdirectory(encode)
add_subdirectory(inspect)
add_subdirectory(pose)
add_subdirectory(render)
add_subdirectory(scenarios)
add_subdirectory(lightpath)
add_subdirectory(ibl)
add_subdirectory(bench)
add_subdirectory(window)
add_subdirectory(docs)
add_subdirectory(install)

# Golden images of the shared assets and the sample, both shading models, several formats: one
# batch (scripts/update-goldens regenerates them after an intentional change).
add_test(NAME golden.batch
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_test.sh $<TARGET_FILE:bumpview>
                 ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/golden-work)
set_tests_properties(golden.batch PROPERTIES SKIP_RETURN_CODE 77)
# The same goldens drawn by another rasterizer, Mesa's softpipe: the tolerance across drivers
# that the 40 dB threshold must hold (single-sampled goldens: drivers place MSAA samples
# differently, which alone cost 23 dB at 4x).
add_test(NAME golden.other_rasterizer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_test.sh $<TARGET_FILE:bumpview>
                 ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/golden-softpipe-work)
set_tests_properties(golden.other_rasterizer PROPERTIES SKIP_RETURN_CODE 77
                     ENVIRONMENT "GALLIUM_DRIVER=softpipe")

# The layout of viewer/ (docs/architecture.md): no cycle between folders or files, each folder
# includes only what its README.md allows, none holds more than 20 files, and the drawn graph is
# current.
add_test(NAME layout.include_graph COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/include-graph --check)
# The same for calls, read from this build's object files with nm: no cycle between folders or
# between files (the include graph implies it; this checks what was actually linked).
add_test(NAME layout.call_graph
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/include-graph --calls ${CMAKE_BINARY_DIR})
