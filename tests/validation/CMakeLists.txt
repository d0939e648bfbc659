# Statistical validations (minutes; run with ctest -L validation).
bagnold_add_test(validation_kinetic_theory LABEL validation SOURCES test_kinetic_theory_shear.cpp LIBS bagnold_shear_cell)
bagnold_add_test(validation_rigid_shear_cell_cylinders LABEL validation SOURCES test_rigid_shear_cell_cylinders.cpp LIBS bagnold_shear_cell)
bagnold_add_test(validation_rigid_shear_cell_superquadrics LABEL validation SOURCES test_rigid_shear_cell_superquadrics.cpp LIBS bagnold_shear_cell)
# The narrow phases against brute force on 1e5 poses per shape pair (the unit test runs 1e3).
bagnold_add_test(validation_pair_contacts_brute_force LABEL validation SOURCES ../unit/test_pair_contacts_brute_force.cpp LIBS bagnold_dem)
target_compile_definitions(validation_pair_contacts_brute_force PRIVATE BAGNOLD_BRUTE_FORCE_POSES=100000
                           BAGNOLD_BRUTE_FORCE_SUITE=PairContactsBruteForceValidation)
# Spherocylinders and cylinders of aspect ratio 6 packed to nu = 0.55 from the nematic start (about 16 + 41 CPU s).
bagnold_add_test(validation_rigid_packing_long_rods LABEL validation SOURCES test_rigid_packing_long_rods.cpp
                 LIBS bagnold_dem Eigen3::Eigen)
