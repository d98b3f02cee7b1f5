# apps/framework: the case runner every app shares (parameters from TOML and the command line,
# solver keys, outputs, progress, checkpoints). apps/cases: one case definition and one main per
# app. apps/scripts: the per-run figure scripts, installed with the data they read.
# apps/examples: programs that use the library and the coupling directly, without the runner.
file(GLOB FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/framework/*.cpp)
set(CASE_SOURCES
  cases/dam_break_case.cpp cases/dam_break_obstacle_case.cpp cases/dam_break_3d_case.cpp cases/still_water_case.cpp
  cases/water_entry_case.cpp)
add_library(sph_case STATIC ${FRAMEWORK_SOURCES} ${CASE_SOURCES})
target_include_directories(sph_case PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph_case PUBLIC sph coupling PkgConfig::TOMLPP CLI11::CLI11 PRIVATE sph_warnings)
target_compile_definitions(sph_case PUBLIC
  SPH_PYTHON="${SPH_PYTHON_EXECUTABLE}"
  SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(app dam_break dam_break_obstacle dam_break_3d still_water water_entry)
  add_executable(${app} cases/${app}.cpp)
  target_link_libraries(${app} PRIVATE sph_case sph_warnings)
endforeach()
add_executable(bench bench.cpp)
target_link_libraries(bench PRIVATE sph_case sph_warnings)
# The coupling API example (no case runner): your own btRigidBody in SPH water.
add_executable(floating_box examples/floating_box.cpp)
target_link_libraries(floating_box PRIVATE sph coupling CLI11::CLI11 sph_warnings)
# The same in 3D: a cube of your own btRigidBody, free in six degrees of freedom.
add_executable(floating_box_3d examples/floating_box_3d.cpp)
target_link_libraries(floating_box_3d PRIVATE sph coupling CLI11::CLI11 sph_warnings)
# The load on a submerged body held still (docs/water_entry.md, "What is not right yet").
add_executable(held_body examples/held_body.cpp)
target_link_libraries(held_body PRIVATE sph coupling CLI11::CLI11 sph_warnings)

install(TARGETS dam_break dam_break_obstacle dam_break_3d still_water water_entry bench floating_box floating_box_3d held_body
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Beside the programs: PREFIX/share/sph/scripts and PREFIX/share/sph/data (framework/resources.hpp).
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sph/scripts FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/experiments ${PROJECT_SOURCE_DIR}/data/cases
  DESTINATION ${CMAKE_INSTALL_DATADIR}/sph/data)
