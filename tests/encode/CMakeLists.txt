# "bumpview encode" and bv_normal_map_encode: DDS files checked by an independent reader
# (dds_check.py, standard library only), the figures, the GPU decode check, the errors.

find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_test(NAME encode.dds_check_selftest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dds_check_selftest.py)

set(BV_ENCODE_CASES
    dds_rgb8 dds_rg8 dds_bc5 dds_bc5_driver dds_oct8 dds_rgb16f gpu_check json_order table
    no_gpu grey_source missing_file not_an_image unknown_format unwritable_output help)
foreach(case IN LISTS BV_ENCODE_CASES)
    add_test(NAME encode.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/encode_test.py ${case}
                     $<TARGET_FILE:bumpview> ${CMAKE_CURRENT_BINARY_DIR}/work)
endforeach()

add_executable(test_encode_api test_encode_api.c)
target_compile_options(test_encode_api PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_encode_api PRIVATE _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
target_include_directories(test_encode_api PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/viewer/src)
target_link_libraries(test_encode_api PRIVATE bumpview_core m)
add_test(NAME encode.api COMMAND test_encode_api ${CMAKE_CURRENT_BINARY_DIR})
