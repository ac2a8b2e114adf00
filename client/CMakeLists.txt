file(GLOB CUIK_CLIENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(cuik ${CUIK_CLIENT_SOURCES})
target_link_libraries(cuik PRIVATE cuik_server cuik_worker cuik_proto cuik_common CLI11::CLI11 spdlog::spdlog)
