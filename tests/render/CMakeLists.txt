# Renders of the Khronos test models checked as numbers (render.*): normal-mapped cells against
# their geometry, arrows against their targets, texture coordinates and transforms, and a loose
# structural look at the reference screenshots. Each exits 77 (skipped) when the assets are
# absent. Images of each case are written to the build folder for a look when one fails.

add_library(bv_render_util STATIC render_util.c)
target_compile_options(bv_render_util PRIVATE ${BV_WARNINGS})
target_compile_definitions(bv_render_util PRIVATE _POSIX_C_SOURCE=200809L)
target_include_directories(bv_render_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(bv_render_util PUBLIC bumpview_core m)

set(BV_RENDER_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${BV_RENDER_OUT})

add_executable(test_normal_cells test_normal_cells.c)
target_compile_options(test_normal_cells PRIVATE ${BV_WARNINGS})
target_link_libraries(test_normal_cells PRIVATE bv_render_util)
foreach(case normal_tangent normal_tangent_mirror)
    add_test(NAME render.${case} COMMAND test_normal_cells ${case} ${BV_ASSETS_DIR} ${BV_RENDER_OUT})
    set_tests_properties(render.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

add_executable(test_asset_views test_asset_views.c)
target_compile_options(test_asset_views PRIVATE ${BV_WARNINGS})
target_link_libraries(test_asset_views PRIVATE bv_render_util)
foreach(case orientation texture_coordinate texture_transform texture_transform_multi)
    add_test(NAME render.${case} COMMAND test_asset_views ${case} ${BV_ASSETS_DIR} ${BV_RENDER_OUT})
    set_tests_properties(render.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# Uploading only the mip levels a view can sample leaves every pixel as it was.
add_executable(test_texture_detail test_texture_detail.c)
target_compile_options(test_texture_detail PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_texture_detail PRIVATE _POSIX_C_SOURCE=200809L)
target_include_directories(test_texture_detail PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(test_texture_detail PRIVATE bv_render_util)
add_test(NAME render.texture_detail_same_pixels COMMAND test_texture_detail ${BV_ASSETS_DIR})
set_tests_properties(render.texture_detail_same_pixels PROPERTIES SKIP_RETURN_CODE 77)

# Colour textures that keep only the channels their uses read (r8, rg8) draw the bytes of whole
# ones, and grey images read as (L, L, L).
add_test(NAME render.color_layouts_same_pixels
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/color_layouts_test.py
                 $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/color_layouts)
set_tests_properties(render.color_layouts_same_pixels PROPERTIES SKIP_RETURN_CODE 77)

# The read-back (resolve and glReadPixels) gives the bytes it gave before it was made cheaper:
# the old way is kept in the test as the reference.
add_executable(test_readback test_readback.c)
target_compile_options(test_readback PRIVATE ${BV_WARNINGS})
target_include_directories(test_readback PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(test_readback PRIVATE bv_render_util)
add_test(NAME render.readback_same_bytes COMMAND test_readback ${BV_ASSETS_DIR} ${BV_RENDER_OUT})
set_tests_properties(render.readback_same_bytes PROPERTIES SKIP_RETURN_CODE 77)

# The orbit camera's target: at the bounds' centre the default view's bytes; moved, the scene
# moves across the image as the projection predicts.
add_executable(test_camera_target test_camera_target.c)
target_compile_options(test_camera_target PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_camera_target PRIVATE _DEFAULT_SOURCE)
target_link_libraries(test_camera_target PRIVATE bv_render_util)
add_test(NAME render.camera_target COMMAND test_camera_target ${BV_RENDER_OUT})

# Exposure and the tone maps against their published formulas, applied to the untone-mapped render.
add_executable(test_tone_map test_tone_map.c)
target_compile_options(test_tone_map PRIVATE ${BV_WARNINGS})
target_link_libraries(test_tone_map PRIVATE bv_render_util)
add_test(NAME render.tone_map COMMAND test_tone_map)

# A transparent background: RGBA with the scene's coverage as alpha, straight colour that,
# composited over the background, gives the opaque render.
add_executable(test_transparent test_transparent.c)
target_compile_options(test_transparent PRIVATE ${BV_WARNINGS})
target_link_libraries(test_transparent PRIVATE bv_render_util)
add_test(NAME render.transparent_background COMMAND test_transparent ${BV_ASSETS_DIR})

# The coat layers (KHR_materials_ior, _specular, _clearcoat, _sheen) on synthetic scenes:
# loaded and exported with every value, and each drawn with and without, against the numbers
# their specs predict.
foreach(case load assets)
    add_test(NAME render.coat_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/coat_layers_test.py ${case}
                     $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/coat)
    set_tests_properties(render.coat_${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
add_executable(test_coat_layers test_coat_layers.c)
target_compile_options(test_coat_layers PRIVATE ${BV_WARNINGS})
target_link_libraries(test_coat_layers PRIVATE bv_render_util)
target_include_directories(test_coat_layers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
foreach(case clearcoat clearcoat_normal sheen ior specular)
    add_test(NAME render.coat_${case} COMMAND test_coat_layers ${case} ${BV_ASSETS_DIR} ${BV_RENDER_OUT})
endforeach()

# KHR_materials_variants, EXT_mesh_gpu_instancing and the points and lines modes, on the shared
# SheenChair, SimpleInstancing and MeshPrimitiveModes (scene_rest_test.py says what each checks).
foreach(case variants instancing modes)
    add_test(NAME render.scene_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scene_rest_test.py ${case}
                     $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scene_rest)
    set_tests_properties(render.scene_${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
