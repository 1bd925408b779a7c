# `cpack -G DEB` in the build directory: one Debian package, bumpview_<version>_<arch>.deb, of
# the files that `cmake --install` puts under the prefix, installed under /usr (CPack's DEB default).

set(BV_PACKAGE_MAINTAINER "bumpview maintainers <bumpview@localhost>" CACHE STRING
    "The Maintainer field of the Debian package (cpack -G DEB)")

set(CPACK_PACKAGE_NAME bumpview)
set(CPACK_PACKAGE_VENDOR bumpview)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${BV_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "bumpview renders glTF 2.0 models (normal maps, tangents, PBR
and Phong shading) in a window or headless through EGL, and checks their
normal maps and tangents. This package holds the bumpview command, the C API
as the shared library libbumpview with its header bumpview.h, a pkg-config
file and a CMake package (find_package(bumpview) gives bumpview::bumpview).")
set(CPACK_PACKAGE_CONTACT "${BV_PACKAGE_MAINTAINER}")
set(CPACK_GENERATOR DEB)
# The build's debugging information stays in the build tree.
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${BV_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Depends: what dpkg-shlibdeps finds in the command and the library (OpenGL, EGL, libpng,
# libjpeg, Draco, GLFW, the C and C++ runtimes), and a shlibs file for libbumpview itself.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
# The SONAME changes with the ABI, so any later package of the same SONAME will do.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
# The OpenImageIO module (images that are neither PNG nor JPEG) is embedded and loaded from
# memory, out of dpkg-shlibdeps' sight: its library's package is found here. Mesa's llvmpipe
# (libgl1-mesa-dri) renders where there is no GPU.
set(BV_RECOMMENDS libgl1-mesa-dri)
find_program(BV_DPKG_QUERY dpkg-query)
if(BV_DPKG_QUERY AND OIIO_LINK_LIBRARIES)
    foreach(library IN LISTS OIIO_LINK_LIBRARIES)
        if(library MATCHES "libOpenImageIO\\.so$")
            file(REAL_PATH "${library}" library_file)
            execute_process(COMMAND ${BV_DPKG_QUERY} --search "${library_file}"
                            OUTPUT_VARIABLE owner ERROR_QUIET RESULT_VARIABLE status)
            if(status EQUAL 0 AND owner MATCHES "^([^:, ]+)")
                list(APPEND BV_RECOMMENDS ${CMAKE_MATCH_1})
            endif()
        endif()
    endforeach()
endif()
list(JOIN BV_RECOMMENDS ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS)

# `cpack --config CPackSourceConfig.cmake`: the sources alone, without builds or checkouts of tools.
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\.git/" "/\\.git$" "/build/" "/build-[^/]*/" "/node_modules/" "/node_modules$")

include(CPack)
