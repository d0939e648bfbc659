# Studies are driven by scripts and parameter files; the one program here is a probe of the machine
# for the performance studies.
find_package(Threads REQUIRED)
add_executable(core_round_trip performance/core_round_trip.cpp)
target_link_libraries(core_round_trip PRIVATE Threads::Threads)
