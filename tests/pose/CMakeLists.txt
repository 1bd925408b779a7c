# Animation, skins and morph targets: `bumpview export --bake-pose` against the independent
# evaluation of gltf_reference.py (the spec's formulas in Python, no code of ours), orthonormal
# frames with a mirrored joint, the scene as authored, --frames, and bad animation data.

find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(BV_POSE_CASES skins nodes morphs interpolation frames defaults shots sequence bad_input inspect)
foreach(case IN LISTS BV_POSE_CASES)
    add_test(NAME pose.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pose_test.py ${case}
                     $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work_${case})
    set_tests_properties(pose.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
