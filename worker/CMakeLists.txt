# The stateless worker: lease, explore, complete.
add_library(cuik_worker STATIC worker.cc task_pipeline.cc problem_cache.cc atlas_expansions.cc plan_attempts.cc)
target_link_libraries(cuik_worker PUBLIC cuik_proto cuik_common spdlog::spdlog)

add_executable(cuik-worker worker_main.cc)
target_link_libraries(cuik-worker PRIVATE cuik_worker gRPC::grpc++ CLI11::CLI11)
