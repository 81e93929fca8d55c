# SPDX-License-Identifier: MIT
# Fuzz targets (issue 12). Each target is one entry file, NAME.dict beside it, a seed corpus
# in corpus/NAME and past findings in regressions/NAME. Adding one is one shadelab_fuzz_target
# line here; `make fuzz` and the replay test pick it up by name.
#
# Two builds use this file:
#  - SHADELAB_FUZZ=ON (clang, `make fuzz`): fuzz_NAME, a libFuzzer binary with ASan and UBSan.
#  - the normal build: fuzz_replay_NAME, the same entry point driven by ReplayMain.cpp over the
#    seeds and regressions, as the CTest case fuzz.replay.NAME under a memory and time bound.
set(SHADELAB_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(shadelab_fuzz_target name source)
    set(libraries ${ARGN})
    if(SHADELAB_FUZZ)
        add_executable(fuzz_${name} ${source})
        target_link_libraries(fuzz_${name} PRIVATE ${libraries} shadelab_warnings)
        target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
        set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                      ${PROJECT_BINARY_DIR}/fuzz)
    else()
        add_executable(fuzz_replay_${name} ReplayMain.cpp ${source})
        target_link_libraries(fuzz_replay_${name} PRIVATE ${libraries} shadelab_warnings)
        set(memory_mb 1024)
        set(seconds 60)
        if(SHADELAB_SANITIZE)
            set(memory_mb 0)
            set(seconds 300)
        endif()
        add_test(NAME fuzz.replay.${name}
                 COMMAND ${PROJECT_SOURCE_DIR}/tests/hostile/bounded.sh ${memory_mb} ${seconds}
                         $<TARGET_FILE:fuzz_replay_${name}> ${SHADELAB_FUZZ_DIR}/corpus/${name}
                         ${SHADELAB_FUZZ_DIR}/regressions/${name})
        set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS hostile)
    endif()
endfunction()

shadelab_fuzz_target(scene SceneFuzz.cpp shadelab_scene)
shadelab_fuzz_target(obj ObjFuzz.cpp shadelab_geometry)
shadelab_fuzz_target(image ImageFuzz.cpp shadelab_io)
shadelab_fuzz_target(mtl MtlFuzz.cpp shadelab_geometry)
shadelab_fuzz_target(gltf GltfFuzz.cpp shadelab_geometry)
shadelab_fuzz_target(brdf ModelFileFuzz.cpp shadelab_lighting)
