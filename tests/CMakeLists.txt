find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per room: every tests/<room>/*.cpp goes into test_<room>.
foreach(room parser analysis output solver model fe contact cli)
  # No test may hang CI. The solver room runs the DoTSID load cases: the sled's 30 ms
  # (DotsidSled.PlausibleWhateverTheCalibration) takes 7 to 11 minutes on the 2-core machine.
  set(room_timeout 600)
  if(room STREQUAL "solver")
    set(room_timeout 1500)
  endif()
  file(GLOB room_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  if(room_sources)
    add_executable(test_${room} ${room_sources})
    target_link_libraries(test_${room} PRIVATE occ GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${room} PRIVATE OCC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
      OCC_BINARY="$<TARGET_FILE:occusim>" OCC_MESH_GENERATOR="$<TARGET_FILE:dotsid_mesh>")
    add_dependencies(test_${room} occusim dotsid_mesh)
    target_include_directories(test_${room} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    gtest_discover_tests(test_${room} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "OCC_VERIFICATION_LOG=${CMAKE_BINARY_DIR}/verification.tsv"
                 FIXTURES_REQUIRED verification_log
                 TIMEOUT ${room_timeout})
  endif()
endforeach()

# Scripted tests (python with Debian's numpy/h5py, shell): tests/scripts/*.py and *.sh.
set(OCC_PYTHON /usr/bin/python3)
file(GLOB script_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_*.py ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_*.sh)
foreach(script ${script_tests})
  get_filename_component(name ${script} NAME_WE)
  if(script MATCHES "\\.py$")
    add_test(NAME script.${name} COMMAND ${OCC_PYTHON} ${script})
  else()
    add_test(NAME script.${name} COMMAND bash ${script})
  endif()
  set_tests_properties(script.${name} PROPERTIES
    ENVIRONMENT "OCC_BINARY=$<TARGET_FILE:occusim>;OCC_SOURCE_DIR=${CMAKE_SOURCE_DIR};OCC_BUILD_DIR=${CMAKE_BINARY_DIR};OCC_VERIFICATION_LOG=${CMAKE_BINARY_DIR}/verification.tsv"
    FIXTURES_REQUIRED verification_log
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    TIMEOUT 900)
endforeach()

# docs/verification.md is written from what the verification tests measured: the log is
# emptied before the suite runs (fixture) and turned into markdown after it.
add_test(NAME verification.clear_log COMMAND ${CMAKE_COMMAND} -E rm -f ${CMAKE_BINARY_DIR}/verification.tsv)
set_tests_properties(verification.clear_log PROPERTIES FIXTURES_SETUP verification_log)
add_test(NAME verification.report
  COMMAND ${OCC_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/verification-report.py
          ${CMAKE_BINARY_DIR}/verification.tsv ${CMAKE_BINARY_DIR}/verification.md)
set_tests_properties(verification.report PROPERTIES FIXTURES_CLEANUP verification_log)

# Golden-deck regression (docs/golden.md): one test golden.<case> per row of
# tests/golden/manifest.tsv, read at configure time (editing the manifest reconfigures).
set(OCC_GOLDEN_MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/golden/manifest.tsv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OCC_GOLDEN_MANIFEST})
file(STRINGS ${OCC_GOLDEN_MANIFEST} golden_rows)
foreach(row IN LISTS golden_rows)
  string(REGEX REPLACE "#.*" "" row "${row}")
  string(STRIP "${row}" row)
  if(row STREQUAL "")
    continue()
  endif()
  string(REGEX MATCH "^[^ \t]+" golden_case "${row}")
  add_test(NAME golden.${golden_case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_case.sh ${golden_case})
  set_tests_properties(golden.${golden_case} PROPERTIES
    ENVIRONMENT "OCC_BINARY=$<TARGET_FILE:occusim>;OCC_GOLDEN_OUT=${CMAKE_BINARY_DIR}/golden;OCC_GOLDEN_MANIFEST=${OCC_GOLDEN_MANIFEST}"
    LABELS golden
    TIMEOUT 600)
endforeach()
