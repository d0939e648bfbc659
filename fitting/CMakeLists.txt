# Closure laws as scalar-templated headers, shared by the fits (Ceres autodiff) and the continuum
# solver, and the closure.json file that carries a fitted law from one to the other.
add_library(bagnold_fitting src/closure_file.cpp)
target_include_directories(bagnold_fitting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bagnold_fitting PRIVATE nlohmann_json::nlohmann_json)
