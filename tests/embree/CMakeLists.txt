# Gnomon against Embree 3, the independent reference (issue 4, "Measured exactness"): the
# reference's own hand-computed cases, then masks and eye visibility of real and generated
# scenes for every light type and several cameras. Entered only when Embree and the engine
# (asset loading, job system) are there.
include(${CMAKE_CURRENT_SOURCE_DIR}/embree_reference.cmake)

foreach(t embree_reference embree_agreement)
  add_executable(${t}_test ${t}_test.cpp)
  target_link_libraries(${t}_test PRIVATE gnomon_embree_reference gnomon_shadows_test_support
                                          GTest::gtest_main gnomon_warnings)
  gtest_discover_tests(${t}_test PROPERTIES TIMEOUT 300 LABELS embree)
endforeach()
target_sources(embree_agreement_test PRIVATE agreement_scenes.cpp)
