find_package(benchmark REQUIRED)
add_executable(bench_quasi_static bench_quasi_static.cpp)
target_link_libraries(bench_quasi_static PRIVATE rbsim benchmark::benchmark rbsim_warnings)
target_compile_definitions(bench_quasi_static PRIVATE RBSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
