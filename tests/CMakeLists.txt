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

# Runs over several ranks (SPH_MPI): each case on 2 ranks (and 3, an uneven cut) against one
# process, particle by particle (tests/mpi/distributed_run.cpp; the tolerances and why:
# docs/parallel.md, *What a distributed run gives*). As root, as CI runs, mpirun needs
# --allow-run-as-root; --oversubscribe lets 3 ranks share 2 cores.
if(SPH_MPI)
  add_executable(distributed_run mpi/distributed_run.cpp)
  target_link_libraries(distributed_run PRIVATE sph sph_case coupling sph_warnings)
  set(SPH_MPIRUN ${SPH_MPIEXEC} --allow-run-as-root --oversubscribe --mca btl self,vader)
  # The library: every fluid particle of R ranks against one process after N steps, within a
  # position bound (distributed_run CASE STEPS BOUND key=value...).
  function(sph_mpi_test name ranks)
    add_test(NAME "mpi: ${name}" COMMAND ${SPH_MPIRUN} -np ${ranks} $<TARGET_FILE:distributed_run> ${ARGN})
    set_tests_properties("mpi: ${name}" PROPERTIES LABELS mpi PROCESSORS 2 ENVIRONMENT OMP_NUM_THREADS=1
                         PASS_REGULAR_EXPRESSION "\nok\n" TIMEOUT 900)
  endfunction()
  # Before the impact (t = 0.5 s at 2000 steps) the runs part at round-off alone: 1e-8 m is
  # 2.5e-7 dx, and a neighbour missing from a halo moves a particle by more within a few steps.
  foreach(treatment generalized_wall dynamic coupled_dynamic repulsive_lj ghost_mirror)
    foreach(scheme predictor_corrector velocity_verlet)
      sph_mpi_test("dam_break ${treatment} ${scheme} 2 ranks" 2 dam_break 2000 1e-8 dx=0.04
                   boundary=${treatment} time_scheme=${scheme})
    endforeach()
  endforeach()
  sph_mpi_test("dam_break 3 ranks" 3 dam_break 2000 1e-8 dx=0.04)
  sph_mpi_test("dam_break velocity_verlet_ab2 sps turbulence 2 ranks" 2 dam_break 1500 1e-8 dx=0.04
               time_scheme=velocity_verlet_ab2 turbulence=sps)
  # The cylinder straddles the ranks' plane (the tank's middle) as it enters the water.
  sph_mpi_test("water_entry body across the ranks 2 ranks" 2 water_entry 800 1e-8 dx=0.02 body.diameter=0.11)
  # ghost_mirror's slots on the body and walls, kept per rank (a halo one support too thin parts
  # the runs by 2e-2 kg/m^3 within 30 steps).
  sph_mpi_test("water_entry ghost_mirror body across the ranks 2 ranks" 2 water_entry 800 1e-8 dx=0.02
               body.diameter=0.11 boundary=ghost_mirror)
  # The surface contact's reaction on the body's member nearest to each fluid particle, taken by
  # the member's own rank (boundary/detail/surface_contact.cpp), with the body across the plane.
  sph_mpi_test("water_entry generalized_wall surface contact body across the ranks 2 ranks" 2 water_entry 800 1e-8
               dx=0.02 body.diameter=0.11 boundary=generalized_wall wall_contact=surface)
  sph_mpi_test("dam_break_3d 2 ranks" 2 dam_break_3d 300 1e-8 dx=0.1)
  # A rank that hangs or dies while the others wait: the job ends within SPH_RANK_TIMEOUT with
  # the message (hangs), or through mpirun with a failure (dies), never a silent hang (TIMEOUT).
  add_test(NAME "mpi: a hung rank ends the job" COMMAND ${SPH_MPIRUN} -np 2 $<TARGET_FILE:distributed_run> hangs)
  set_tests_properties("mpi: a hung rank ends the job" PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 60
                       ENVIRONMENT SPH_RANK_TIMEOUT=5 PASS_REGULAR_EXPRESSION "one of them is hung or has died")
  add_test(NAME "mpi: a dead rank ends the job" COMMAND ${SPH_MPIRUN} -np 2 $<TARGET_FILE:distributed_run> dies)
  set_tests_properties("mpi: a dead rank ends the job" PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 60
                       ENVIRONMENT SPH_RANK_TIMEOUT=20 WILL_FAIL TRUE)
  # The apps: probes, series and checkpoints of 2 ranks against 1; restarts from 2 ranks on 1
  # and from 1 on 2; SIGKILL and --restart on 2 ranks; a bad input's exit and message
  # (mpi/app_runs.sh; the bounds and why in mpi/compare_runs.py).
  function(sph_mpi_app_test name app scenario)
    string(MAKE_C_IDENTIFIER "${name}" work)  # a folder of its own, so that tests may run at once
    add_test(NAME "mpi: ${name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/app_runs.sh ${SPH_MPIEXEC}
             $<TARGET_FILE:${app}> ${CMAKE_CURRENT_BINARY_DIR}/mpi_runs/${work} ${scenario} ${ARGN})
    set_tests_properties("mpi: ${name}" PROPERTIES LABELS mpi PROCESSORS 2 PASS_REGULAR_EXPRESSION "\nok\n"
                         TIMEOUT 900)
  endfunction()
  set(SPH_MPI_DAM_BREAK --set dx=0.04 --set end_time=1.0 --set output.checkpoint_interval=0.2)
  sph_mpi_app_test("dam_break app 2 ranks against 1" dam_break ranks ${SPH_MPI_DAM_BREAK})
  sph_mpi_app_test("dam_break app restarts 2 to 1 and 1 to 2 ranks" dam_break restart ${SPH_MPI_DAM_BREAK})
  sph_mpi_app_test("dam_break app killed and resumed on 2 ranks" dam_break kill ${SPH_MPI_DAM_BREAK})
  sph_mpi_app_test("dam_break app bad input on 2 ranks" dam_break bad --set dx=-1)
  # ghost_mirror's slots are each rank's own (BoundaryTreatment::slots_per_rank): the checkpoint
  # is compared without them.
  sph_mpi_app_test("dam_break ghost_mirror app 2 ranks against 1" dam_break ranks ${SPH_MPI_DAM_BREAK}
                   --set boundary=ghost_mirror)
  set_tests_properties("mpi: dam_break ghost_mirror app 2 ranks against 1" PROPERTIES ENVIRONMENT COMPARE_ARGS=--skip-kind=2)
  sph_mpi_app_test("water_entry app 2 ranks against 1" water_entry ranks --set dx=0.02 --set body.diameter=0.11
                   --set end_time=0.1)
  sph_mpi_app_test("bench 2 ranks against 1" bench bench --steps 100)
  sph_mpi_app_test("bench 3d body 2 ranks against 1" bench bench --case floating_box_3d --dx 0.04 --steps 30)
  # A program of one's own: the floating box example, its body across the ranks' plane.
  sph_mpi_app_test("floating_box example 2 ranks against 1" floating_box example --dx 0.02 --end 0.3)
  # The Python module: sph.run over the ranks mpirun starts.
  if(TARGET sph_python)
    add_test(NAME "mpi: python sph.run 2 ranks against 1" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/app_runs.sh
             ${SPH_MPIEXEC} ${SPH_PYTHON_INTERPRETER} ${CMAKE_CURRENT_BINARY_DIR}/mpi_runs/python python
             ${CMAKE_CURRENT_SOURCE_DIR}/mpi/python_run.py)
    set_tests_properties("mpi: python sph.run 2 ranks against 1" PROPERTIES LABELS mpi PROCESSORS 2
                         PASS_REGULAR_EXPRESSION "\nok\n" TIMEOUT 900
                         ENVIRONMENT "PYTHONPATH=${SPH_PYTHON_MODULE_DIR};PYTHONDONTWRITEBYTECODE=1")
    # sph.Simulation2D, a script of one's own: its body across the ranks' plane, a checkpoint
    # written on the ranks and read back, probes and body states the same on every rank.
    add_test(NAME "mpi: python Simulation2D 2 ranks against 1" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/app_runs.sh
             ${SPH_MPIEXEC} ${SPH_PYTHON_INTERPRETER} ${CMAKE_CURRENT_BINARY_DIR}/mpi_runs/python_simulation python
             ${CMAKE_CURRENT_SOURCE_DIR}/mpi/python_simulation.py)
    set_tests_properties("mpi: python Simulation2D 2 ranks against 1" PROPERTIES LABELS mpi PROCESSORS 2
                         PASS_REGULAR_EXPRESSION "\nok\n" TIMEOUT 900
                         ENVIRONMENT "PYTHONPATH=${SPH_PYTHON_MODULE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()
