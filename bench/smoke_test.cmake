# ctest smoke run of gnomon-bench (label "bench"): a tiny --quick run must exit 0 and write
# bench.json with the report's keys. Asserts nothing about speed.
# Usage: cmake -DBENCH=<gnomon-bench> -DOUT_DIR=<dir> -P smoke_test.cmake
file(REMOVE_RECURSE "${OUT_DIR}")
execute_process(
  COMMAND "${BENCH}" --quick --width 160 --height 100 --rounds 1 --out-dir "${OUT_DIR}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE stdout
  ERROR_VARIABLE stderr)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gnomon-bench exited with ${status}\nstdout:\n${stdout}\nstderr:\n${stderr}")
endif()
if(NOT stdout MATCHES "## Targets")
  message(FATAL_ERROR "the Markdown report on stdout has no Targets section:\n${stdout}")
endif()
if(NOT EXISTS "${OUT_DIR}/bench.json")
  message(FATAL_ERROR "${OUT_DIR}/bench.json was not written")
endif()
foreach(svg thread_scaling.svg phase_breakdown_hard.svg)
  if(NOT EXISTS "${OUT_DIR}/${svg}")
    message(FATAL_ERROR "${OUT_DIR}/${svg} was not written")
  endif()
endforeach()

file(READ "${OUT_DIR}/bench.json" json)
# Each key path must exist; string(JSON) fails the script with the path otherwise.
foreach(path
    "machine;cpu" "machine;cores" "settings;width" "settings;threads" "command"
    "scenes;0;key" "scenes;0;triangles" "scenes;0;agreement;embree;differs_percent"
    "scenes;0;agreement;llvmpipe_mask;differs_percent"
    "scenes;0;agreement;reference;gnomon;differ_percent"
    "scenes;0;agreement;reference;gnomon;away_from_band_percent"
    "scenes;0;agreement;reference;llvmpipe_shadow_map;differ_percent"
    "scenes;0;results;0;threads"
    "scenes;0;results;0;gnomon;hard;median;frame_ms"
    "scenes;0;results;0;gnomon;eye;median;build_ms"
    "scenes;0;results;0;embree;hard;median;frame_ms"
    "scenes;0;results;0;llvmpipe;hard;median;shadow_ms"
    "scenes;0;results;0;ratios;gnomon_over_embree;hard;frame"
    "scenes;0;results;0;ratios;gnomon_over_llvmpipe;eye;frame"
    "targets;0;status" "targets;0;measured")
  string(JSON value ERROR_VARIABLE error GET "${json}" ${path})
  if(error)
    message(FATAL_ERROR "bench.json: missing ${path}: ${error}")
  endif()
endforeach()
string(JSON width GET "${json}" settings width)
if(NOT width EQUAL 160)
  message(FATAL_ERROR "bench.json: settings.width is ${width}, expected 160")
endif()
string(JSON threads LENGTH "${json}" scenes 0 results)
if(NOT threads EQUAL 2)
  message(FATAL_ERROR "bench.json: --quick should measure 2 thread counts, found ${threads}")
endif()
message(STATUS "gnomon-bench smoke run: ok")
