# ctest smoke run of gnomon-bench (label "bench"): a tiny --quick run must exit 0 and write
# bench.json with the report's keys, and so must a tiny --quick --sweep-defaults run (one scene,
# two settings per option, one round). Asserts nothing about speed.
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
# The courtyard's leaf cards are alpha-tested on every side: the scene must carry its masks,
# and Embree (alpha test in a filter function) must see the same holes as Gnomon. With the
# masks dropped on one side the leaf cards differ (5.3% of these pixels with Embree's filter
# left out); with them kept, the differences are ties and shadow-offset pixels.
string(JSON key GET "${json}" scenes 0 key)
if(key STREQUAL "courtyard")
  string(JSON alpha GET "${json}" scenes 0 alpha_tested_triangles)
  if(NOT alpha GREATER 0)
    message(FATAL_ERROR "bench.json: the courtyard has no alpha-tested triangles (masks dropped?)")
  endif()
  string(JSON differs GET "${json}" scenes 0 agreement embree differs_percent)
  if(differs GREATER 0.5)
    message(FATAL_ERROR "bench.json: Embree and Gnomon differ on ${differs}% of the courtyard's "
                        "pixels (alpha test not the same on both sides?)")
  endif()
endif()
message(STATUS "gnomon-bench smoke run: ok")

# --sweep-defaults: Gnomon alone; per scene 2 thread counts x 4 options, each with 2 settings.
set(SWEEP_DIR "${OUT_DIR}/sweep")
execute_process(
  COMMAND "${BENCH}" --quick --sweep-defaults --width 160 --height 100 --frames 2
          --out-dir "${SWEEP_DIR}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE stdout
  ERROR_VARIABLE stderr)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gnomon-bench --sweep-defaults exited with ${status}\n"
                      "stdout:\n${stdout}\nstderr:\n${stderr}")
endif()
foreach(section "## Defaults sweep: fastest setting" "## Defaults sweep: eyeTileSize"
    "## Defaults sweep: cubeFaceResolution" "## Defaults sweep: directionalResolution"
    "## Defaults sweep: spotResolution")
  string(FIND "${stdout}" "${section}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the sweep report on stdout has no '${section}' section:\n${stdout}")
  endif()
endforeach()
file(READ "${SWEEP_DIR}/bench.json" json)
foreach(path
    "settings;sweep_defaults" "machine;cpu" "sweep;sun;direction" "sweep;parameters;2;default"
    "sweep;parameters;3;default"
    "sweep;scenes;0;key" "sweep;scenes;0;results;0;fastest"
    "sweep;scenes;0;results;0;settings;1;median;frame_ms"
    "sweep;scenes;0;results;0;settings;1;median;build_ms"
    "sweep;scenes;0;results;0;settings;1;traced_shadow_rays"
    "sweep;scenes;0;results;0;settings;1;speedup_over_default")
  string(JSON value ERROR_VARIABLE error GET "${json}" ${path})
  if(error)
    message(FATAL_ERROR "bench.json: missing ${path}: ${error}")
  endif()
endforeach()
string(JSON groups LENGTH "${json}" sweep scenes 0 results)
if(NOT groups EQUAL 8)
  message(FATAL_ERROR "bench.json: the quick sweep should hold 2 thread counts x 4 options, "
                      "found ${groups} groups")
endif()
math(EXPR last "${groups} - 1")
foreach(g RANGE ${last})
  string(JSON name GET "${json}" sweep scenes 0 results ${g} parameter)
  string(JSON count LENGTH "${json}" sweep scenes 0 results ${g} settings)
  if(NOT count EQUAL 2)
    message(FATAL_ERROR "bench.json: quick sweep of ${name}: ${count} settings, expected 2")
  endif()
  # Each group: the module's default among the settings, exactly one fastest, which is the
  # group's "fastest" value, and the default's speed-up over itself exactly 1.
  string(JSON want GET "${json}" sweep scenes 0 results ${g} default)
  string(JSON fastestValue GET "${json}" sweep scenes 0 results ${g} fastest)
  set(defaults 0)
  set(fastest 0)
  foreach(i 0 1)
    string(JSON value GET "${json}" sweep scenes 0 results ${g} settings ${i} value)
    string(JSON isDefault GET "${json}" sweep scenes 0 results ${g} settings ${i} default)
    string(JSON isFastest GET "${json}" sweep scenes 0 results ${g} settings ${i} fastest)
    if(isDefault)
      math(EXPR defaults "${defaults} + 1")
      string(JSON speedup GET "${json}" sweep scenes 0 results ${g} settings ${i}
             speedup_over_default)
      if(NOT value EQUAL want OR NOT speedup MATCHES "^1(\\.0*)?$")
        message(FATAL_ERROR "bench.json: ${name}: default setting ${value} (module default "
                            "${want}) has speed-up ${speedup} over itself")
      endif()
    endif()
    if(isFastest)
      math(EXPR fastest "${fastest} + 1")
      if(NOT value EQUAL fastestValue)
        message(FATAL_ERROR "bench.json: ${name}: fastest ${fastestValue} but ${value} marked")
      endif()
    endif()
  endforeach()
  if(NOT defaults EQUAL 1 OR NOT fastest EQUAL 1)
    message(FATAL_ERROR "bench.json: ${name}: ${defaults} default and ${fastest} fastest "
                        "settings, expected one each")
  endif()
endforeach()
message(STATUS "gnomon-bench --sweep-defaults smoke run: ok")
