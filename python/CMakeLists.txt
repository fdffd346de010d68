# The Python module `warpbench` (docs/python.md): bindings only. Every call
# lands in validation/ or renderer/; src/ converts numpy <-> C++ and maps
# C++ exceptions to Python ones.
#
# The module is built for one interpreter, Python3_EXECUTABLE: by default
# Debian's /usr/bin/python3 (what CI and a fresh Debian machine run, and what
# python3-numpy / python3-pytest are installed for), not whatever python3 is
# first in PATH. -DPython3_EXECUTABLE=... builds it for another one; the
# ctests run the same interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for and tested with")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "the Python module needs python3-dev and pybind11-dev (scripts/setup installs them); "
                      "or configure with -DWARPBENCH_PYTHON=OFF")
endif()

# No link-time optimisation (pybind11's default in Release): the libraries
# it links are not LTO objects, and an LTO link costs a minute on 2 cores.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/warpbench)
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_warpbench ${binding_sources})
target_link_libraries(_warpbench PRIVATE warpbench_validation)
target_compile_options(_warpbench PRIVATE -Wall -Wextra)
set_target_properties(_warpbench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# `warpbench bench chi2` runs python/bench/numpy_cosine.py with this interpreter and module.
target_compile_definitions(warpbench PRIVATE WARPBENCH_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}"
  WARPBENCH_PYTHON_PATH="${CMAKE_CURRENT_BINARY_DIR}" WARPBENCH_PYTHON_BENCH_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/bench/numpy_cosine.py")

# The pure-Python part of the package beside the extension, so that
# PYTHONPATH=build/<preset>/python imports it from the build tree.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/warpbench/*.py)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()
