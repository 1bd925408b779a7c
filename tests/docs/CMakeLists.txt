# The documentation (README.md, docs/*.md) checked against the tree and the build (docs.*): links
# and anchors resolve, named files exist, every command and option of the help is documented, the
# README's command examples run and its C example compiles and renders.

set(BV_DOCS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME docs.links COMMAND ${Python3_EXECUTABLE} ${BV_DOCS_DIR}/check_links.py ${PROJECT_SOURCE_DIR})
# The link checker on a made-up tree with known broken links: it must find exactly those.
add_test(NAME docs.links_self_test COMMAND ${Python3_EXECUTABLE} ${BV_DOCS_DIR}/check_links.py --self-test)
add_test(NAME docs.paths COMMAND ${Python3_EXECUTABLE} ${BV_DOCS_DIR}/check_paths.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.options
         COMMAND ${Python3_EXECUTABLE} ${BV_DOCS_DIR}/check_options.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:bumpview>)

add_test(NAME docs.readme_commands
         COMMAND ${Python3_EXECUTABLE} ${BV_DOCS_DIR}/readme_commands.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme-commands)
set_tests_properties(docs.readme_commands PROPERTIES SKIP_RETURN_CODE 77)

# The README's C example, extracted whenever the README changes. Not in the default build: the
# test builds it, so that a stale example fails docs.api_example rather than everyone's build.
set(BV_DOCS_EXAMPLE_C ${CMAKE_CURRENT_BINARY_DIR}/readme_example.c)
add_custom_command(
    OUTPUT ${BV_DOCS_EXAMPLE_C}
    COMMAND ${Python3_EXECUTABLE} ${BV_DOCS_DIR}/extract_c_example.py ${PROJECT_SOURCE_DIR}/README.md
            ${BV_DOCS_EXAMPLE_C}
    DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${BV_DOCS_DIR}/extract_c_example.py ${BV_DOCS_DIR}/mdtools.py
    COMMENT "Extracting the README's C example"
    VERBATIM)
add_executable(docs_api_example EXCLUDE_FROM_ALL ${BV_DOCS_EXAMPLE_C})
target_compile_options(docs_api_example PRIVATE ${BV_WARNINGS})
target_link_libraries(docs_api_example PRIVATE bumpview_core)
add_test(NAME docs.api_example
         COMMAND ${Python3_EXECUTABLE} ${BV_DOCS_DIR}/api_example.py ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 $<TARGET_FILE:docs_api_example> $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/api-example)
