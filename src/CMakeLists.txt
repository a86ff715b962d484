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

# Files compiled into the binary, so that `vochart` works from any folder: the paper's
# scenarios (the embedded default) and the report templates.
function(vochart_embed output function namespace header)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} "-DINPUTS=${ARGN}" -DFUNCTION=${function}
            -DNAMESPACE=${namespace} -DHEADER=${header} -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding ${function}" VERBATIM)
endfunction()
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp)
# The paper's scenarios (top level) first, then the sets in subfolders (Imazu), each sorted.
file(GLOB top_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
file(GLOB set_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*/*.yaml)
list(SORT top_scenarios)
list(SORT set_scenarios)
set(all_scenarios ${top_scenarios} ${set_scenarios})
vochart_embed(${embedded_cpp} embedded_scenarios vochart::cli cli/embedded.hpp ${all_scenarios})
set(templates_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
vochart_embed(${templates_cpp} embedded_templates vochart::report report/embedded_templates.hpp
              ${PROJECT_SOURCE_DIR}/templates/scenario.html.mustache
              ${PROJECT_SOURCE_DIR}/templates/index.html.mustache
              ${PROJECT_SOURCE_DIR}/templates/style.css)

# HTML reports: narrative, pages, batch index and JUnit; no Cairo (figures come in as data URIs).
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
add_library(vochart_report STATIC ${report_sources} ${templates_cpp})
target_include_directories(vochart_report PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vochart_report PUBLIC vochart_io PRIVATE vochart_warnings fmt::fmt nlohmann_json::nlohmann_json)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(vochart_cli STATIC ${cli_sources} ${embedded_cpp})
target_include_directories(vochart_cli PUBLIC ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vochart_cli PRIVATE VOCHART_VERSION="${PROJECT_VERSION}")
target_link_libraries(vochart_cli PUBLIC vochart_io vochart_report  PRIVATE vochart_warnings CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json)

add_executable(vochart main.cpp)
target_link_libraries(vochart PRIVATE vochart_cli vochart_warnings)
set_target_properties(vochart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
