# What `cmake --install` puts under the prefix, and the Debian package (`cpack -G DEB`) made of
# the same files (docs/install.md):
#
#   bin/bumpview                              the command (self-contained: shaders and the
#                                             OpenImageIO module are embedded)
#   include/bumpview.h                        the C API, the only public header
#   lib/libbumpview.so.X.Y.Z                  the C API as a shared library: exports bv_* alone
#   lib/libbumpview.so.SOVERSION, .so         its SONAME link and the link-time name
#   lib/pkgconfig/bumpview.pc                 pkg-config: `pkg-config --cflags --libs bumpview`
#   lib/cmake/bumpview/bumpviewConfig*.cmake  find_package(bumpview) gives bumpview::bumpview
#   share/doc/bumpview/install.md             this layout, and how to build against it
#
# lib/ is GNUInstallDirs' CMAKE_INSTALL_LIBDIR (lib/<multiarch> on Debian when the prefix is /usr).
#
# The library is the static core (bumpview_core, which the command and the tests link) taken whole
# into a shared object, so the core's and the glue's objects are built position-independent. Its
# dependencies (OpenGL, EGL, libpng, libjpeg, Draco, the C++ runtime, GLFW) are its own NEEDED
# entries: a program that uses bumpview.h links -lbumpview and nothing else.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(BV_DESCRIPTION "glTF 2.0 viewer and headless renderer with a C API")

# An ABI of 0.x may change with every minor version; from 1.0 on, with the major one.
if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(BV_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
    set(BV_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()

# Position-independent objects for the shared library. -fno-semantic-interposition keeps the code
# what it is in the executable (calls between the library's own functions stay direct and may be
# inlined): nothing is interposed on a library whose internals are not exported.
set_target_properties(bumpview_core bumpview_glue PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
    target_compile_options(bumpview_core PRIVATE -fno-semantic-interposition)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(bumpview_glue PRIVATE -fno-semantic-interposition)
endif()

# The shared library: every object of the core (not only those that a first symbol pulls in),
# exporting the bv_* functions of bumpview.h and nothing else (cmake/bumpview.map). Its one source
# is the public header compiled on its own.
add_library(bumpview_shared SHARED ${PROJECT_SOURCE_DIR}/cmake/bumpview_shared.c)
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.24)
    target_link_libraries(bumpview_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,bumpview_core>")
else()
    target_link_libraries(bumpview_shared PRIVATE -Wl,--whole-archive bumpview_core -Wl,--no-whole-archive)
endif()
target_compile_options(bumpview_shared PRIVATE ${BV_WARNINGS})
target_link_options(bumpview_shared PRIVATE
    "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/bumpview.map" "LINKER:--as-needed")
# Every symbol resolved at link time (the sanitizer runtimes come with the program instead).
if(NOT BV_SANITIZE)
    target_link_options(bumpview_shared PRIVATE "LINKER:--no-undefined")
endif()
set_property(TARGET bumpview_shared APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/bumpview.map)
set_target_properties(bumpview_shared PROPERTIES
    OUTPUT_NAME bumpview
    EXPORT_NAME bumpview
    VERSION ${PROJECT_VERSION}
    SOVERSION ${BV_SOVERSION}
    # The core holds C++ (the glue): the C++ driver links the C++ runtime in.
    LINKER_LANGUAGE CXX)
target_include_directories(bumpview_shared INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/viewer/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

install(TARGETS bumpview
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS bumpview_shared EXPORT bumpviewTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/viewer/include/bumpview.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/install.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

# pkg-config: the prefix from the .pc file's own place (${pcfiledir}), so that an installed tree
# moved elsewhere (`cmake --install --prefix`, DESTDIR, `dpkg -x` into a scratch root) still
# gives the right paths.
set(BV_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
    set(BV_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
    cmake_path(ABSOLUTE_PATH CMAKE_INSTALL_LIBDIR BASE_DIRECTORY "${CMAKE_INSTALL_PREFIX}" OUTPUT_VARIABLE BV_PC_LIBDIR)
    cmake_path(ABSOLUTE_PATH CMAKE_INSTALL_INCLUDEDIR BASE_DIRECTORY "${CMAKE_INSTALL_PREFIX}" OUTPUT_VARIABLE BV_PC_INCLUDEDIR)
else()
    file(RELATIVE_PATH BV_PC_UP "/prefix/${BV_PC_DIR}" "/prefix")
    string(REGEX REPLACE "/$" "" BV_PC_UP "${BV_PC_UP}")
    set(BV_PC_PREFIX "\${pcfiledir}/${BV_PC_UP}")
    set(BV_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
    set(BV_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/bumpview.pc.in ${PROJECT_BINARY_DIR}/install/bumpview.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/install/bumpview.pc DESTINATION ${BV_PC_DIR})

# CMake: find_package(bumpview CONFIG) gives the imported target bumpview::bumpview.
set(BV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bumpview)
install(EXPORT bumpviewTargets NAMESPACE bumpview:: DESTINATION ${BV_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bumpviewConfig.cmake.in
    ${PROJECT_BINARY_DIR}/install/bumpviewConfig.cmake
    INSTALL_DESTINATION ${BV_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# 0.x: a minor version may break the API, so 0.1 accepts 0.1.* alone; from 1.0 on, same major.
if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(BV_COMPATIBILITY SameMinorVersion)
else()
    set(BV_COMPATIBILITY SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/install/bumpviewConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY ${BV_COMPATIBILITY})
install(FILES ${PROJECT_BINARY_DIR}/install/bumpviewConfig.cmake
              ${PROJECT_BINARY_DIR}/install/bumpviewConfigVersion.cmake
        DESTINATION ${BV_CMAKE_DIR})

include(${CMAKE_CURRENT_LIST_DIR}/cpack.cmake)
