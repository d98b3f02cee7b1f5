cmake_minimum_required(VERSION 3.20)
project(sph VERSION 0.1.0 LANGUAGES C CXX)

# Options -------------------------------------------------------------------------------------
option(SPH_USE_FLOAT "Store and compute particle data in single precision (float)" OFF)
option(SPH_BUILD_APPS "Build the applications in apps/" ON)
option(SPH_BUILD_TESTS "Build the Catch2 tests in tests/" ON)
# For the host CPU by default: the programs are built where they run, and the pair loops are
# vectorised with the host's instruction set (FMA, AVX) only when the compiler may assume it. OFF
# for binaries that must run on other machines (packages, a cluster's login node building for its
# compute nodes).
option(SPH_NATIVE "Compile for the host CPU (-march=native)" ON)
option(SPH_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (for tests, not for runs)" OFF)
# The Python module `sph` (python/, docs/python.md): built when Python 3's development files and
# pybind11 are found (Debian: python3-dev python3-pybind11); without them the configure says so
# and goes on without it.
option(SPH_PYTHON "Build the Python module sph (needs Python 3 development files, pybind11 and the apps)" ON)
# Runs over several processes (domain decomposition, docs/parallel.md): needs an MPI library
# (Debian: libopenmpi-dev openmpi-bin). Off, the library and every program build and run without
# MPI, on one process.
option(SPH_MPI "Build with MPI: a run may span several processes and machines (mpirun, srun)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Dependencies (Debian 12 packages, see docs/design.md) ---------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
if(SPH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_program(SPH_MPIEXEC NAMES mpirun mpiexec HINTS ${MPI_HOME} REQUIRED)
endif()

# Shared compile settings for every target of this project (not exported).
add_library(sph_warnings INTERFACE)
target_compile_options(sph_warnings INTERFACE -Wall -Wextra -Wpedantic)
# std::sqrt without the errno branch (nothing here reads errno): an inline square root, and the
# pair loops' kernel factors vectorise. The same results: only errno is given up.
target_compile_options(sph_warnings INTERFACE -fno-math-errno)
if(SPH_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native SPH_HAVE_MARCH_NATIVE)
  if(SPH_HAVE_MARCH_NATIVE)
    target_compile_options(sph_warnings INTERFACE -march=native)
  else()
    message(STATUS "SPH_NATIVE: the compiler does not take -march=native; building for its default target")
  endif()
endif()
if(SPH_SANITIZE)
  # Every target links sph_warnings, so the flags reach libraries, apps and tests alike; any
  # report is an error (-fno-sanitize-recover), so a test that triggers one fails.
  set(SPH_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(sph_warnings INTERFACE ${SPH_SANITIZE_FLAGS})
  target_link_options(sph_warnings INTERFACE ${SPH_SANITIZE_FLAGS})
endif()

include(GNUInstallDirs)
# Installed programs find the shared libraries without LD_LIBRARY_PATH, wherever the prefix is
# (`cmake --install build --prefix P` after configuring with another): relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
add_subdirectory(libsph)
add_subdirectory(coupling)
if(SPH_BUILD_APPS)
  pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
  find_package(CLI11 CONFIG REQUIRED)
  # The plot scripts need Debian's matplotlib/h5py, served by /usr/bin/python3 (docs/design.md).
  find_program(SPH_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT SPH_PYTHON_EXECUTABLE)
    find_program(SPH_PYTHON_EXECUTABLE NAMES python3)
  endif()
  add_subdirectory(apps)
endif()
if(SPH_PYTHON)
  if(NOT SPH_BUILD_APPS)
    message(STATUS "SPH_PYTHON: not building the Python module: it runs the apps' cases (SPH_BUILD_APPS is OFF)")
  else()
    add_subdirectory(python)
  endif()
else()
  message(STATUS "SPH_PYTHON is OFF: the Python module is not built")
endif()
if(SPH_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()

# Install and export: find_package(sph) gives sph::sph and sph::coupling --------------------------
include(CMakePackageConfigHelpers)
install(EXPORT sphTargets NAMESPACE sph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sph)
configure_package_config_file(cmake/sphConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sphConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sphConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sphConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sphConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sph)
