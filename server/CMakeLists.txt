# The coordinator: job bookkeeping, the SQLite job store, the gRPC services, and its executable.
add_library(cuik_server STATIC job_search.cc solution_log.cc job_store.cc wal_checkpointer.cc commit_log.cc job_manager.cc job_manager_complete.cc job_manager_events.cc
            job_manager_atlas.cc atlas_job.cc job_manager_plan.cc plan_job.cc job_manager_world.cc auth.cc services.cc metrics_http.cc)
target_link_libraries(cuik_server PUBLIC cuik_proto cuik_common SQLite::SQLite3 OpenSSL::Crypto spdlog::spdlog)

add_executable(cuik-coordinator coordinator_main.cc)
target_link_libraries(cuik-coordinator PRIVATE cuik_server gRPC::grpc++ absl::synchronization CLI11::CLI11
                      PkgConfig::JEMALLOC)  # its malloc replaces glibc's for the whole process
