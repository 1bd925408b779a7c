# Image-based lighting rendered (ibl.*): the white furnace (energy conserved at every roughness)
# and the environment's orientation in a mirror sphere against the Khronos Sample Viewer's
# convention. Scenes and environments are made by the test.

set(BV_IBL_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${BV_IBL_OUT})

add_executable(test_ibl test_ibl.c)
target_compile_options(test_ibl PRIVATE ${BV_WARNINGS})
target_include_directories(test_ibl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_ibl PRIVATE bumpview_core bv_layer_scene m)
foreach(case furnace orientation)
    add_test(NAME ibl.${case} COMMAND test_ibl ${case} ${BV_IBL_OUT})
endforeach()
