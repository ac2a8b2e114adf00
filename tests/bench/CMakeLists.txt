# Benchmarks are programs that print figures; they are not tests.
add_executable(cuik_solve_bench solve_bench.cc)
target_link_libraries(cuik_solve_bench PRIVATE cuik_common CLI11::CLI11)
# Further benchmark programs: one .cc each, linked with everything.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
list(REMOVE_ITEM bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/solve_bench.cc)
foreach(source IN LISTS bench_sources)
  get_filename_component(stem ${source} NAME_WE)
  add_executable(cuik_${stem} ${source})
  target_link_libraries(cuik_${stem} PRIVATE cuik_client CLI11::CLI11)
  target_compile_definitions(cuik_${stem} PRIVATE CUIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CUIK_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
target_compile_definitions(cuik_solve_bench PRIVATE CUIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
