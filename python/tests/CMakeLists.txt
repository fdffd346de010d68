# The pytest files, one ctest each (label python), run by the interpreter the
# module was built for, with the module from this build tree. Not for the
# sanitizer builds: the asan preset does not build the module (an
# instrumented extension cannot be imported by an uninstrumented python).
set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "WARPBENCH_CLI=$<TARGET_FILE:warpbench>"
               "WARPBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${test_files})
  get_filename_component(stem ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "python_" name ${stem})
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${file})
  # A file whose tests were all skipped (Mitsuba not installed) exits 77
  # (conftest.py) and is reported as skipped, not passed.
  set_tests_properties(${name} PROPERTIES LABELS python TIMEOUT 120 ENVIRONMENT "${python_env}"
                       SKIP_RETURN_CODE 77)
endforeach()
