# Case runner shared by the apps: parameters (TOML + command line), outputs, progress.
file(GLOB CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/case/*.cpp)
add_library(sph_case STATIC ${CASE_SOURCES})
target_include_directories(sph_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph_case PUBLIC sph coupling PkgConfig::TOMLPP CLI11::CLI11 PRIVATE sph_warnings)
target_compile_definitions(sph_case PUBLIC
  SPH_PYTHON="${SPH_PYTHON}"
  SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(app dam_break dam_break_obstacle still_water water_entry bench)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE sph_case sph_warnings)
endforeach()
# The coupling API example (no case runner): your own btRigidBody in SPH water.
add_executable(floating_box floating_box.cpp)
target_link_libraries(floating_box PRIVATE sph coupling sph_warnings)
# The load on a submerged body held still (docs/water_entry.md, "What is not right yet").
add_executable(held_body held_body.cpp)
target_link_libraries(held_body PRIVATE sph coupling sph_warnings)
install(TARGETS dam_break dam_break_obstacle still_water water_entry bench floating_box RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
