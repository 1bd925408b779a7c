# The interactive viewer (issue 8, "Window"). viewer.* need no display; window.* run each in a
# virtual X server of its own (with_xvfb.sh: Xvfb and Mesa's llvmpipe), driven by xdotool or a
# script, and are skipped (77) without Xvfb, xdotool and xwd, except in CI, where they fail.

add_executable(test_viewer_parts test_viewer_parts.c)
target_compile_options(test_viewer_parts PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_viewer_parts PRIVATE _POSIX_C_SOURCE=200809L)
# The viewer's internal parts (viewer/src, third_party_glue/asset_files.h); check.h from tests/.
target_include_directories(test_viewer_parts PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src
                           ${PROJECT_SOURCE_DIR}/third_party_glue ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_viewer_parts PRIVATE bumpview_core m)
foreach(case state script watch asset_files)
    add_test(NAME viewer.${case}
             COMMAND test_viewer_parts ${case} ${CMAKE_CURRENT_BINARY_DIR}/parts-work ${BV_ASSETS_DIR})
    set_tests_properties(viewer.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

add_executable(test_window test_window.c)
target_compile_options(test_window PRIVATE ${BV_WARNINGS})
target_include_directories(test_window PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_window PRIVATE bumpview_core)
add_test(NAME window.api
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh
                 $<TARGET_FILE:test_window> ${CMAKE_CURRENT_BINARY_DIR}/api-work)
set_tests_properties(window.api PROPERTIES SKIP_RETURN_CODE 77)

# window.script's references: the sample's views rendered headless in one process.
add_executable(headless_views headless_views.c)
target_compile_options(headless_views PRIVATE ${BV_WARNINGS})
target_link_libraries(headless_views PRIVATE bumpview_core)

foreach(case keys script reload idle resize bad_input)
    add_test(NAME window.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh
                     bash ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh ${case} $<TARGET_FILE:bumpview>
                     ${CMAKE_CURRENT_BINARY_DIR}/window-work ${BV_ASSETS_DIR}
                     $<TARGET_FILE:headless_views>)
    set_tests_properties(window.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# The idle CPU figure is taken while nothing else of this suite runs beside it.
set_tests_properties(window.idle PROPERTIES RUN_SERIAL TRUE)
