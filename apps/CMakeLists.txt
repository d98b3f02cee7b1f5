# Case runner shared by the apps: parameters (TOML + command line), outputs, progress.
file(GLOB CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/case/*.cpp)
add_library(sph_case STATIC ${CASE_SOURCES})
target_include_directories(sph_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph_case PUBLIC sph PkgConfig::TOMLPP CLI11::CLI11 PRIVATE sph_warnings)
target_compile_definitions(sph_case PUBLIC
  SPH_PYTHON="${SPH_PYTHON}"
  SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(app dam_break dam_break_obstacle still_water bench)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE sph_case sph_warnings)
endforeach()
install(TARGETS dam_break dam_break_obstacle still_water bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
