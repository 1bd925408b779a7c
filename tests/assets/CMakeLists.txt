# The loader on the shared Khronos sample models (read in place from BV_ASSETS_DIR, never copied)
# and on a generated file. One ctest test per group; each exits 77 (skipped) when the assets are
# absent, except skip_unused, which writes its own file.

# The generated scene is shared with tests/bench/load_bench.
add_library(bv_unused_scene STATIC unused_scene.c)
target_include_directories(bv_unused_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bv_unused_scene PRIVATE ${BV_WARNINGS})
target_compile_definitions(bv_unused_scene PRIVATE _POSIX_C_SOURCE=200809L) # open_memstream

add_executable(test_assets test_assets.c)
target_compile_options(test_assets PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_assets PRIVATE _POSIX_C_SOURCE=200809L)
# The internal scene (scene.h, scene_data.h) for the geometry checks; check.h from tests/.
target_include_directories(test_assets PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_assets PRIVATE bumpview_core bv_unused_scene m)

set(BV_ASSET_GROUPS render_all draco_matches multiple_scenes sparse uri_spaces skip_unused
    unassociated_alpha)
foreach(group IN LISTS BV_ASSET_GROUPS)
    add_test(NAME assets.${group}
             COMMAND test_assets ${group} ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(assets.${group} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# Our PNG and JPEG codecs decode every image of the shared models exactly as OpenImageIO does.
add_executable(test_codecs test_codecs.c)
target_compile_options(test_codecs PRIVATE ${BV_WARNINGS})
target_include_directories(test_codecs PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src
                           ${PROJECT_SOURCE_DIR}/third_party_glue ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_codecs PRIVATE bumpview_core)
add_test(NAME assets.codecs_match_oiio COMMAND test_codecs ${BV_ASSETS_DIR})
set_tests_properties(assets.codecs_match_oiio PROPERTIES SKIP_RETURN_CODE 77)
# Our PNG writer: what it writes, OpenImageIO and our decoder read back as written.
add_test(NAME assets.png_writer COMMAND test_codecs --write ${CMAKE_CURRENT_BINARY_DIR}/png-written)
# ...and every kind of PNG (bit depths, palettes, transparency, interlacing), made by the test.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME assets.codecs_png_kinds
         COMMAND sh -c "rm -rf \"$1\" && \"$2\" \"$3\" \"$1\" && \"$4\" \"$1\" png"
                 sh ${CMAKE_CURRENT_BINARY_DIR}/png-kinds ${Python3_EXECUTABLE}
                 ${CMAKE_CURRENT_SOURCE_DIR}/make_png_kinds.py $<TARGET_FILE:test_codecs>)
