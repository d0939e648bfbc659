# The deal.II continuum solver: rheology (unit), manufactured solution and the Bagnold chute (invariants).
bagnold_add_test(invariants_chute LABEL invariants SOURCES test_chute.cpp LIBS bagnold_continuum)
bagnold_add_test(invariants_manufactured_stokes LABEL invariants SOURCES test_manufactured_stokes.cpp LIBS bagnold_continuum)
bagnold_add_test(invariants_chute_command LABEL invariants SOURCES test_chute_command.cpp LIBS bagnold_continuum_commands)
bagnold_add_test(unit_continuum_rheology LABEL unit SOURCES test_rheology.cpp LIBS bagnold_continuum)
bagnold_add_test(invariants_hopper LABEL invariants SOURCES test_hopper.cpp LIBS bagnold_continuum)
bagnold_add_test(unit_chute_stability LABEL unit SOURCES test_chute_stability.cpp LIBS bagnold_continuum)
bagnold_add_test(invariants_coulomb_wall LABEL invariants SOURCES test_coulomb_wall.cpp LIBS bagnold_continuum)
bagnold_add_test(unit_numerical_viscosity_output LABEL unit SOURCES test_numerical_viscosity_output.cpp LIBS bagnold_continuum)
