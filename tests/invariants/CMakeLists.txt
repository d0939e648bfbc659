# Physical invariants against closed-form results (seconds each).
bagnold_add_test(invariants_two_body_impact LABEL invariants SOURCES test_two_body_impact.cpp LIBS bagnold_dem)
bagnold_add_test(invariants_conservation LABEL invariants SOURCES test_conservation.cpp LIBS bagnold_dem)
bagnold_add_test(invariants_lees_edwards LABEL invariants SOURCES test_lees_edwards.cpp LIBS bagnold_dem)
bagnold_add_test(invariants_shear_cell LABEL invariants SOURCES test_shear_cell.cpp LIBS bagnold_shear_cell)
bagnold_add_test(invariants_rigid_body_rotation LABEL invariants SOURCES test_rigid_body_rotation.cpp LIBS bagnold_dem)
bagnold_add_test(invariants_rigid_impacts LABEL invariants SOURCES test_rigid_impacts.cpp LIBS bagnold_dem)
bagnold_add_test(invariants_rigid_gas LABEL invariants SOURCES test_rigid_gas.cpp LIBS bagnold_dem)
