# glTF animation and skinning tests: included by tests/engine (the lead's CMakeLists); expects
# GoogleTest found. Test assets are written at test time (gltf_test_writer.h).
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
find_package(nlohmann_json REQUIRED)

foreach(_unit animation skin)
  add_executable(${_unit}_test ${CMAKE_CURRENT_LIST_DIR}/${_unit}_test.cpp)
  target_link_libraries(${_unit}_test PRIVATE gnomon::engine GTest::gtest_main
                                              nlohmann_json::nlohmann_json gnomon_warnings)
  gtest_discover_tests(${_unit}_test)
endforeach()
# skin_test counts heap allocations (count_allocations.h).
target_include_directories(skin_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
