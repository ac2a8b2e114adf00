# The kinematics and solving core: no network code. One folder per concept, one static library per
# group of folders; every .cc in a folder belongs to its library.

function(cuik_library name)
  cmake_parse_arguments(ARG "" "" "FOLDERS;DEPS" ${ARGN})
  set(sources "")
  foreach(folder IN LISTS ARG_FOLDERS)
    file(GLOB folder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cc)
    list(APPEND sources ${folder_sources})
  endforeach()
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  else()  # a folder with headers only (so far)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

cuik_library(cuik_core    FOLDERS interval diag system DEPS Threads::Threads)
cuik_library(cuik_input   FOLDERS expr param           DEPS cuik_core)
cuik_library(cuik_prepare FOLDERS prepare              DEPS cuik_core)
cuik_library(cuik_numeric FOLDERS numeric              DEPS cuik_core Eigen3::Eigen)
cuik_library(cuik_prune   FOLDERS prune                DEPS cuik_numeric cuik_core glpk::glpk Eigen3::Eigen)
cuik_library(cuik_solve   FOLDERS solve                DEPS cuik_prune cuik_prepare cuik_core spdlog::spdlog)
cuik_library(cuik_io      FOLDERS io problem           DEPS cuik_solve cuik_input nlohmann_json::nlohmann_json)

# Everything the core offers, for the CLI and the tests.
add_library(cuik_common INTERFACE)
target_link_libraries(cuik_common INTERFACE cuik_io cuik_solve cuik_prune cuik_numeric cuik_prepare cuik_input cuik_core)
