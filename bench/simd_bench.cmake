# gnomon-simd-bench (docs/simd.md): our Simd<N> kernels against the same kernels in Google
# Highway, under Google Benchmark. Built only when both are found (libbenchmark-dev,
# libhwy-dev); Highway stays out of the module, which depends on GLM and the standard library.
find_package(benchmark QUIET)
find_package(hwy QUIET)
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  message(STATUS "gnomon-simd-bench skipped: its ISA table is x86-64 only")
  return()
endif()
if(NOT TARGET benchmark::benchmark OR NOT TARGET hwy::hwy)
  message(STATUS "gnomon-simd-bench skipped: needs Google Benchmark (libbenchmark-dev) and Highway (libhwy-dev)")
  return()
endif()

# Our side's per-target glue: the any-hit kernel compiled once per ISA with the flags the
# module's gnomon_add_kernels uses (shadows/CMakeLists.txt).
set(_gnomon_simd_isa_objects "")
function(gnomon_add_bench_anyhit isa lanes)
  add_library(gnomon_bench_anyhit_${isa} OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/simd_anyhit_isa.cpp)
  target_include_directories(gnomon_bench_anyhit_${isa} PRIVATE
    ${PROJECT_SOURCE_DIR}/shadows/include ${PROJECT_SOURCE_DIR}/shadows/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(gnomon_bench_anyhit_${isa} PRIVATE glm::glm gnomon_warnings)
  target_compile_definitions(gnomon_bench_anyhit_${isa} PRIVATE GNOMON_ISA=${isa} GNOMON_ISA_LANES=${lanes})
  target_compile_options(gnomon_bench_anyhit_${isa} PRIVATE -ffp-contract=off ${ARGN})
  set(_gnomon_simd_isa_objects ${_gnomon_simd_isa_objects} $<TARGET_OBJECTS:gnomon_bench_anyhit_${isa}> PARENT_SCOPE)
endfunction()
gnomon_add_bench_anyhit(scalar 1)
gnomon_add_bench_anyhit(sse2 4)
gnomon_add_bench_anyhit(avx2 8 -mavx2 -mfma)
gnomon_add_bench_anyhit(avx512 16 -mavx512f -mavx2 -mfma)

add_executable(gnomon-simd-bench
  ${CMAKE_CURRENT_SOURCE_DIR}/simd_width_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simd_bench_inputs.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simd_reference.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simd_hwy_kernels.cpp
  ${_gnomon_simd_isa_objects})
# The bench reaches into the module's internals (kernel entry points, setups), as tests do.
target_include_directories(gnomon-simd-bench PRIVATE
  ${PROJECT_SOURCE_DIR}/shadows/src ${CMAKE_CURRENT_SOURCE_DIR})
# foreach_target.h re-includes simd_hwy_kernels.cpp by name: its directory is on the path above.
target_compile_options(gnomon-simd-bench PRIVATE -ffp-contract=off)
target_link_libraries(gnomon-simd-bench PRIVATE
  gnomon::shadows hwy::hwy benchmark::benchmark gnomon_warnings)

if(GNOMON_BUILD_TESTS)
  # Correctness only (no timing is asserted): every variant, ours per ISA and Highway per
  # target, must reproduce the plain reference loops bit for bit.
  add_test(NAME gnomon_simd_bench_verify COMMAND gnomon-simd-bench --verify-only)
  set_tests_properties(gnomon_simd_bench_verify PROPERTIES LABELS bench TIMEOUT 60)
endif()
