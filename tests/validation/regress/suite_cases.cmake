# Registers every case of the shipped suite (scenes/suite.json) as a CTest
# test labelled `regress`, so that `ctest -L regress -j` and CDash run the
# regression suite case by case. The suite is re-read whenever it changes.
set(WARPBENCH_SUITE ${PROJECT_SOURCE_DIR}/scenes/suite.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${WARPBENCH_SUITE})
file(READ ${WARPBENCH_SUITE} suite_text)
string(JSON case_count LENGTH "${suite_text}" cases)
if(case_count GREATER 0)
  math(EXPR last "${case_count} - 1")
  foreach(i RANGE ${last})
    string(JSON name GET "${suite_text}" cases ${i} name)
    add_test(NAME regress.${name}
      COMMAND warpbench regress --quiet --suite ${WARPBENCH_SUITE} --only "^${name}$"
              --json ${CMAKE_BINARY_DIR}/regress/${name}.json)
    set_tests_properties(regress.${name} PROPERTIES LABELS regress)
  endforeach()
endif()
