# One static library per layer of cmake/layers.cmake (vochart_<layer>, from src/<layer>/*.cpp,
# linked as the graph says), then what is particular to a layer: generated sources, the
# optional GL backend, build options. Sources are globbed per folder, so a new file needs no
# edit here and a new layer is one line in cmake/layers.cmake.

# render3d: OSMesa is optional (Drake's optional engine). Without it a stub throws a clear
# InputError and kHasOsmesa is false; the GL backend and the stub exclude each other.
set(VOCHART_HAS_OSMESA OFF)
if(VOCHART_WITH_OSMESA)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND)
    set(VOCHART_HAS_OSMESA ON)
    # Its headers only: render3d loads libOSMesa when the 3D view is first drawn
    # (src/render3d/gl_api.hpp says why).
    add_library(vochart_osmesa_api INTERFACE)
    target_include_directories(vochart_osmesa_api INTERFACE ${OSMESA_INCLUDE_DIRS})
    target_link_libraries(vochart_osmesa_api INTERFACE ${CMAKE_DL_LIBS})
  else()
    message(WARNING "VOCHART_WITH_OSMESA is ON but pkg-config finds no osmesa: "
                    "the 3D space-time view will be unavailable")
  endif()
endif()
set(VOCHART_HAS_OSMESA ${VOCHART_HAS_OSMESA} CACHE INTERNAL "whether vochart_render3d has a GL backend")
if(VOCHART_HAS_OSMESA)
  set(VOCHART_render3d_EXCLUDED_SOURCES unavailable_backend.cpp)
else()
  set(VOCHART_render3d_EXCLUDED_SOURCES osmesa_context.cpp offscreen_renderer.cpp gl_world.cpp
      gl_api.cpp)
endif()

foreach(layer IN LISTS VOCHART_LAYERS)
  vochart_add_layer_library(${layer})
endforeach()

target_compile_definitions(vochart_render3d PUBLIC VOCHART_HAS_OSMESA=$<BOOL:${VOCHART_HAS_OSMESA}>)
# The supersampling box filter is a per-pixel loop that -O2 leaves scalar.
set_source_files_properties(render3d/supersample.cpp PROPERTIES COMPILE_OPTIONS -O3)

# chart: the palettes are data. data/*.json is turned into a C++ table at configure time
# (string(JSON)), so the binary needs no file at run time and no JSON parser; editing a palette
# re-configures.
set(VOCHART_PALETTE_FILES ${PROJECT_SOURCE_DIR}/data/s52-palettes.json ${PROJECT_SOURCE_DIR}/data/print-palette.json
    ${PROJECT_SOURCE_DIR}/data/figure-tokens.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VOCHART_PALETTE_FILES})
set(palette_rows "")
set(fill_floor_rows "")
foreach(palette_file IN LISTS VOCHART_PALETTE_FILES)
  file(READ ${palette_file} palette_json)
  # Optional: the least opacity of fills in a token, per palette.
  string(JSON floor_count ERROR_VARIABLE no_floors LENGTH "${palette_json}" fill_opacity_at_least)
  if(NOT no_floors)
    math(EXPR floor_last "${floor_count} - 1")
    foreach(p RANGE ${floor_last})
      string(JSON palette_name MEMBER "${palette_json}" fill_opacity_at_least ${p})
      string(JSON token_count LENGTH "${palette_json}" fill_opacity_at_least ${palette_name})
      math(EXPR token_last "${token_count} - 1")
      foreach(t RANGE ${token_last})
        string(JSON token MEMBER "${palette_json}" fill_opacity_at_least ${palette_name} ${t})
        string(JSON least GET "${palette_json}" fill_opacity_at_least ${palette_name} ${token})
        string(APPEND fill_floor_rows "    {\"${palette_name}\", \"${token}\", ${least}},\n")
      endforeach()
    endforeach()
  endif()
  string(JSON palette_count LENGTH "${palette_json}" palettes)
  math(EXPR palette_last "${palette_count} - 1")
  foreach(p RANGE ${palette_last})
    string(JSON palette_name MEMBER "${palette_json}" palettes ${p})
    string(JSON token_count LENGTH "${palette_json}" palettes ${palette_name})
    math(EXPR token_last "${token_count} - 1")
    foreach(t RANGE ${token_last})
      string(JSON token MEMBER "${palette_json}" palettes ${palette_name} ${t})
      string(JSON hex GET "${palette_json}" palettes ${palette_name} ${token})
      string(APPEND palette_rows "    {\"${palette_name}\", \"${token}\", \"${hex}\"},\n")
    endforeach()
  endforeach()
endforeach()
set(palette_cpp ${CMAKE_CURRENT_BINARY_DIR}/chart_palette_table.cpp)
file(CONFIGURE OUTPUT ${palette_cpp} CONTENT "// Generated from data/*.json by src/CMakeLists.txt; do not edit.
#include \"palette_table.hpp\"

namespace vochart::chart::detail {

std::span<const PaletteRow> palette_rows() {
  static const PaletteRow rows[] = {
${palette_rows}  };
  return rows;
}

std::span<const FillFloorRow> fill_floor_rows() {
  static const FillFloorRow rows[] = {
${fill_floor_rows}  };
  return rows;
}

}  // namespace vochart::chart::detail
" @ONLY)
target_sources(vochart_chart PRIVATE ${palette_cpp})

# Files compiled into the binary, so that `vochart` works from any folder: the paper's
# scenarios (the embedded default, pipeline) and the report templates (report).
function(vochart_embed output function namespace header)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} "-DINPUTS=${ARGN}" -DFUNCTION=${function}
            -DNAMESPACE=${namespace} -DHEADER=${header} -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding ${function}" VERBATIM)
endfunction()
set(templates_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
vochart_embed(${templates_cpp} embedded_templates vochart::report embedded_templates.hpp
              ${PROJECT_SOURCE_DIR}/templates/scenario.html.mustache
              ${PROJECT_SOURCE_DIR}/templates/index.html.mustache
              ${PROJECT_SOURCE_DIR}/templates/player.html.mustache
              ${PROJECT_SOURCE_DIR}/templates/replay.html.mustache
              ${PROJECT_SOURCE_DIR}/templates/sweep.html.mustache
              ${PROJECT_SOURCE_DIR}/templates/style.css)
target_sources(vochart_report PRIVATE ${templates_cpp})

set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cpp)
# The paper's scenarios (top level) first, then the sets in subfolders (Imazu), each sorted.
file(GLOB top_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
file(GLOB set_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*/*.yaml)
list(FILTER set_scenarios EXCLUDE REGEX "\\.sweep\\.yaml$")  # study specs (docs/sweeps.md)
list(SORT top_scenarios)
list(SORT set_scenarios)
vochart_embed(${embedded_cpp} embedded_scenarios vochart::pipeline embedded.hpp ${top_scenarios}
              ${set_scenarios})
target_sources(vochart_pipeline PRIVATE ${embedded_cpp})
target_compile_definitions(vochart_pipeline PRIVATE VOCHART_VERSION="${PROJECT_VERSION}")

# The program: the cli layer's main.cpp.
add_executable(vochart cli/main.cpp)
set_target_properties(vochart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(vochart PRIVATE vochart_cli vochart_warnings)
