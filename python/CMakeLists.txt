# The Python package `formation` (README.md, "Python"): the extension formation._formation
# (pybind11, a thin binding over the libraries) and the pure-Python front end, laid out in
# build/python/formation so that PYTHONPATH=build/python imports it.
#
# Debian's interpreter, whose numpy, pandas, dask and pytest scripts/setup.sh installs (a pyenv or
# venv python3 earlier on PATH would have none of them); -DPYTHON_EXECUTABLE=... overrides it.
if(NOT PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 2.10 REQUIRED CONFIG)

# NO_EXTRAS: no LTO (a serial link of minutes on two shared cores for no measurable gain: the
# time is in MuJoCo and the libraries, compiled without LTO).
pybind11_add_module(formation_python MODULE NO_EXTRAS formation_module.cc)
set_target_properties(formation_python PROPERTIES
  OUTPUT_NAME _formation
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/formation)
target_link_libraries(formation_python PRIVATE formation_cli)

# The pure-Python part, copied next to the extension at build time.
set(formation_python_sources
  formation/__init__.py
  formation/_sweep.py
)
set(formation_python_outputs)
foreach(source ${formation_python_sources})
  set(output ${CMAKE_CURRENT_BINARY_DIR}/${source})
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${output}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} VERBATIM)
  list(APPEND formation_python_outputs ${output})
endforeach()
add_custom_target(formation_python_sources ALL DEPENDS ${formation_python_outputs})
add_dependencies(formation_python formation_python_sources)
