# Closure laws as scalar-templated headers, shared by the fits (Ceres autodiff) and the continuum
# solver, and the closure.json file that carries a fitted law from one to the other.
# nlohmann-json (Debian nlohmann-json3-dev): a well-kept header-only JSON library; writing and
# validating JSON by hand would be more code than the fits themselves.
find_package(nlohmann_json 3.10 REQUIRED)
add_library(bagnold_fitting src/closure_file.cpp)
target_include_directories(bagnold_fitting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bagnold_fitting PRIVATE nlohmann_json::nlohmann_json)
