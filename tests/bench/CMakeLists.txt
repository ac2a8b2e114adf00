# Benchmarks are programs that print figures; they are not tests.
add_executable(cuik_solve_bench solve_bench.cc)
target_link_libraries(cuik_solve_bench PRIVATE cuik_common CLI11::CLI11)
target_compile_definitions(cuik_solve_bench PRIVATE CUIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
