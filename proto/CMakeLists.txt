# The wire contract: cuik/v1/*.proto compiled to C++ messages and gRPC stubs, plus conversions
# to the solver's types.
set(CUIK_PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/cuik/v1/jobs.proto ${CMAKE_CURRENT_SOURCE_DIR}/cuik/v1/work.proto)
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${GEN_DIR})
set(CUIK_PROTO_SRCS "")
foreach(proto IN LISTS CUIK_PROTOS)
  get_filename_component(stem ${proto} NAME_WE)
  set(out ${GEN_DIR}/cuik/v1/${stem}.pb.cc ${GEN_DIR}/cuik/v1/${stem}.pb.h
          ${GEN_DIR}/cuik/v1/${stem}.grpc.pb.cc ${GEN_DIR}/cuik/v1/${stem}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND protobuf::protoc ARGS --proto_path=${CMAKE_CURRENT_SOURCE_DIR} --cpp_out=${GEN_DIR}
            --grpc_out=${GEN_DIR} --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin> ${proto}
    DEPENDS ${proto}
    COMMENT "protoc ${stem}.proto")
  list(APPEND CUIK_PROTO_SRCS ${GEN_DIR}/cuik/v1/${stem}.pb.cc ${GEN_DIR}/cuik/v1/${stem}.grpc.pb.cc)
endforeach()

add_library(cuik_proto STATIC ${CUIK_PROTO_SRCS} ${CMAKE_CURRENT_SOURCE_DIR}/convert.cc
            ${CMAKE_CURRENT_SOURCE_DIR}/atlas_convert.cc ${CMAKE_CURRENT_SOURCE_DIR}/world_convert.cc
            ${CMAKE_CURRENT_SOURCE_DIR}/plan_convert.cc ${CMAKE_CURRENT_SOURCE_DIR}/singular_convert.cc
            ${CMAKE_CURRENT_SOURCE_DIR}/solution_run.cc)
# Generated code is not ours to keep warning-free.
set_source_files_properties(${CUIK_PROTO_SRCS} PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(cuik_proto PUBLIC ${GEN_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(cuik_proto PUBLIC protobuf::libprotobuf gRPC::grpc++ cuik_common cuik_singular)
