file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vochart_bench ${bench_sources})
target_link_libraries(vochart_bench PRIVATE vochart_io vochart_render vochart_render3d vochart_anim vochart_pipeline benchmark::benchmark vochart_warnings)
target_compile_definitions(vochart_bench PRIVATE VOCHART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The process benchmarks start the built binary, as a user would.
add_dependencies(vochart_bench vochart)
target_compile_definitions(vochart_bench PRIVATE VOCHART_BINARY="$<TARGET_FILE:vochart>")
