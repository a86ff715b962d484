# The layer graph, written once. src/CMakeLists.txt makes one library per layer from it
# (vochart_<layer>, sources src/<layer>/*.cpp, public headers include/vochart/<layer>/), and
# tests/architecture/check_layers.cmake checks every #include of include/ and src/ against it.
# docs/architecture.md explains the layers and the rules.
#
#   vochart_layer(<name> [PURE] [PUBLIC <layer|package>...] [PRIVATE <layer|package>...])
#
# PUBLIC: the layer's public headers include that layer's or package's headers (a user of this
# layer needs it too); PRIVATE: only its sources and private headers do. A layer may include
# the headers of every layer it reaches through these edges, and the headers of a package it
# names or that a layer it reaches exports PUBLIC. Every dependency named must be used, and
# PUBLIC ones by a public header. PURE layers (the simulation core) use only pure layers and
# the packages of VOCHART_PURE_PACKAGES.
#
# This file is read by CMake in project mode and in script mode (cmake -P); keep it to calls.

# Packages: a short name, its CMake target ("" for a header-only package without one), the
# include prefixes that are its headers, and OPTIONAL when the build may lack it.
function(vochart_package name target)
  cmake_parse_arguments(ARG "OPTIONAL" "" "HEADERS" ${ARGN})
  set(VOCHART_PACKAGES ${VOCHART_PACKAGES} ${name} PARENT_SCOPE)
  set(VOCHART_PACKAGE_${name}_TARGET "${target}" PARENT_SCOPE)
  set(VOCHART_PACKAGE_${name}_HEADERS "${ARG_HEADERS}" PARENT_SCOPE)
  set(VOCHART_PACKAGE_${name}_OPTIONAL ${ARG_OPTIONAL} PARENT_SCOPE)
endfunction()

function(vochart_layer name)
  cmake_parse_arguments(ARG "PURE" "" "PUBLIC;PRIVATE" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "vochart_layer(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  set(VOCHART_LAYERS ${VOCHART_LAYERS} ${name} PARENT_SCOPE)
  set(VOCHART_LAYER_${name}_PUBLIC "${ARG_PUBLIC}" PARENT_SCOPE)
  set(VOCHART_LAYER_${name}_PRIVATE "${ARG_PRIVATE}" PARENT_SCOPE)
  set(VOCHART_LAYER_${name}_PURE ${ARG_PURE} PARENT_SCOPE)
endfunction()

set(VOCHART_PACKAGES "")
set(VOCHART_LAYERS "")

vochart_package(eigen Eigen3::Eigen HEADERS "Eigen/")
vochart_package(yaml-cpp yaml-cpp HEADERS "yaml-cpp/")
vochart_package(fmt fmt::fmt HEADERS "fmt/")
vochart_package(json nlohmann_json::nlohmann_json HEADERS "nlohmann/")
vochart_package(cli11 CLI11::CLI11 HEADERS "CLI/")
vochart_package(cairo PkgConfig::CAIRO HEADERS "cairo")
vochart_package(fontconfig PkgConfig::FONTCONFIG HEADERS "fontconfig/")
vochart_package(isal PkgConfig::ISAL HEADERS "isa-l/")
vochart_package(libdeflate PkgConfig::LIBDEFLATE HEADERS "libdeflate")
vochart_package(nettle PkgConfig::NETTLE HEADERS "nettle/")
vochart_package(osmesa vochart_osmesa_api HEADERS "GL/" OPTIONAL)
vochart_package(mustache "" HEADERS "kainjow/")

# The simulation core: no I/O, no rendering, no file formats.
set(VOCHART_PURE_PACKAGES eigen)
# Headers no pure layer may include, whatever the package list says (I/O, rendering, formats).
set(VOCHART_PURE_FORBIDDEN_HEADERS cairo GL/ osmesa yaml-cpp/ nlohmann/ kainjow/ mustache fmt/ CLI/
    libdeflate isa-l/ nettle/ fstream iostream filesystem)

vochart_layer(core PURE PUBLIC eigen)
vochart_layer(geometry PURE PUBLIC eigen PRIVATE core)
vochart_layer(model PURE PUBLIC eigen PRIVATE core)
vochart_layer(avoidance PURE PUBLIC eigen geometry PRIVATE core)
vochart_layer(sim PURE PUBLIC eigen avoidance core model)
vochart_layer(generate PURE PUBLIC avoidance sim PRIVATE core model)

vochart_layer(io PUBLIC core sim generate PRIVATE avoidance model yaml-cpp fmt json)
vochart_layer(image PUBLIC core PRIVATE isal libdeflate)
vochart_layer(chart PUBLIC eigen sim PRIVATE core fmt)
vochart_layer(render PUBLIC chart image PRIVATE core cairo fontconfig)
vochart_layer(scene3d PUBLIC eigen chart sim PRIVATE core)
vochart_layer(render3d PUBLIC chart image scene3d sim PRIVATE core render cairo osmesa)
vochart_layer(anim PUBLIC chart image sim PRIVATE core render)
vochart_layer(report PUBLIC io sim PRIVATE avoidance core fmt json mustache nettle)
vochart_layer(pipeline PUBLIC anim chart io render report scene3d sim
              PRIVATE core fmt generate image render3d)
vochart_layer(cli PRIVATE anim chart core io image pipeline render3d report cli11 fmt)
