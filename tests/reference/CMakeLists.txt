# The brute-force double-precision reference the shadows tests compare against. It uses only
# the module's public header types (no module code), so it stays independent of what it checks.
add_library(gnomon_reference STATIC brute_force_tracer.cpp)
target_include_directories(gnomon_reference
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shadows/include)
target_link_libraries(gnomon_reference PUBLIC glm::glm Threads::Threads PRIVATE gnomon_warnings)
target_compile_features(gnomon_reference PUBLIC cxx_std_20)
# Extra flags for the reference alone. scripts/run-sanitizers.sh builds it optimised and without
# sanitizers ("-fno-sanitize=all;-O2"): it is the yardstick, not the code under test, and brute
# force under ASan at -O1 made one asset-scene comparison take 4-10 minutes.
set(GNOMON_REFERENCE_COMPILE_OPTIONS "" CACHE STRING
    "Extra compile options for the brute-force reference (tests/reference) only")
target_compile_options(gnomon_reference PRIVATE ${GNOMON_REFERENCE_COMPILE_OPTIONS})

add_executable(reference_test brute_force_tracer_test.cpp area_visibility_test.cpp)
target_link_libraries(reference_test PRIVATE gnomon_reference GTest::gtest_main gnomon_warnings)
gtest_discover_tests(reference_test PROPERTIES LABELS reference)
