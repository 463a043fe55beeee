# The Python package `sumodrive` (Gymnasium API): the pybind11 module `_core`, the package's
# .py files and the env worker program of make_vec, all in build/python/sumodrive/ so that
# `PYTHONPATH=build/python /usr/bin/python3 -c "import sumodrive"` works after a normal build.
option(SUMODRIVE_PYTHON "Build the Python package (pybind11, Debian's /usr/bin/python3)" ON)
if(NOT SUMODRIVE_PYTHON)
  return()
endif()
# Debian's interpreter has Debian's numpy and torch; a pyenv python3 first on PATH does not.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the sumodrive package")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(WARNING "sumodrive: pybind11-dev or python3-dev missing, no Python package (scripts/bootstrap installs them)")
  return()
endif()

set(SD_PY_DIR ${CMAKE_BINARY_DIR}/python/sumodrive)
file(GLOB SD_PY_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
list(REMOVE_ITEM SD_PY_BINDINGS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/env_worker_main.cpp)
# The config reading of experiments/ that the module uses, compiled into it (the rest of
# sd_experiments, the program's commands, stays out).
set(SD_PY_EXPERIMENTS experiment_config route_set yaml_reader yaml_json camera_config_reader data_dir
    run_fingerprint expect_check scenario_config network_fixes)
list(TRANSFORM SD_PY_EXPERIMENTS PREPEND ${SD_ROOT}/experiments/)
list(TRANSFORM SD_PY_EXPERIMENTS APPEND .cpp)
pybind11_add_module(sd_python_core MODULE ${SD_PY_BINDINGS} ${SD_PY_EXPERIMENTS})
# A shared module can only hold position-independent code: the libraries it links (PIE by
# Debian's default, which a .so cannot take) are built as PIC while the package is on.
set_target_properties(sd_core sd_sumo_bridge sd_render sd_camera sd_perception sd_rl
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(sd_python_core PRIVATE sd_rl yaml-cpp nlohmann_json::nlohmann_json)
target_include_directories(sd_python_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/include_roots/experiments)
target_compile_definitions(sd_python_core PRIVATE SD_SOURCE_DIR="${SD_ROOT}" SD_VERSION="${PROJECT_VERSION}")
set_target_properties(sd_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${SD_PY_DIR})

# make_vec's workers: one DrivingEnv per process on the config's routes (rl/env_worker.hpp).
add_executable(sd_python_env_worker ${CMAKE_CURRENT_SOURCE_DIR}/bindings/env_worker_main.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/bindings/config_overrides.cpp)
target_link_libraries(sd_python_env_worker PRIVATE sd_experiments)
target_include_directories(sd_python_env_worker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(sd_python_env_worker PROPERTIES OUTPUT_NAME env_worker RUNTIME_OUTPUT_DIRECTORY ${SD_PY_DIR})
add_dependencies(sd_python_core sd_python_env_worker)

# The package's .py files, copied at build time (edit the sources, not the copies).
file(GLOB SD_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sumodrive/*.py)
set(SD_PY_COPIES)
foreach(_f ${SD_PY_FILES})
  get_filename_component(_n ${_f} NAME)
  add_custom_command(OUTPUT ${SD_PY_DIR}/${_n} COMMAND ${CMAKE_COMMAND} -E copy ${_f} ${SD_PY_DIR}/${_n} DEPENDS ${_f})
  list(APPEND SD_PY_COPIES ${SD_PY_DIR}/${_n})
endforeach()
add_custom_target(sd_python ALL DEPENDS ${SD_PY_COPIES} sd_python_core)

include(GNUInstallDirs)
set(SD_PY_INSTALL ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/sumodrive)
install(TARGETS sd_python_core LIBRARY DESTINATION ${SD_PY_INSTALL})
install(TARGETS sd_python_env_worker RUNTIME DESTINATION ${SD_PY_INSTALL})
install(FILES ${SD_PY_FILES} DESTINATION ${SD_PY_INSTALL})
