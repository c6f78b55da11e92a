# Benchmarks: per-stage times, not timed tests.
add_executable(benchmark_harmonic_field benchmark_harmonic_field.cpp)
target_link_libraries(benchmark_harmonic_field PRIVATE dental_segmentation_compiled CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(benchmark_harmonic_field PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
