# Tests are GoogleTest executables registered per test case with ctest labels:
#   unit        exact results of single functions (milliseconds each)
#   invariants  physics against closed-form results (seconds each)
#   validation  statistical comparisons with theory or literature (minutes; not in the default run)
include(GoogleTest)

# bagnold_add_test(NAME LABEL label SOURCES file... LIBS target...)
function(bagnold_add_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  # ctest runs tests side by side (-j): OpenMP threads spinning at barriers while another test holds
  # the core lose most of their speed, so the tests' threads sleep at barriers instead.
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} ENVIRONMENT OMP_WAIT_POLICY=passive DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(invariants)
if(NOT BAGNOLD_SANITIZE)  # .ci/sanitize runs unit, invariants and fuzz only
  add_subdirectory(validation)
endif()
add_subdirectory(fuzz)
if(NOT BAGNOLD_SANITIZE)  # the deal.II parts are not built with the sanitizers
  add_subdirectory(continuum)
endif()

# Command-line behaviour on bad input and unstable runs (a script driving the executable).
add_test(NAME cli.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bad_input.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.bad_input PROPERTIES LABELS unit)
# --help of every subcommand, `bagnold params` of every one that reads a parameter file, exit codes.
add_test(NAME cli.help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_help.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.help PROPERTIES LABELS unit)
add_test(NAME cli.sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_sweep.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.sweep PROPERTIES LABELS unit)

# Checkpoint, kill -9 and --resume of a shear-cell run: bitwise the uninterrupted results.
add_test(NAME cli.checkpoint_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_checkpoint_resume.sh
         $<TARGET_FILE:bagnold>)
set_tests_properties(cli.checkpoint_resume PROPERTIES LABELS invariants)

# A sweep killed with kill -9 and rerun: finished points skipped, the interrupted one resumed, the
# same sweep.h5.
add_test(NAME cli.sweep_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_sweep_resume.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.sweep_resume PROPERTIES LABELS invariants)

# A sweep manager killed alone leaves no point process running.
add_test(NAME cli.sweep_signals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_sweep_signals.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.sweep_signals PROPERTIES LABELS unit)

# Damaged checkpoint.h5, sweep.h5 and closure.json inputs: exit 2 or 4 naming the file, no crash.
add_test(NAME cli.malformed_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_malformed_inputs.sh
         $<TARGET_FILE:bagnold>)
set_tests_properties(cli.malformed_inputs PROPERTIES LABELS invariants)

# Unwritable output folders are refused before the run; a disk filling up mid-run gives exit 4 and
# keeps the last checkpoint valid.
add_test(NAME cli.output_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_output_faults.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.output_faults PROPERTIES LABELS invariants)

# Particle snapshots: the XDMF sidecar parses and points at datasets of the declared shapes.
add_test(NAME cli.particle_snapshots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_particle_snapshots.sh
         $<TARGET_FILE:bagnold>)
set_tests_properties(cli.particle_snapshots PROPERTIES LABELS invariants)
# Coarse-grained fields: fields.xmf points at /fields datasets of the declared shapes, and their
# node averages are the bulk stresses.
add_test(NAME cli.coarse_grained_fields COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_coarse_grained_fields.sh
         $<TARGET_FILE:bagnold>)
set_tests_properties(cli.coarse_grained_fields PROPERTIES LABELS invariants)

# `bagnold homogenize` of a run's snapshots gives its on-the-fly results (spheres, cylinders).
add_test(NAME cli.homogenize COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_homogenize.sh $<TARGET_FILE:bagnold>)
set_tests_properties(cli.homogenize PROPERTIES LABELS invariants)

# `bagnold fit` end to end on synthetic sweep tables written by the test (HDF5 and CSV).
bagnold_add_test(cli_fit_command LABEL unit SOURCES cli/test_fit_command.cpp LIBS bagnold_fit_app bagnold_app_io)
target_compile_definitions(cli_fit_command PRIVATE BAGNOLD_EXE="$<TARGET_FILE:bagnold>")
add_dependencies(cli_fit_command bagnold)

if(NOT BAGNOLD_SANITIZE)
  add_test(NAME cli.chute COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_chute_command.sh $<TARGET_FILE:bagnold>
           ${CMAKE_SOURCE_DIR}/studies/continuum/chute.prm)
  set_tests_properties(cli.chute PROPERTIES LABELS invariants)
  add_test(NAME cli.chute_progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_chute_progress.sh
           $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/studies/continuum/chute.prm
           ${CMAKE_SOURCE_DIR}/studies/continuum_hopper/hopper.prm)
  set_tests_properties(cli.chute_progress PROPERTIES LABELS invariants)
  add_test(NAME cli.hopper COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_hopper_command.sh $<TARGET_FILE:bagnold>
           ${CMAKE_SOURCE_DIR}/studies/continuum_hopper/hopper.prm)
  set_tests_properties(cli.hopper PROPERTIES LABELS invariants)
  # The chute on 1 and 2 MPI processes must agree to solver tolerance (mpirun may run as root in containers).
  add_test(NAME cli.chute_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_chute_parallel.sh
           $<TARGET_FILE:bagnold-continuum> ${CMAKE_SOURCE_DIR}/studies/continuum/chute.prm
           ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_chute_summaries.py)
  set_tests_properties(cli.chute_parallel PROPERTIES LABELS invariants
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
  # The hopper likewise (discharge rate and samples; grid sequencing, orifice-rim and Kelly refinement).
  add_test(NAME cli.hopper_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_hopper_parallel.sh
           $<TARGET_FILE:bagnold-continuum> ${CMAKE_SOURCE_DIR}/studies/continuum_hopper/hopper.prm
           ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_hopper_summaries.py)
  set_tests_properties(cli.hopper_parallel PROPERTIES LABELS invariants
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
endif()

# Smoke versions of the studies (seconds each), so every study stays runnable.
# `bagnold study NAME --quick` for each registered study; the scripts assert the physics.
add_test(NAME cli.study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_study_command.sh $<TARGET_FILE:bagnold>
         ${CMAKE_SOURCE_DIR}/studies)
set_tests_properties(cli.study PROPERTIES LABELS unit)
foreach(study kinetic_theory stability speed_accuracy demo fig4 fig5 fig7)
  add_test(NAME studies.${study} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_study_${study}.sh $<TARGET_FILE:bagnold>)
  set_tests_properties(studies.${study} PROPERTIES LABELS studies ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()
# The review's structure figures (6, 8), glued spheres against cylinders, the stability maps, and
# DEM against the continuum on the fitted closure (chute and silo).
foreach(study fig6 fig8 glued_spheres stability_maps dem_vs_continuum)
  add_test(NAME studies.${study} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_study_${study}.sh $<TARGET_FILE:bagnold>)
  set_tests_properties(studies.${study} PROPERTIES LABELS studies ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()
add_test(NAME studies.continuum_stability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_study_continuum_stability.sh
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/studies/continuum_stability)
set_tests_properties(studies.continuum_stability PROPERTIES LABELS studies)
add_test(NAME validation.continuum_ill_posed_growth COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_continuum_ill_posed_growth.sh
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/studies/continuum_stability)
set_tests_properties(validation.continuum_ill_posed_growth PROPERTIES LABELS validation)
add_test(NAME studies.chute_dem COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_study_chute_dem.sh
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/studies/chute_dem)
set_tests_properties(studies.chute_dem PROPERTIES LABELS studies)

# The hopper scene on a tiny silo: pouring, discharge, mass balance, segregation of a two-label
# mix, and bad input (seconds).
add_test(NAME cli.dem_hopper COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_dem_hopper.sh $<TARGET_FILE:bagnold>
         ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny_hopper.prm)
set_tests_properties(cli.dem_hopper PROPERTIES LABELS invariants)
# A slot hopper of rods (true cylinders, AR 3) discharges with mass balance; scenes that rigid
# bodies cannot take are refused (seconds).
add_test(NAME cli.dem_rigid_hopper COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_dem_rigid_hopper.sh
         $<TARGET_FILE:bagnold> ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny_hopper.prm)
set_tests_properties(cli.dem_rigid_hopper PROPERTIES LABELS invariants)
# Rods of two sizes and of a size spread (each body the shape scaled) discharge with mass balance.
add_test(NAME cli.dem_sized_rod_hopper COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_dem_sized_rod_hopper.sh
         $<TARGET_FILE:bagnold> ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny_hopper.prm)
set_tests_properties(cli.dem_sized_rod_hopper PROPERTIES LABELS invariants)
# A thin chute of rods flowing on the rough base: profiles written, mass kept; short periods
# refused (seconds).
add_test(NAME cli.dem_rigid_chute COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_dem_rigid_chute.sh
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/studies/chute_dem/base.prm)
set_tests_properties(cli.dem_rigid_chute PROPERTIES LABELS invariants)
# The chute's sigma_yy(y) is the overburden away from the base and the free surface (spheres at rest
# with two kernel widths, flowing, and rods), and the basal normal stress is the weight per area
# (seconds).
add_test(NAME cli.chute_overburden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_chute_overburden.sh
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/studies/chute_dem/base.prm)
set_tests_properties(cli.chute_overburden PROPERTIES LABELS invariants)
# The flat-bottomed and conical cylindrical silos discharge with overlaps under 3% of d (seconds).
add_test(NAME cli.dem_cylinder_silo COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_dem_cylinder_silo.sh
         $<TARGET_FILE:bagnold> ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny_hopper.prm)
set_tests_properties(cli.dem_cylinder_silo PROPERTIES LABELS invariants)
add_test(NAME studies.hopper_dem COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_study_hopper_dem.sh
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/studies/hopper_dem)
set_tests_properties(studies.hopper_dem PROPERTIES LABELS studies)
add_test(NAME studies.continuum_hopper COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_study_continuum_hopper.sh
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/studies/continuum_hopper)
set_tests_properties(studies.continuum_hopper PROPERTIES LABELS studies)
