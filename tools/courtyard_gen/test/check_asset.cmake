# Regenerates the courtyard into OUT and requires it to equal the committed REF byte for byte:
# the asset in the tree must be what the generator in the tree makes.
#   cmake -DGEN=courtyard-gen -DOUT=fresh.glb -DREF=assets/courtyard.glb -P check_asset.cmake
execute_process(COMMAND "${GEN}" "${OUT}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "courtyard-gen failed (${rc}): ${err}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${OUT}" "${REF}" RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "${REF} is not what courtyard-gen makes now; regenerate it: "
                      "courtyard-gen ${REF} (see assets/README.md)")
endif()
