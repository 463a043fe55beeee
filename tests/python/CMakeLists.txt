# The Python package's tests (experiments/python/): each *_test.py is one CTest test run by
# Debian's interpreter with PYTHONPATH = build/python plus the shared Gymnasium copy. Without
# Gymnasium (no `import gymnasium`, no ../shared copy) a test exits 77 and CTest marks it
# skipped, with the reason in its output. The examples' test (examples/examples_test.py, ~12 s)
# also carries the opt-in label `long` (tests/long_tests.cmake): env_test, vector_test and
# policy_test cover the API the examples use.
if(NOT TARGET sd_python_core)
  return()
endif()
set(SD_GYMNASIUM_DIR ${SD_ROOT}/../shared/third_party/gymnasium-1.3.0 CACHE PATH
    "A Gymnasium source copy for the Python tests (used when `import gymnasium` fails)")
set(_pythonpath ${CMAKE_BINARY_DIR}/python)
if(EXISTS ${SD_GYMNASIUM_DIR}/gymnasium)
  string(APPEND _pythonpath ":${SD_GYMNASIUM_DIR}")
endif()
file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.py ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.py)
foreach(_t ${_py_tests})
  get_filename_component(_name ${_t} NAME_WE)
  add_test(NAME Python.${_name} COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${_pythonpath}
           SUMODRIVE_SOURCE_DIR=${SD_ROOT} OMP_NUM_THREADS=1 PYTHONPYCACHEPREFIX=${CMAKE_BINARY_DIR}/pycache
           ${Python3_EXECUTABLE} ${_t}
           WORKING_DIRECTORY ${SD_TEST_CWD})
  set(_labels python)
  if(_name STREQUAL "examples_test")
    list(APPEND _labels long)
  endif()
  set_tests_properties(Python.${_name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "${_labels}")
endforeach()
