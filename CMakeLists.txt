cmake_minimum_required(VERSION 3.21)
project(bumpview VERSION 0.1.0 LANGUAGES C CXX)

# C17 for the core and the command; C++17 only in third_party_glue/.
set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(BV_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(BV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
# Debian's OpenImageIO CMake package names tools of openimageio-tools that we do not need, so
# the library is found through its pkg-config file instead.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(draco CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(glfw3 3.3 CONFIG REQUIRED)

set(BV_WARNINGS -Wall -Wextra -Wpedantic)
if(BV_WERROR)
    list(APPEND BV_WARNINGS -Werror)
endif()
if(BV_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

# Shaders are embedded into the binary so that it runs from any directory.
# Every file in shaders/, each as bvi_shader_<name>_<extension> (gpu/shader_sources.h).
file(GLOB BV_SHADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_SOURCE_DIR}/shaders/*.frag ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
list(SORT BV_SHADERS)
set(BV_SHADER_C ${CMAKE_BINARY_DIR}/generated/shader_sources.c)
string(REPLACE ";" "|" BV_SHADER_ARGUMENT "${BV_SHADERS}")
add_custom_command(
    OUTPUT ${BV_SHADER_C}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${BV_SHADER_C} -DSOURCES=${BV_SHADER_ARGUMENT}
            -P ${CMAKE_SOURCE_DIR}/scripts/embed_shaders.cmake
    VERBATIM
    DEPENDS ${BV_SHADERS} ${CMAKE_SOURCE_DIR}/scripts/embed_shaders.cmake
    COMMENT "Embedding GLSL shaders")

# OpenImageIO, for image files that are neither PNG nor JPEG, is a module of its own: linking it
# into the binary would load its 260 shared libraries at every start (0.5 s, 130 MiB measured).
# The module's file is embedded in the binary (which still runs from anywhere) and loaded from
# memory on first use (viewer/src/image/oiio_loader.c).
add_library(bumpview_oiio MODULE third_party_glue/oiio_module.cpp)
target_include_directories(bumpview_oiio PRIVATE viewer/src)
target_compile_options(bumpview_oiio PRIVATE ${BV_WARNINGS} -fvisibility=hidden)
target_link_libraries(bumpview_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(bumpview_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/modules)
set(BV_OIIO_MODULE_FILE ${CMAKE_BINARY_DIR}/modules/libbumpview_oiio.so)
set(BV_OIIO_BLOB_C ${CMAKE_BINARY_DIR}/generated/oiio_module_blob.c)
configure_file(scripts/oiio_module_blob.c.in ${BV_OIIO_BLOB_C} @ONLY)
set_source_files_properties(${BV_OIIO_BLOB_C} PROPERTIES OBJECT_DEPENDS ${BV_OIIO_MODULE_FILE})

# The C++ glue: tinygltf (with Draco) behind extern "C" functions.
add_library(bumpview_glue OBJECT
    third_party_glue/tinygltf_impl.cpp
    third_party_glue/asset_files.cpp
    third_party_glue/batch_jobs.cpp
    third_party_glue/gltf_accessor.cpp
    third_party_glue/gltf_animation.cpp
    third_party_glue/gltf_draco.cpp
    third_party_glue/gltf_facts.cpp
    third_party_glue/gltf_fs.cpp
    third_party_glue/gltf_layers_lightpath.cpp
    third_party_glue/gltf_layers_coat.cpp
    third_party_glue/gltf_variants.cpp
    third_party_glue/gltf_load.cpp
    third_party_glue/gltf_precheck.cpp
    third_party_glue/gltf_ranges.cpp
    third_party_glue/gltf_rewrite.cpp
    third_party_glue/gltf_write.cpp
    third_party_glue/image_decode.cpp
    third_party_glue/scenario_jobs.cpp)
target_include_directories(bumpview_glue PRIVATE viewer/include viewer/src third_party_glue)
# tinygltf's own code is not ours to fix; its warnings would bury ours.
target_compile_options(bumpview_glue PRIVATE ${BV_WARNINGS})
set_source_files_properties(third_party_glue/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(bumpview_glue PRIVATE draco::draco nlohmann_json::nlohmann_json)

# The neutral studio's prefiltered environment and the split-sum lookup table are made at build
# time by a program that links the core's own environment code (viewer/bake/), and compiled into
# the core as C arrays, so that no run computes them.
set(BV_BAKE_SOURCES
    viewer/bake/environment_bake.c
    viewer/src/environment/brdf_lut.c
    viewer/src/environment/cube_map.c
    viewer/src/environment/neutral_studio.c
    viewer/src/environment/panorama.c
    viewer/src/environment/prefilter.c
    viewer/src/environment/spherical_harmonics.c
    viewer/src/normalmap/half_float.c
    viewer/src/util/error.c
    viewer/src/util/large_alloc.c
    viewer/src/util/parallel.c)
add_executable(environment_bake ${BV_BAKE_SOURCES})
target_include_directories(environment_bake PRIVATE viewer/include viewer/src)
target_compile_definitions(environment_bake PRIVATE _POSIX_C_SOURCE=200809L)
target_compile_options(environment_bake PRIVATE ${BV_WARNINGS})
target_link_libraries(environment_bake PRIVATE Threads::Threads m)
set(BV_ENVIRONMENT_C ${CMAKE_BINARY_DIR}/generated/environment_embedded.c)
add_custom_command(
    OUTPUT ${BV_ENVIRONMENT_C}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated
    COMMAND environment_bake ${BV_ENVIRONMENT_C}
    DEPENDS environment_bake
    COMMENT "Prefiltering the neutral environment and the split-sum LUT")

# The static core library: viewer/src + the glue.
# Every C file under viewer/src: the stage folders (docs/architecture.md).
file(GLOB_RECURSE BV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/viewer/src/*.c)
add_library(bumpview_core STATIC
    ${BV_CORE_SOURCES}
    ${BV_SHADER_C}
    ${BV_OIIO_BLOB_C}
    ${BV_ENVIRONMENT_C}
    $<TARGET_OBJECTS:bumpview_glue>)
target_include_directories(bumpview_core
    PUBLIC viewer/include
    PRIVATE viewer/src third_party_glue)
target_compile_definitions(bumpview_core PRIVATE _POSIX_C_SOURCE=200809L)
# The BC5 encoder's AVX2 build: that one file with -mavx2, called only where the processor has it
# (bc5.c dispatches). Source properties hold in the directory that sets them: every directory
# whose targets compile these files calls this.
function(bv_bc5_source_flags)
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
        set_source_files_properties(${PROJECT_SOURCE_DIR}/viewer/src/normalmap/bc5_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2")
        set_source_files_properties(${PROJECT_SOURCE_DIR}/viewer/src/normalmap/bc5.c PROPERTIES COMPILE_DEFINITIONS BV_BC5_HAVE_AVX2)
    endif()
endfunction()
bv_bc5_source_flags()
target_compile_options(bumpview_core PRIVATE $<$<COMPILE_LANGUAGE:C>:${BV_WARNINGS}>)
target_link_libraries(bumpview_core
    PUBLIC OpenGL::OpenGL OpenGL::EGL PNG::PNG JPEG::JPEG draco::draco Threads::Threads m
           ${CMAKE_DL_LIBS}
    PRIVATE glfw)
add_dependencies(bumpview_core bumpview_oiio)

# The command: every C file of viewer/cli, one per command and the parts they share.
file(GLOB BV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/viewer/cli/*.c)
add_executable(bumpview ${BV_CLI_SOURCES})
target_compile_definitions(bumpview PRIVATE _POSIX_C_SOURCE=200809L)
target_compile_options(bumpview PRIVATE ${BV_WARNINGS})
target_link_libraries(bumpview PRIVATE bumpview_core)

add_executable(write_sample_glb samples/write_sample_glb.c)
target_compile_options(write_sample_glb PRIVATE ${BV_WARNINGS})
target_link_libraries(write_sample_glb PRIVATE bumpview_core)

# The sample program of the C API: a file rendered headless to PNG with bumpview.h alone.
add_executable(render_to_png samples/render_to_png.c)
target_compile_options(render_to_png PRIVATE ${BV_WARNINGS})
target_link_libraries(render_to_png PRIVATE bumpview_core)

# Install rules, the shared library libbumpview, pkg-config and CMake packages, CPack (docs/install.md).
include(cmake/install.cmake)

enable_testing()
add_subdirectory(tests)
