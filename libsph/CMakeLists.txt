# libsph: weakly compressible SPH, dimension-generic. Knows nothing of coupling or TOML.
file(GLOB_RECURSE SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The MPI layer (src/mpi/) only with SPH_MPI; the rest of the library talks to it through
# sph/collective.hpp.
list(FILTER SPH_SOURCES EXCLUDE REGEX "/src/mpi/")
if(SPH_MPI)
  file(GLOB SPH_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/mpi/*.cpp)
  list(APPEND SPH_SOURCES ${SPH_MPI_SOURCES})
endif()
add_library(sph SHARED ${SPH_SOURCES})
add_library(sph::sph ALIAS sph)
target_compile_features(sph PUBLIC cxx_std_20)
target_include_directories(sph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE hdf5::hdf5 $<BUILD_INTERFACE:sph_warnings>)
if(SPH_USE_FLOAT)
  target_compile_definitions(sph PUBLIC SPH_USE_FLOAT)
endif()
if(SPH_MPI)
  target_link_libraries(sph PUBLIC MPI::MPI_CXX)
  target_compile_definitions(sph PUBLIC SPH_HAVE_MPI)
endif()
if(SPH_NATIVE AND SPH_HAVE_MARCH_NATIVE)
  # Code that includes the headers must be compiled for the same instruction set as the library:
  # Eigen's fixed-size types (a 2x2 matrix, say) are aligned to 32 bytes with AVX and to 16
  # without, so a program built without it would lay out ParticleSet and Settings differently
  # (a consumer built so crashed). The installed package carries the flag to its users.
  target_compile_options(sph PUBLIC -march=native)
endif()
set_target_properties(sph PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS sph EXPORT sphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/sph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
