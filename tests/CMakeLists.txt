# Unit tests: every folder tests/unit/<name>/ with *_test.cc files becomes one GoogleTest binary
# cuik_<name>_tests, registered with CTest test by test.
include(GoogleTest)

file(GLOB unit_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir IN LISTS unit_dirs)
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  file(GLOB test_sources CONFIGURE_DEPENDS ${dir}/*_test.cc)
  if(NOT test_sources)
    continue()
  endif()
  add_executable(cuik_${name}_tests ${test_sources})
  target_link_libraries(cuik_${name}_tests PRIVATE cuik_client cuik_server cuik_worker cuik_common
                        GTest::gtest_main GTest::gmock)
  target_compile_definitions(cuik_${name}_tests PRIVATE
    CUIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CUIK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(cuik_${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()

if(CUIK_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The distributed smoke test: real coordinator and worker processes on loopback, kills included.
add_test(NAME DistributedSmokeTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke/distributed_smoke.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(DistributedSmokeTest PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Static check of deploy/ (Kubernetes, compose, Dockerfile, systemd): YAML parses and the objects'
# references agree; --self-test also proves broken copies are caught. Needs PyYAML (python3-yaml).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME DeployManifestsTest
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/deploy/check_deploy.py ${PROJECT_SOURCE_DIR} --self-test)
  set_tests_properties(DeployManifestsTest PROPERTIES TIMEOUT 60)
endif()

# Chaos: workers SIGKILLed at random and restarted during a job; the result must equal the
# embedded run's.
add_test(NAME ChaosSmokeTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke/chaos_smoke.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(ChaosSmokeTest PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

# The backup procedure of docs/operations.md (VACUUM INTO while running, restore, finish).
add_test(NAME BackupRestoreSmokeTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke/backup_smoke.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(BackupRestoreSmokeTest PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)

# Atlas jobs on real processes: a worker and the coordinator SIGKILLed mid-atlas; the atlas must be
# identical to the local one.
add_test(NAME AtlasSmokeTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke/atlas_smoke.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(AtlasSmokeTest PROPERTIES TIMEOUT 150 RUN_SERIAL TRUE)
add_subdirectory(browser)  # ViewerBrowserTest: cuik view in headless Chromium

# Planning and atlas jobs with collisions on real processes (the world shipped, a coordinator
# SIGKILL before any worker); path, tree and atlas identical to the local ones.
add_test(NAME PlanCollisionSmokeTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke/plan_collision_smoke.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(PlanCollisionSmokeTest PROPERTIES TIMEOUT 150 RUN_SERIAL TRUE)
# JOINTS worlds and --avoid-singularities on real processes: every file written identical to the
# local command's.
add_test(NAME PlanJointsSmokeTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke/plan_joints_smoke.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(PlanJointsSmokeTest PROPERTIES TIMEOUT 150 RUN_SERIAL TRUE)
