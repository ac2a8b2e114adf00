# `cuik view`'s page assets: three.js (installed from the npm registry by `npm ci`, pinned by
# package-lock.json here) and the viewer's own HTML and JavaScript, compiled into cuik_client as
# string literals by the cuik_embed_assets tool. Included from client/CMakeLists.txt.
set(CUIK_VIEWER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
set(CUIK_THREE_DIR ${CUIK_VIEWER_DIR}/node_modules/three)
set(CUIK_VIEWER_ASSETS
    page=${CUIK_VIEWER_DIR}/viewer.html
    viewer=${CUIK_VIEWER_DIR}/viewer.js
    three_core=${CUIK_THREE_DIR}/build/three.core.js
    three_module=${CUIK_THREE_DIR}/build/three.module.js
    three_orbit=${CUIK_THREE_DIR}/examples/jsm/controls/OrbitControls.js)

# The installed three.js must be the one the lock pins (after a version bump, configure again).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CUIK_VIEWER_DIR}/package-lock.json)
file(READ ${CUIK_VIEWER_DIR}/package-lock.json lock_text)
string(JSON CUIK_THREE_PINNED GET "${lock_text}" packages node_modules/three version)
set(three_installed "")
if(EXISTS ${CUIK_THREE_DIR}/package.json)
  file(READ ${CUIK_THREE_DIR}/package.json three_package)
  string(JSON three_installed GET "${three_package}" version)
endif()
if(NOT three_installed STREQUAL CUIK_THREE_PINNED)
  find_program(CUIK_NPM npm)
  if(CUIK_NPM)
    message(STATUS "three.js ${CUIK_THREE_PINNED} is not installed: running npm ci in ${CUIK_VIEWER_DIR}")
    execute_process(COMMAND ${CUIK_NPM} ci --no-audit --no-fund WORKING_DIRECTORY ${CUIK_VIEWER_DIR}
                    RESULT_VARIABLE npm_result)
  endif()
endif()
if(EXISTS ${CUIK_THREE_DIR}/package.json)
  file(READ ${CUIK_THREE_DIR}/package.json three_package)
  string(JSON three_installed GET "${three_package}" version)
  if(NOT three_installed STREQUAL CUIK_THREE_PINNED)
    message(FATAL_ERROR "three.js ${three_installed} is installed in ${CUIK_VIEWER_DIR}, but "
                        "package-lock.json pins ${CUIK_THREE_PINNED}: run `npm ci` there")
  endif()
endif()
foreach(asset IN LISTS CUIK_VIEWER_ASSETS)
  string(REGEX REPLACE "^[^=]*=" "" file ${asset})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "cuik view needs ${file}, which is missing. three.js is installed from the "
                        "npm registry by `npm ci` in ${CUIK_VIEWER_DIR} (deploy/install-deps.sh "
                        "runs it; it needs the Debian packages nodejs and npm).")
  endif()
  list(APPEND CUIK_VIEWER_ASSET_FILES ${file})
endforeach()
# three.module.js loads the core by this specifier, which the page points at an embedded copy.
file(READ ${CUIK_THREE_DIR}/build/three.module.js three_module_text)
string(FIND "${three_module_text}" "from './three.core.js'" three_core_import)
if(three_core_import EQUAL -1)
  message(FATAL_ERROR "${CUIK_THREE_DIR}/build/three.module.js does not import './three.core.js': "
                      "client/viewer/viewer.html's loader expects the three.js version pinned in "
                      "client/viewer/package-lock.json")
endif()

add_executable(cuik_embed_assets ${CUIK_VIEWER_DIR}/embed_assets.cc)
set(CUIK_VIEWER_ASSETS_CC ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc)
add_custom_command(
  OUTPUT ${CUIK_VIEWER_ASSETS_CC}
  COMMAND cuik_embed_assets ${CUIK_VIEWER_ASSETS_CC} ${CUIK_VIEWER_ASSETS}
  DEPENDS cuik_embed_assets ${CUIK_VIEWER_ASSET_FILES}
  COMMENT "Embedding three.js and the viewer page for cuik view")
target_sources(cuik_client PRIVATE ${CUIK_VIEWER_ASSETS_CC})
target_link_libraries(cuik_client PUBLIC cuik_view)
