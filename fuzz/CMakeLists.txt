# libFuzzer targets (issue 9): the glTF and OBJ loading path (load, pose, flatten, render a
# tiny frame) and grid build + trace on random triangles and lights, checked against the
# brute-force reference. Seeds: tests/fuzz_corpus/<target>/. scripts/run-sanitizers.sh
# builds them into build-asan/ (with the sanitized tests) and runs each for a bounded time.
#
# Coverage needs the libraries instrumented too: configure the whole tree with
#   -DCMAKE_CXX_COMPILER=clang++ -DGNOMON_BUILD_FUZZ=ON
#   -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
#   -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
# (flags for the whole tree, not per target: every library a fuzzer links must carry them).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GNOMON_BUILD_FUZZ needs clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libclang-rt-14-dev)")
endif()
if(NOT TARGET gnomon::engine OR NOT TARGET gnomon_shadows_test_support)
  message(FATAL_ERROR "GNOMON_BUILD_FUZZ needs the engine and the tests "
                      "(GNOMON_BUILD_ENGINE=ON, GNOMON_BUILD_TESTS=ON)")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "fuzz/: the libraries are not instrumented for coverage; see fuzz/CMakeLists.txt")
endif()

function(gnomon_add_fuzzer name source)
  add_executable(${name} ${source} ${ARGN})
  target_link_libraries(${name} PRIVATE gnomon::engine gnomon_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# One source, two file types: the loader is chosen by extension (glTF sniffs JSON or GLB).
gnomon_add_fuzzer(fuzz_gltf_load fuzz_scene_load.cpp)
target_compile_definitions(fuzz_gltf_load PRIVATE GNOMON_FUZZ_EXTENSION=".glb")
gnomon_add_fuzzer(fuzz_obj_load fuzz_scene_load.cpp)
target_compile_definitions(fuzz_obj_load PRIVATE GNOMON_FUZZ_EXTENSION=".obj")
# The module against the reference under tests/shadows' tie policy.
gnomon_add_fuzzer(fuzz_grid_trace fuzz_grid_trace.cpp)
target_link_libraries(fuzz_grid_trace PRIVATE gnomon_shadows_test_support)
