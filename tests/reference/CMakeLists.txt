# The brute-force double-precision reference the shadows tests compare against. It uses only
# the module's public header types (no module code), so it stays independent of what it checks.
add_library(gnomon_reference STATIC brute_force_tracer.cpp)
target_include_directories(gnomon_reference
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shadows/include)
target_link_libraries(gnomon_reference PUBLIC glm::glm Threads::Threads PRIVATE gnomon_warnings)
target_compile_features(gnomon_reference PUBLIC cxx_std_20)

add_executable(reference_test brute_force_tracer_test.cpp area_visibility_test.cpp)
target_link_libraries(reference_test PRIVATE gnomon_reference GTest::gtest_main gnomon_warnings)
gtest_discover_tests(reference_test PROPERTIES LABELS reference)
