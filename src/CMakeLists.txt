# One library per layer; dependencies point one way (STYLE.md):
# core <- geometry <- model <- avoidance <- sim  (vochart_core, no I/O, no rendering)
# vochart_core <- io (YAML, CSV/JSON) and <- chart (display lists) <- render <- report <- cli.
# Sources are globbed per folder so that a new file needs no edit here.

function(vochart_library name)
  cmake_parse_arguments(ARG "" "" "DIRS;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(sources)
  foreach(dir IN LISTS ARG_DIRS)
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE vochart_warnings ${ARG_PRIVATE_DEPS})
endfunction()

vochart_library(vochart_core DIRS core geometry model avoidance sim PUBLIC_DEPS Eigen3::Eigen)
vochart_library(vochart_io DIRS io PUBLIC_DEPS vochart_core PRIVATE_DEPS yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)

# --- end space-time -----------------------------------------------------------------------------

# The paper's scenarios are compiled into the binary so `vochart` with no arguments works anywhere.
set(VOCHART_EMBEDDED_SCENARIOS
    ${PROJECT_SOURCE_DIR}/scenarios/tian2015-scenario1.yaml
    ${PROJECT_SOURCE_DIR}/scenarios/tian2015-scenario2.yaml)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_cpp} "-DINPUTS=${VOCHART_EMBEDDED_SCENARIOS}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${VOCHART_EMBEDDED_SCENARIOS} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the default scenarios" VERBATIM)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(vochart_cli STATIC ${cli_sources} ${embedded_cpp})
target_include_directories(vochart_cli PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vochart_cli PRIVATE VOCHART_VERSION="${PROJECT_VERSION}")
target_link_libraries(vochart_cli PUBLIC vochart_io  PRIVATE vochart_warnings CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json)

add_executable(vochart main.cpp)
target_link_libraries(vochart PRIVATE vochart_cli vochart_warnings)
set_target_properties(vochart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
