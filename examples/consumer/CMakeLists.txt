# An out-of-tree project using an installed Gnomon, as an engine would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<gnomon install prefix>
cmake_minimum_required(VERSION 3.20)
project(gnomon_consumer LANGUAGES CXX)

find_package(gnomon 0.1 REQUIRED)

add_executable(gnomon_consumer main.cpp)
# gnomon::shadows brings its include directory, glm::glm and the C++20 requirement.
target_link_libraries(gnomon_consumer PRIVATE gnomon::shadows)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(gnomon_consumer PRIVATE -Wall -Wextra -Werror)
endif()
