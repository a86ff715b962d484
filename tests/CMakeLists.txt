find_package(Catch2 2 REQUIRED)
find_package(ZLIB REQUIRED)  # tests only: an independent decoder of the PNGs we write
include(Catch)

# The locations of the repository, the binary and the build, compiled into one file only: every
# other test object is then the same in any clone, so a compiler cache serves it to a new one.
add_library(vochart_test_paths STATIC support/paths.cpp)
target_include_directories(vochart_test_paths PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vochart_test_paths PRIVATE VOCHART_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VOCHART_BINARY="$<TARGET_FILE:vochart>" VOCHART_BUILD_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(vochart_test_paths PRIVATE vochart_warnings)

# One test executable per folder of tests/, linked to the libraries it exercises. The tests of
# a layer (tests/<layer>/) may include that layer's private headers by bare name; every suite
# sees tests/ (support/: the runs, temporary paths and decoders the suites share).
function(vochart_test_suite name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_executable(tests_${name} ${sources})
  target_include_directories(tests_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(name IN_LIST VOCHART_LAYERS)
    target_include_directories(tests_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/${name})
    set_target_properties(tests_${name} PROPERTIES VOCHART_LAYER ${name})
  endif()
  target_link_libraries(tests_${name} PRIVATE ${ARG_LIBS} vochart_test_paths Catch2::Catch2WithMain
                        vochart_warnings)
  if(name STREQUAL "cli" OR name STREQUAL "browser")
    add_dependencies(tests_${name} vochart)  # these run the real binary
  endif()
  # --warn NoTests: a name ctest cannot pass back whole (a ";" splits it) fails instead of
  # running nothing.
  catch_discover_tests(tests_${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
                       PROPERTIES TIMEOUT 600)
endfunction()

vochart_test_suite(core LIBS vochart_core)
vochart_test_suite(geometry LIBS vochart_geometry vochart_core)
vochart_test_suite(model LIBS vochart_model vochart_core)
vochart_test_suite(avoidance LIBS vochart_avoidance vochart_core)
vochart_test_suite(sim LIBS vochart_io)
vochart_test_suite(colreg LIBS vochart_io)
vochart_test_suite(generate LIBS vochart_io)
vochart_test_suite(io LIBS vochart_io)
vochart_test_suite(image LIBS vochart_image ZLIB::ZLIB)
vochart_test_suite(chart LIBS vochart_chart vochart_io nlohmann_json::nlohmann_json)
vochart_test_suite(render LIBS vochart_render vochart_io ZLIB::ZLIB PkgConfig::CAIRO)
vochart_test_suite(scene3d LIBS vochart_scene3d vochart_io)
# GL tests compile only when VOCHART_HAS_OSMESA (see the #if in each file); the rest always run.
vochart_test_suite(render3d LIBS vochart_render3d vochart_io ZLIB::ZLIB)
vochart_test_suite(anim LIBS vochart_anim vochart_io ZLIB::ZLIB)
vochart_test_suite(report LIBS vochart_report vochart_io)
vochart_test_suite(fuzz LIBS vochart_chart vochart_io)  # replays tests/fuzz/corpus and regressions
vochart_test_suite(sweep LIBS vochart_pipeline nlohmann_json::nlohmann_json fmt::fmt)
vochart_test_suite(pipeline LIBS vochart_pipeline vochart_io ZLIB::ZLIB)
vochart_test_suite(cli LIBS vochart_io nlohmann_json::nlohmann_json ZLIB::ZLIB)
vochart_test_suite(browser LIBS vochart_anim vochart_report vochart_io nlohmann_json::nlohmann_json
                   ZLIB::ZLIB)

# Sweeps on the engines research groups run (scripts/cluster/): GNU parallel, and a single-node
# Slurm cluster the test starts and stops itself (root only; SKIPPED with the reason otherwise).
foreach(engine parallel slurm)
  add_test(NAME "sweep: shards run by ${engine} merge into the unsharded sweep"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/${engine}_test.sh $<TARGET_FILE:vochart>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties("sweep: shards run by ${engine} merge into the unsharded sweep"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 420)
endforeach()

# The layer graph checked against every #include, and every public header compiled alone.
add_subdirectory(architecture)
