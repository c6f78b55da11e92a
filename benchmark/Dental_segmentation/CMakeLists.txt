# Benchmarks: per-stage times, not timed tests.
foreach(name benchmark_harmonic_field benchmark_tooth_detection benchmark_gingiva_cut benchmark_segment_teeth)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dental_segmentation_compiled CLI11::CLI11)
  target_compile_options(${name} PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
  dental_segmentation_use_precompiled_headers(${name})
endforeach()
target_link_libraries(benchmark_harmonic_field PRIVATE nlohmann_json::nlohmann_json)
