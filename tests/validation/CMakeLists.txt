# Statistical validations (minutes; run with ctest -L validation).
bagnold_add_test(validation_kinetic_theory LABEL validation SOURCES test_kinetic_theory_shear.cpp LIBS bagnold_shear_cell)
