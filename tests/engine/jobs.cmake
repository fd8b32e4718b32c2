# job_system_test: included by tests/engine (the lead's CMakeLists); expects GoogleTest found.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(job_system_test ${CMAKE_CURRENT_LIST_DIR}/job_system_test.cpp)
target_link_libraries(job_system_test PRIVATE gnomon::engine GTest::gtest_main gnomon_warnings)
target_include_directories(job_system_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# The tests carry their own hang watchdog (120 s); ctest's timeout is only a backstop.
gtest_discover_tests(job_system_test PROPERTIES TIMEOUT 300)
