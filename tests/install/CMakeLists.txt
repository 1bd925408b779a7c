# The installed tree, used as a user would (install.*): `cmake --install` of this build into a
# folder here (install.prefix, which also checks the library's exports and runs the installed
# command from elsewhere), then samples/render_to_png.c built out of tree against it through
# pkg-config (install.pkg_config) and through find_package(bumpview) (install.find_package),
# each program's render compared with the golden; and the Debian package of `cpack -G DEB`
# (install.deb): its fields and files, and the same program built against it unpacked into a
# scratch root. Skipped (77) without the shared assets.

# A sanitized build's library needs the sanitizer runtimes in the program that loads it.
set(BV_INSTALL_TEST_FLAGS "")
if(BV_SANITIZE)
    set(BV_INSTALL_TEST_FLAGS "-fsanitize=address,undefined")
endif()

set(BV_INSTALL_TEST_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
foreach(case prefix pkg_config find_package deb)
    add_test(NAME install.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${case}
                     ${PROJECT_BINARY_DIR} ${BV_INSTALL_TEST_WORK})
    set_tests_properties(install.${case} PROPERTIES
        SKIP_RETURN_CODE 77
        ENVIRONMENT "BV_SOURCE_DIR=${PROJECT_SOURCE_DIR};BV_ASSETS_DIR=${BV_ASSETS_DIR};BV_LIBDIR=${CMAKE_INSTALL_LIBDIR};BV_VERSION=${PROJECT_VERSION};BV_SOVERSION=${BV_SOVERSION};BV_CC=${CMAKE_C_COMPILER};BV_CMAKE=${CMAKE_COMMAND};BV_CPACK=${CMAKE_CPACK_COMMAND};BV_GENERATOR=${CMAKE_GENERATOR};BV_PKG_CONFIG=${PKG_CONFIG_EXECUTABLE};BV_FLAGS=${BV_INSTALL_TEST_FLAGS}")
endforeach()
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP bv_installed)
set_tests_properties(install.pkg_config install.find_package PROPERTIES FIXTURES_REQUIRED bv_installed)
