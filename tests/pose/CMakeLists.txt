# Animation, skins and morph targets: `bumpview export --bake-pose` against the independent
# evaluation of gltf_reference.py (the spec's formulas in Python, no code of ours), orthonormal
# frames with a mirrored joint, the scene as authored, --frames, and bad animation data.

find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(BV_POSE_CASES skins nodes morphs interpolation frames defaults shots sequence bad_input inspect batch)
foreach(case IN LISTS BV_POSE_CASES)
    add_test(NAME pose.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pose_test.py ${case}
                     $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work_${case})
    set_tests_properties(pose.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

add_executable(test_pose_api test_pose_api.c)
target_compile_options(test_pose_api PRIVATE ${BV_WARNINGS})
target_link_libraries(test_pose_api PRIVATE bumpview_core m)
add_test(NAME pose.api
         COMMAND test_pose_api ${BV_ASSETS_DIR}/CesiumMan/glTF-Binary/CesiumMan.glb
                 ${BV_ASSETS_DIR}/BrainStem/glTF-Draco/BrainStem.gltf
                 ${BV_ASSETS_DIR}/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb
                 ${BV_ASSETS_DIR}/BoxAnimated/glTF-Binary/BoxAnimated.glb)

# GPU skinning and morphing against the CPU bake (normal view, goldens' threshold).
add_test(NAME pose.gpu_equals_cpu
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gpu_pose_test.py
                 $<TARGET_FILE:bumpview> ${BV_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work_gpu)
set_tests_properties(pose.gpu_equals_cpu PROPERTIES SKIP_RETURN_CODE 77)

add_executable(test_gpu_pose test_gpu_pose.c)
target_compile_options(test_gpu_pose PRIVATE ${BV_WARNINGS})
target_compile_definitions(test_gpu_pose PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(test_gpu_pose PRIVATE bumpview_core m)
add_test(NAME pose.gpu_uploads_once
         COMMAND test_gpu_pose ${BV_ASSETS_DIR}/CesiumMan/glTF-Binary/CesiumMan.glb
                 ${BV_ASSETS_DIR}/BrainStem/glTF-Draco/BrainStem.gltf
                 ${BV_ASSETS_DIR}/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb)
