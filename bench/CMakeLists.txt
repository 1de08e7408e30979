add_executable(taut_bench bench_main.cpp bench_measure.cpp bench_identify.cpp bench_adsorb.cpp bench_tighten.cpp bench_pipeline.cpp bench_relax.cpp)
target_link_libraries(taut_bench PRIVATE taut benchmark::benchmark)
target_compile_definitions(taut_bench PRIVATE TAUT_DEFAULT_SHARED="${PROJECT_SOURCE_DIR}/../shared")
