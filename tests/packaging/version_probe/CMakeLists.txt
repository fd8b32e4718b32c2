# Asks find_package(gnomon) for one version and component list and fails unless the answer
# is the expected one: checks the installed version file's compatibility rule.
cmake_minimum_required(VERSION 3.20)
project(gnomon_version_probe LANGUAGES NONE)

find_package(gnomon ${PROBE_VERSION} QUIET COMPONENTS ${PROBE_COMPONENTS})
if(gnomon_FOUND AND TARGET gnomon::shadows)
  set(found 1)
else()
  set(found 0)
endif()
if(NOT found EQUAL PROBE_EXPECT_FOUND)
  message(FATAL_ERROR "find_package(gnomon ${PROBE_VERSION} COMPONENTS ${PROBE_COMPONENTS}): found="
          "${found}, expected ${PROBE_EXPECT_FOUND} (installed: '${gnomon_VERSION}')")
endif()
