# gnomon_embree_reference: Embree 3 answering CONTRACT.md's eye and hard-shadow queries with
# Gnomon's semantics, and the mask comparison. Used by tests/embree and by gnomon-bench (which
# may be built without the tests), so it is defined here once for whichever includes it first.
# Needs the `embree` target (find_package(embree 3)).
include_guard(GLOBAL)
add_library(gnomon_embree_reference STATIC
  ${CMAKE_CURRENT_LIST_DIR}/embree_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/embree_frame.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mask_agreement.cpp)
target_include_directories(gnomon_embree_reference PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(gnomon_embree_reference PUBLIC gnomon::shadows embree PRIVATE gnomon_warnings)
