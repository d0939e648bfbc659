# Test executables of label 'validation' (see ../CMakeLists.txt).
