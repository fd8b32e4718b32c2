# Engine tests: each helper owns one fragment; include those that exist.
foreach(f jobs loaders image_io animation)
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${f}.cmake)
    include(${CMAKE_CURRENT_LIST_DIR}/${f}.cmake)
  endif()
endforeach()
