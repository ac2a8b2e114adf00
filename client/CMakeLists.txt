# The `cuik` command: a library of commands (also used by tests) and the executable.
file(GLOB CUIK_CLIENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM CUIK_CLIENT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(cuik_client STATIC ${CUIK_CLIENT_SOURCES})
target_link_libraries(cuik_client PUBLIC cuik_server cuik_worker cuik_proto cuik_common CLI11::CLI11 spdlog::spdlog)

add_executable(cuik main.cc)
target_link_libraries(cuik PRIVATE cuik_client)
target_link_libraries(cuik_client PUBLIC cuik_singular)
include(viewer/viewer.cmake)  # cuik view: three.js and the page, embedded
# Plots and the viewer are the client's alone: the coordinator and workers need no cairo.
target_link_libraries(cuik_client PUBLIC cuik_plot)
