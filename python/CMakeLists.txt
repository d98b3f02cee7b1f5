# The Python module `sph` (docs/python.md): the extension sph._core (pybind11) and the package
# around it. In the build tree the package is BUILD/python/sph, so `PYTHONPATH=BUILD/python`
# imports it; `cmake --install` puts it in PREFIX/lib/python3.X/site-packages/sph.
#
# The interpreter is the apps' (Debian's /usr/bin/python3, whose numpy the module returns arrays
# of) unless Python3_EXECUTABLE is given.
if(NOT Python3_EXECUTABLE AND SPH_PYTHON_EXECUTABLE)
  set(Python3_EXECUTABLE "${SPH_PYTHON_EXECUTABLE}")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  message(STATUS "SPH_PYTHON: Python 3 development files not found: the Python module is not built "
                 "(Debian: apt-get install python3-dev python3-pybind11, or -DSPH_PYTHON=OFF to silence this)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "SPH_PYTHON: pybind11 not found: the Python module is not built "
                 "(Debian: apt-get install python3-pybind11, or -DSPH_PYTHON=OFF to silence this)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE SPH_PYTHON_NUMPY_RC
                OUTPUT_QUIET ERROR_QUIET)
if(NOT SPH_PYTHON_NUMPY_RC EQUAL 0)
  message(STATUS "SPH_PYTHON: ${Python3_EXECUTABLE} has no numpy: the Python module is not built "
                 "(Debian: apt-get install python3-numpy)")
  return()
endif()
message(STATUS "SPH_PYTHON: building the Python module sph for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

# The case runner is linked into the extension (a shared object): its code must be relocatable.
set_target_properties(sph_case PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(SPH_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/sph)
# NO_EXTRAS: no link-time optimization (minutes of linking on two cores for nothing measurable:
# the steps run in libsph) and no stripping.
pybind11_add_module(sph_python MODULE NO_EXTRAS src/module.cpp src/run.cpp src/simulation.cpp)
target_link_libraries(sph_python PRIVATE sph_case sph coupling sph_warnings)
set_target_properties(sph_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${SPH_PYTHON_PACKAGE_DIR})
# pybind11's code does not pass -Wpedantic cleanly everywhere; keep our warnings, not its.
target_compile_options(sph_python PRIVATE -Wno-pedantic)

# The pure-Python part of the package, copied beside the extension at every build.
file(GLOB SPH_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sph/*.py)
set(SPH_PYTHON_COPIES)
foreach(src ${SPH_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${SPH_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${SPH_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${src} COMMENT "Python package: ${name}")
  list(APPEND SPH_PYTHON_COPIES ${SPH_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(sph_python_files ALL DEPENDS ${SPH_PYTHON_COPIES})
add_dependencies(sph_python sph_python_files)

# Installed: PREFIX/lib/python3.X/site-packages/sph, finding libsph and libcoupling in PREFIX/lib.
set(SPH_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the Python package sph, relative to the prefix")
file(RELATIVE_PATH SPH_PYTHON_TO_LIB /${SPH_PYTHON_INSTALL_DIR}/sph /${CMAKE_INSTALL_LIBDIR})
set_target_properties(sph_python PROPERTIES INSTALL_RPATH "$ORIGIN/${SPH_PYTHON_TO_LIB}")
install(TARGETS sph_python LIBRARY DESTINATION ${SPH_PYTHON_INSTALL_DIR}/sph)
install(FILES ${SPH_PYTHON_SOURCES} DESTINATION ${SPH_PYTHON_INSTALL_DIR}/sph)

# For tests/CMakeLists.txt: the interpreter the module was built for.
set(SPH_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
set(SPH_PYTHON_INTERPRETER ${Python3_EXECUTABLE} CACHE INTERNAL "")
