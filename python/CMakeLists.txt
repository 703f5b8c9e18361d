# The Python package rrl: the pybind11 module rrl._rrl (src/) and the pure-Python parts (rrl/).
# In the build tree the package is assembled in <build>/python/rrl, so that
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import rrl"
# works; `cmake --install` puts it into the dist-packages folder that Debian's python3 reads
# under the install prefix (RRL_PYTHON_INSTALL_DIR).

pybind11_add_module(rrl_python MODULE
  src/module.cc
  src/plants.cc
  src/tasks.cc
  src/learners.cc
  src/hinf.cc
  src/search.cc
)
set_target_properties(rrl_python PROPERTIES
  OUTPUT_NAME _rrl
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/rrl)
target_link_libraries(rrl_python PRIVATE rrl::rrl)
target_compile_options(rrl_python PRIVATE -Wall -Wextra)
# The static libraries go into a shared module.
set_target_properties(rrl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pure-Python files beside the module (copied again whenever one changes).
file(GLOB rrl_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rrl/*.py)
foreach(source ${rrl_python_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${PROJECT_BINARY_DIR}/python/rrl/${name} COPYONLY)
endforeach()

if(RRL_INSTALL)
  set(RRL_PYTHON_INSTALL_DIR
      "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE STRING "Where `cmake --install` puts the Python package rrl, under the prefix")
  install(TARGETS rrl_python LIBRARY DESTINATION ${RRL_PYTHON_INSTALL_DIR}/rrl)
  install(FILES ${rrl_python_sources} DESTINATION ${RRL_PYTHON_INSTALL_DIR}/rrl)
endif()

# The pytest suite (python/tests/), with the programs of this build.
if(RRL_BUILD_TESTS AND RRL_BUILD_EXPERIMENTS)
  add_test(NAME Python.Pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RRL_BIN=${PROJECT_BINARY_DIR}/bin"
    TIMEOUT 600)
endif()
