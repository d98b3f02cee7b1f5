# coupling: two-way coupling of libsph with Bullet rigid bodies (double-precision Bullet).
file(GLOB_RECURSE COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coupling SHARED ${COUPLING_SOURCES})
add_library(sph::coupling ALIAS coupling)
set_target_properties(coupling PROPERTIES EXPORT_NAME coupling POSITION_INDEPENDENT_CODE ON)
target_include_directories(coupling PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(coupling PUBLIC sph PkgConfig::BULLET PRIVATE $<BUILD_INTERFACE:sph_warnings>)
install(TARGETS coupling EXPORT sphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/coupling DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
