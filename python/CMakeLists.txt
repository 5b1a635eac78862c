# The blocksim Python package: build/python/blocksim/ holds __init__.py and the _blocksim
# extension, so PYTHONPATH=build/python imports it; `cmake --install` (component python) puts
# the package where the interpreter finds it (its site directory under the install prefix).
# What the package needs is checked before pybind11 is looked for (pybind11's own configure
# stops the build where the interpreter's headers are missing): the interpreter, its headers
# (Python.h) and numpy, then pybind11's CMake files.
set(PYTHON_EXECUTABLE ${BLOCKSIM_PYTHON})
set(missing "")
if(NOT EXISTS ${BLOCKSIM_PYTHON})
  set(missing "no interpreter ${BLOCKSIM_PYTHON}")
else()
  execute_process(
    COMMAND ${BLOCKSIM_PYTHON} -c "import os, sysconfig; h = os.path.join(sysconfig.get_paths()['include'], 'Python.h'); print('' if os.path.exists(h) else 'no Python.h for this interpreter')"
    OUTPUT_VARIABLE missing OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  execute_process(COMMAND ${BLOCKSIM_PYTHON} -c "import numpy" RESULT_VARIABLE numpy_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    set(missing "${BLOCKSIM_PYTHON} does not run")
  elseif(NOT numpy_rc EQUAL 0)
    list(APPEND missing "${BLOCKSIM_PYTHON} cannot import numpy")
  endif()
endif()
if(NOT missing)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    set(missing "no pybind11 (2.6 or newer) CMake package")
  endif()
endif()
string(REPLACE ";" ", " missing "${missing}")
set(found ON)
if(missing)
  set(found OFF)
endif()
blocksim_resolve_optional_part(BLOCKSIM_BUILD_PYTHON ${found} "the Python package for ${BLOCKSIM_PYTHON}"
                               "python3-dev python3-numpy pybind11-dev python3-pybind11" REASON "${missing}")
if(NOT BLOCKSIM_BUILD_PYTHON_ENABLED)
  return()
endif()

pybind11_add_module(_blocksim NO_EXTRAS  # no LTO: it would double the link time for nothing measurable
  src/module.cc src/framework_py.cc src/leaf_system_py.cc src/blocks_py.cc src/multibody_py.cc src/diagrams_py.cc
  src/analysis_py.cc src/tuning_py.cc)
target_link_libraries(_blocksim PRIVATE blocksim blocksim_study blocksim_warnings)
# File by file: each binding source is a heavy unit of its own (pybind11), and both cores work
# on them only while they are apart.
set_target_properties(_blocksim PROPERTIES UNITY_BUILD OFF)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/blocksim)
set_target_properties(_blocksim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir} CXX_VISIBILITY_PRESET hidden)
configure_file(blocksim/__init__.py ${package_dir}/__init__.py COPYONLY)
execute_process(COMMAND ${BLOCKSIM_PYTHON} -c "import sys; print(sys.version.split()[0])"
                OUTPUT_VARIABLE BLOCKSIM_PYTHON_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE)
configure_file(blocksim/_build_info.py.in ${package_dir}/_build_info.py @ONLY)

if(NOT DEFINED BLOCKSIM_PYTHON_INSTALL_DIR)
  # The interpreter's own site directory under the prefix (Debian: lib/python3.X/dist-packages
  # of /usr/local), relative so that `cmake --install --prefix P` puts it under P.
  execute_process(
    COMMAND ${PYTHON_EXECUTABLE} -c
      "import site; d = site.getsitepackages(); print(next((p for p in d if p.startswith('${CMAKE_INSTALL_PREFIX}/')), d[0]))"
    OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  if(site_dir MATCHES "^${CMAKE_INSTALL_PREFIX}/")
    file(RELATIVE_PATH site_dir ${CMAKE_INSTALL_PREFIX} ${site_dir})
  endif()
  set(BLOCKSIM_PYTHON_INSTALL_DIR ${site_dir} CACHE PATH "Where `cmake --install` puts the blocksim package")
endif()
install(TARGETS _blocksim LIBRARY DESTINATION ${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim COMPONENT python)
install(FILES ${package_dir}/__init__.py ${package_dir}/_build_info.py DESTINATION ${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim COMPONENT python)
