# libFuzzer targets (clang only, CUIK_BUILD_FUZZERS=ON): the .cuik, .param, .world and .sol
# readers and SubmitJob handling. Build and run them with tests/fuzz/run_fuzzers.sh, which
# configures a separate build folder with -fsanitize=fuzzer-no-link,address for the libraries.
foreach(target cuik_reader param_reader world_reader sol_reader submit_job)
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_include_directories(${target}_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
target_link_libraries(cuik_reader_fuzz PRIVATE cuik_input)
target_link_libraries(param_reader_fuzz PRIVATE cuik_input)
target_link_libraries(world_reader_fuzz PRIVATE cuik_world)
target_link_libraries(sol_reader_fuzz PRIVATE cuik_io)
target_link_libraries(submit_job_fuzz PRIVATE cuik_server)
