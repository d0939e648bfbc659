# Statistical validations (minutes; run with ctest -L validation).
bagnold_add_test(validation_kinetic_theory LABEL validation SOURCES test_kinetic_theory_shear.cpp LIBS bagnold_shear_cell)
bagnold_add_test(validation_rigid_shear_cell_cylinders LABEL validation SOURCES test_rigid_shear_cell_cylinders.cpp LIBS bagnold_shear_cell)
