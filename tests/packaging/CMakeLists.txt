# Packaging: installs the module alone, then builds examples/consumer against the installed
# tree with find_package(gnomon) and with pkg-config (static and shared builds).
find_program(GNOMON_PKG_CONFIG pkg-config)
if(NOT GNOMON_PKG_CONFIG)
  message(WARNING "pkg-config not found: the packaging test is not added")
  return()
endif()
add_test(NAME packaging
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_packaging_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_COMMAND} ${CMAKE_GENERATOR}
                 ${CMAKE_CXX_COMPILER})
# Two module builds on 2 cores take about a minute.
set_tests_properties(packaging PROPERTIES LABELS packaging TIMEOUT 900)
