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
add_executable(bench_tinygltf_default bench_tinygltf_default.cpp)
target_compile_options(bench_tinygltf_default PRIVATE ${BV_WARNINGS})
target_link_libraries(bench_tinygltf_default PRIVATE TinyGLTF::TinyGLTF)

# MikkTSpace on a generated 2-million-triangle grid (tangent_bench.sh adds the npm reference).
add_executable(tangent_bench tangent_bench.c)
target_compile_options(tangent_bench PRIVATE ${BV_WARNINGS})
target_compile_definitions(tangent_bench PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(tangent_bench PRIVATE bv_test_meshes)

# The cost of fresh memory in small and huge pages (viewer/src/util/large_alloc.h).
add_executable(page_bench page_bench.c)
target_compile_options(page_bench PRIVATE ${BV_WARNINGS})
target_include_directories(page_bench PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(page_bench PRIVATE bumpview_core)

# BC5 on the shared normal maps (tests/bench/bc5_bench.sh), beside Debian's libsquish (through a
# small C++ file of the glue, linked only here) and stb_dxt (its header compiled in bc5_stb.c).
# (Debian's libsquish.pc has an empty prefix, which names /include; the files are found directly.)
find_path(BV_SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_library(BV_SQUISH_LIBRARY squish REQUIRED)
find_path(BV_STB_INCLUDE_DIR stb_dxt.h PATH_SUFFIXES stb REQUIRED)
add_executable(bc5_bench bc5_bench.c bc5_stb.c bench_squish.cpp)
target_compile_options(bc5_bench PRIVATE ${BV_WARNINGS})
set_source_files_properties(bc5_stb.c PROPERTIES COMPILE_OPTIONS "-w")
target_compile_definitions(bc5_bench PRIVATE _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
target_include_directories(bc5_bench PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src
                           ${BV_SQUISH_INCLUDE_DIR} ${BV_STB_INCLUDE_DIR})
target_link_libraries(bc5_bench PRIVATE bumpview_core ${BV_SQUISH_LIBRARY} m)
# Instruction counts of one encoding under callgrind (tests/bench/bc5_bench.sh ... count): our
# encoder's files and stb_dxt without the core library, images read by stb_image.
add_executable(bc5_count bc5_count.c bc5_count_image.c bc5_stb.c ${PROJECT_SOURCE_DIR}/viewer/src/normalmap/bc5.c
               ${PROJECT_SOURCE_DIR}/viewer/src/normalmap/bc5_avx2.c ${PROJECT_SOURCE_DIR}/viewer/src/util/parallel.c)
bv_bc5_source_flags()
set_source_files_properties(bc5_count_image.c PROPERTIES COMPILE_OPTIONS "-w")
target_compile_options(bc5_count PRIVATE ${BV_WARNINGS})
target_compile_definitions(bc5_count PRIVATE _POSIX_C_SOURCE=200809L)
target_include_directories(bc5_count PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src ${BV_STB_INCLUDE_DIR})
target_link_libraries(bc5_count PRIVATE Threads::Threads m)

# Frame time of the renderer per model, shading model, normal-map format and debug view
# (tests/bench/frame_bench.sh).
add_executable(frame_bench frame_bench.c)
target_compile_options(frame_bench PRIVATE ${BV_WARNINGS})
target_compile_definitions(frame_bench PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(frame_bench PRIVATE bumpview_core)

# The headless baseline of the window's frame time (tests/bench/view_bench.sh).
add_executable(orbit_bench orbit_bench.c)
target_compile_options(orbit_bench PRIVATE ${BV_WARNINGS})
target_compile_definitions(orbit_bench PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(orbit_bench PRIVATE bumpview_core)

# The CPU side of texture preparation on one image: the direct normal-map encoder against the
# float chain, and colour chains (texture_prep_bench IMAGE [RUNS]).
add_executable(texture_prep_bench texture_prep_bench.c)
target_compile_options(texture_prep_bench PRIVATE ${BV_WARNINGS})
target_compile_definitions(texture_prep_bench PRIVATE _POSIX_C_SOURCE=200809L)
target_include_directories(texture_prep_bench PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(texture_prep_bench PRIVATE bumpview_core)

# An environment file's first load (read, prefilter, cache write) against a cached one.
add_executable(environment_bench environment_bench.c)
target_compile_options(environment_bench PRIVATE ${BV_WARNINGS})
target_compile_definitions(environment_bench PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(environment_bench PRIVATE bumpview_core)
