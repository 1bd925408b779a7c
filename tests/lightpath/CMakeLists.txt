# The light-path layers' tests (lightpath.*): parameters as loaded, and renders with each layer and
# with it stripped, checked against numbers the extensions' formulas predict. Scenes are made
# by the tests (layer_scene.c), so no shared asset is needed.

add_library(bv_layer_scene STATIC layer_scene.c)
target_compile_options(bv_layer_scene PRIVATE ${BV_WARNINGS})
target_compile_definitions(bv_layer_scene PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(bv_layer_scene PUBLIC m)

set(BV_LIGHTPATH_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${BV_LIGHTPATH_OUT})

add_executable(test_lightpath_load test_lightpath_load.c)
target_compile_options(test_lightpath_load PRIVATE ${BV_WARNINGS})
target_include_directories(test_lightpath_load PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_lightpath_load PRIVATE bumpview_core bv_layer_scene m)
add_test(NAME lightpath.load COMMAND test_lightpath_load ${BV_LIGHTPATH_OUT})

add_executable(test_lightpath_render test_lightpath_render.c)
target_compile_options(test_lightpath_render PRIVATE ${BV_WARNINGS})
target_include_directories(test_lightpath_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_lightpath_render PRIVATE bumpview_core bv_layer_scene m)
foreach(case transmission volume dispersion iridescence anisotropy view environment)
    add_test(NAME lightpath.${case} COMMAND test_lightpath_render ${case} ${BV_LIGHTPATH_OUT})
endforeach()
set_tests_properties(lightpath.environment PROPERTIES SKIP_RETURN_CODE 77)
