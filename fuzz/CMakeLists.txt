# libFuzzer targets (clang, with ASan and UBSan; the whole build is instrumented when
# PIPEDIFF_FUZZ is on: see the top CMakeLists.txt). scripts/fuzz.sh builds and runs them.
set(PIPEDIFF_FUZZ_TARGETS obj mtl ppm image scene bvh)
add_custom_target(pipediff_fuzzers)
foreach(name ${PIPEDIFF_FUZZ_TARGETS})
  add_executable(pipediff_fuzz_${name} ${name}_fuzz.cpp)
  target_link_options(pipediff_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(pipediff_fuzzers pipediff_fuzz_${name})
endforeach()
target_link_libraries(pipediff_fuzz_obj PRIVATE pipediff_scene)
target_link_libraries(pipediff_fuzz_mtl PRIVATE pipediff_scene)
target_link_libraries(pipediff_fuzz_ppm PRIVATE pipediff_image)
target_link_libraries(pipediff_fuzz_image PRIVATE pipediff_image)
target_link_libraries(pipediff_fuzz_scene PRIVATE pipediff_scene)
target_compile_definitions(pipediff_fuzz_scene PRIVATE
  PIPEDIFF_FUZZ_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
target_link_libraries(pipediff_fuzz_bvh PRIVATE pipediff_reference)
