include(Catch)
# Fast unit tests: one executable, every TEST_CASE a ctest entry.
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests main.cpp ${UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE sph sph_case coupling hdf5::hdf5 Catch2::Catch2 sph_warnings)
target_compile_definitions(unit_tests PRIVATE SPH_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                           SPH_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs"
                           SPH_DAM_BREAK_APP="$<TARGET_FILE:dam_break>" SPH_WATER_ENTRY_APP="$<TARGET_FILE:water_entry>"
                           SPH_DAM_BREAK_3D_APP="$<TARGET_FILE:dam_break_3d>")
# The kill-and-resume and bad-input tests run the apps as separate processes.
add_dependencies(unit_tests dam_break water_entry dam_break_3d)
# One OpenMP thread per test: ctest -j2 runs two at once on two cores (tests that compare thread
# counts set them themselves).
catch_discover_tests(unit_tests TEST_PREFIX "unit: " PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)

# Validation tests: physics against data at coarse resolution (minutes, not hours).
file(GLOB VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
if(VALIDATION_SOURCES)
  add_executable(validation_tests main.cpp ${VALIDATION_SOURCES})
  target_link_libraries(validation_tests PRIVATE sph sph_case coupling Catch2::Catch2 sph_warnings)
  target_compile_definitions(validation_tests PRIVATE SPH_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  catch_discover_tests(validation_tests TEST_PREFIX "validation: " PROPERTIES LABELS validation ENVIRONMENT OMP_NUM_THREADS=1)
endif()

# A tiny consumer project built against the installed package (find_package(sph)).
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
          -DMAIN_BINARY_DIR=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(package_consumer PROPERTIES LABELS unit)

# The benchmark app runs any case and ends with its figure (a smoke test: nothing is timed).
add_test(NAME bench_water_entry
  COMMAND $<TARGET_FILE:bench> --case water_entry --steps 3 --threads 1 --set dx=0.02 --set body.diameter=0.11)
set_tests_properties(bench_water_entry PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "fluid_sums +[0-9.]+.*particle_steps_per_second=[0-9]+")

# docs/cases.md is generated from the apps' --help (scripts/cases_doc.sh); it must match them.
add_test(NAME cases_doc
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/cases_doc.sh ${PROJECT_BINARY_DIR} --check ${PROJECT_SOURCE_DIR}/docs/cases.md)
set_tests_properties(cases_doc PROPERTIES LABELS docs)

# The Python module's tests (tests/python, pytest), one ctest entry per file, label python: the
# module from the build tree, and the apps they compare with. Registered when the module is built
# and its interpreter has pytest (Debian: python3-pytest).
if(TARGET sph_python)
  execute_process(COMMAND ${SPH_PYTHON_INTERPRETER} -c "import pytest" RESULT_VARIABLE SPH_PYTEST_RC
                  OUTPUT_QUIET ERROR_QUIET)
  if(SPH_PYTEST_RC EQUAL 0)
    file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test ${PYTHON_TESTS})
      get_filename_component(name ${test} NAME_WE)
      add_test(NAME "python: ${name}"
        COMMAND ${SPH_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${test}
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties("python: ${name}" PROPERTIES LABELS python ENVIRONMENT
        "PYTHONPATH=${SPH_PYTHON_MODULE_DIR};PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1;SPH_WATER_ENTRY_APP=$<TARGET_FILE:water_entry>;SPH_FLOATING_BOX_APP=$<TARGET_FILE:floating_box>")
    endforeach()
  else()
    message(STATUS "SPH_PYTHON: ${SPH_PYTHON_INTERPRETER} has no pytest: the Python tests are not registered "
                   "(Debian: apt-get install python3-pytest)")
  endif()
endif()
