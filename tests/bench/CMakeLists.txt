# Benchmarks: built with the project (so that CI keeps them compiling), never registered in ctest.
# tests/bench/load_bench.sh runs them; shot_bench.sh times the bumpview command.

# Load time of bv_scene_create, phase by phase, and the generator of the skipping benchmark's
# files (tests/assets/unused_scene.c).
add_executable(load_bench load_bench.c)
target_compile_options(load_bench PRIVATE ${BV_WARNINGS})
target_compile_definitions(load_bench PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(load_bench PRIVATE bumpview_core bv_unused_scene)

# The baseline: tinygltf's default loading (built-in stb_image decoding) through Debian's shared
# library, as packaged; nothing of bumpview is linked in.
find_package(TinyGLTF CONFIG REQUIRED)
add_executable(bench_tinygltf_default ${PROJECT_SOURCE_DIR}/third_party_glue/bench_tinygltf_default.cpp)
target_compile_options(bench_tinygltf_default PRIVATE ${BV_WARNINGS})
target_link_libraries(bench_tinygltf_default PRIVATE TinyGLTF::TinyGLTF)

# MikkTSpace on a generated 2-million-triangle grid (tangent_bench.sh adds the npm reference).
add_executable(tangent_bench tangent_bench.c)
target_compile_options(tangent_bench PRIVATE ${BV_WARNINGS})
target_compile_definitions(tangent_bench PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(tangent_bench PRIVATE bv_test_meshes)

# The cost of fresh memory in small and huge pages (viewer/src/large_alloc.h).
add_executable(page_bench page_bench.c)
target_compile_options(page_bench PRIVATE ${BV_WARNINGS})
target_include_directories(page_bench PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(page_bench PRIVATE bumpview_core)
