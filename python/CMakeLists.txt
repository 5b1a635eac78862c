# The blocksim Python package: build/python/blocksim/ holds __init__.py and the _blocksim
# extension, so PYTHONPATH=build/python imports it; `cmake --install` (component python) puts
# the package where the interpreter finds it (its site directory under the install prefix).
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(_blocksim NO_EXTRAS  # no LTO: it would double the link time for nothing measurable
  src/module.cc src/framework_py.cc src/leaf_system_py.cc src/blocks_py.cc src/multibody_py.cc src/diagrams_py.cc)
target_link_libraries(_blocksim PRIVATE blocksim blocksim_warnings)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/blocksim)
set_target_properties(_blocksim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir} CXX_VISIBILITY_PRESET hidden)
configure_file(blocksim/__init__.py ${package_dir}/__init__.py COPYONLY)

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
install(FILES ${package_dir}/__init__.py DESTINATION ${BLOCKSIM_PYTHON_INSTALL_DIR}/blocksim COMPONENT python)
