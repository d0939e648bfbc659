# Unit tests: exact results of single functions.
bagnold_add_test(unit_parameter_handler LABEL unit SOURCES test_parameter_handler.cpp LIBS bagnold_cli)
bagnold_add_test(unit_time_series_statistics LABEL unit SOURCES test_time_series_statistics.cpp LIBS bagnold_homogenization)
bagnold_add_test(unit_kinetic_theory LABEL unit SOURCES test_kinetic_theory.cpp LIBS bagnold_fitting)
bagnold_add_test(unit_closure_file LABEL unit SOURCES test_closure_file.cpp LIBS bagnold_fitting)
bagnold_add_test(unit_shape_contacts LABEL unit SOURCES test_shape_contacts.cpp LIBS bagnold_dem)
bagnold_add_test(unit_cylinder_contact_tracking LABEL unit SOURCES test_cylinder_contact_tracking.cpp LIBS bagnold_dem)
