# The Python module: subgrade/_subgrade (pybind11) beside the package's .py files, all in
# build/python/subgrade/ so that PYTHONPATH=build/python imports the build tree.
pybind11_add_module(_subgrade
  src/module.cpp
  src/burgers_bindings.cpp
  src/soft_contact_bindings.cpp
  src/plate_load_bindings.cpp
)
target_link_libraries(_subgrade PRIVATE subgrade_scenarios subgrade_rheology subgrade_core)
target_include_directories(_subgrade PRIVATE ${PROJECT_SOURCE_DIR}/src)
subgrade_warnings(_subgrade)

set(SUBGRADE_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "PYTHONPATH of the build tree's subgrade package")
set(subgrade_py_files subgrade/__init__.py subgrade/results.py)
set_target_properties(_subgrade PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/subgrade)
foreach(f ${subgrade_py_files})
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()

# Installed into the interpreter's platform site-packages below the prefix: sysconfig's platlib
# relative to its base, without Debian's "local/" (lib/python3.11/dist-packages on Debian,
# lib/python3.11/site-packages elsewhere), so that PYTHONPATH=PREFIX/<that path> imports an
# installed copy and the default prefix /usr/local needs no PYTHONPATH on Debian.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; p = sysconfig.get_path('platlib', vars={'base': '', 'platbase': ''}).lstrip('/'); print(p[len('local/'):] if p.startswith('local/') else p)"
  OUTPUT_VARIABLE subgrade_py_rel OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SUBGRADE_PYTHON_INSTALL_DIR "${subgrade_py_rel}" CACHE STRING
  "where cmake --install puts the Python package, relative to the prefix")
install(TARGETS _subgrade LIBRARY DESTINATION ${SUBGRADE_PYTHON_INSTALL_DIR}/subgrade COMPONENT python)
install(FILES ${subgrade_py_files} DESTINATION ${SUBGRADE_PYTHON_INSTALL_DIR}/subgrade COMPONENT python)
