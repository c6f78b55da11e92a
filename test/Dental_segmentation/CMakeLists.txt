# Test suite: few executables with many GoogleTest tests each (the CGAL headers compile slowly).
find_package(GTest REQUIRED)
include(GoogleTest)

set(DENTAL_SEGMENTATION_TEST_ENV "DENTAL_SEGMENTATION_EVAL_DIR=${DENTAL_SEGMENTATION_EVAL_DIR}")

add_executable(test_dental_segmentation
  test_named_parameters.cpp
  test_labeled_mesh_io.cpp
  test_teeth3ds_json.cpp
  test_evaluation.cpp
  test_synthetic_jaw.cpp
  test_harmonic_field.cpp
  test_real_scans.cpp
  test_synthetic_jaw_geometry.cpp
  test_tooth_detection.cpp
  test_gingiva_cut.cpp
  test_segment_teeth.cpp
  test_invariance.cpp
  test_bad_input.cpp
  test_tooth_review.cpp)
# Compiled as two unity files of 7 sources each (in this order: about 80 s and 60 s each, against
# 360 s for the 13 files one by one, most of it in parsing the same headers again); so the test
# files' helpers in their anonymous namespaces must not clash. Off for a faster rebuild of one
# file while editing it.
option(DENTAL_SEGMENTATION_TEST_UNITY_BUILD "Compile the test suite as two unity files" ON)
if(DENTAL_SEGMENTATION_TEST_UNITY_BUILD)
  set_target_properties(test_dental_segmentation PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
endif()
target_link_libraries(test_dental_segmentation PRIVATE dental_segmentation_compiled_tooth_meshes
                      nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_options(test_dental_segmentation PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
# the real scans' tooth positions (evaluation's reader of the originals' VTPs, zlib-compressed)
find_package(ZLIB REQUIRED)
target_include_directories(test_dental_segmentation PRIVATE ${PROJECT_SOURCE_DIR}/examples/Dental_segmentation)
target_link_libraries(test_dental_segmentation PRIVATE ZLIB::ZLIB)
gtest_discover_tests(test_dental_segmentation
  PROPERTIES ENVIRONMENT "${DENTAL_SEGMENTATION_TEST_ENV}"
  DISCOVERY_TIMEOUT 60)

# The evaluation tool on the real scans with the ground truth as prediction: TSA 1 everywhere.
add_test(NAME evaluate_real_scans_against_themselves
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:evaluate_segmentation> -DEVAL_DIR=${DENTAL_SEGMENTATION_EVAL_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/evaluate_against_themselves.cmake)
set_tests_properties(evaluate_real_scans_against_themselves PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")

# The example executables' error handling.
add_test(NAME executables_exit_codes_and_batch_mode
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:make_synthetic_jaw> -DEVAL=$<TARGET_FILE:evaluate_segmentation>
          -DCUT=$<TARGET_FILE:cut_gingiva> -DSEG=$<TARGET_FILE:segment_teeth> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/executables
          -P ${CMAKE_CURRENT_SOURCE_DIR}/executables_errors.cmake)

# segment_teeth's batch mode: 12 generated jaws and two bad files, 2 at a time; killed and run again.
if(UNIX)
  add_test(NAME segment_teeth_batch_mode
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_mode.sh $<TARGET_FILE:segment_teeth> $<TARGET_FILE:make_synthetic_jaw>
            ${CMAKE_CURRENT_BINARY_DIR}/batch_mode)
endif()

# segment_teeth's allocator settings change its speed, not its results.
if(UNIX)
  add_test(NAME segment_teeth_allocator_settings
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/allocator_settings.sh $<TARGET_FILE:segment_teeth> $<TARGET_FILE:make_synthetic_jaw>
            ${CMAKE_CURRENT_BINARY_DIR}/allocator_settings)
endif()

# The doc builds without warnings.
find_program(DOXYGEN_EXECUTABLE doxygen)
add_test(NAME doc_builds_without_warnings
  COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/doc -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_without_warnings.cmake)

# A user's own CMake project uses the package, through add_subdirectory and through an install.
add_test(NAME user_project_add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DMODE=subdirectory -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/user_project_sub -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/user_project.cmake)
add_test(NAME user_project_installed_config
  COMMAND ${CMAKE_COMMAND} -DMODE=installed -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/user_project_inst -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/user_project.cmake)

add_test(NAME user_project_compiled_library
  COMMAND ${CMAKE_COMMAND} -DMODE=compiled -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPACKAGE_BUILD=${PROJECT_BINARY_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/user_project_compiled -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/user_project.cmake)

# The README's code example runs.
add_test(NAME quick_start_example COMMAND quick_start WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The manual's stage-by-stage example checks each step's result and the correction.
add_test(NAME stage_by_stage_example COMMAND stage_by_stage)
add_test(NAME harmonic_field_example COMMAND harmonic_field_with_own_seeds ${CMAKE_CURRENT_BINARY_DIR}/harmonic_field.ply)

# The mutation fuzzer (fuzz_dental_segmentation.cpp): a short bounded pass per target in CI; run
# it longer by hand (--cases N, no --seconds).
# Its source compiles while the compiled library does (the sanitizer pass builds nothing else).
add_library(fuzz_dental_segmentation_objects OBJECT fuzz_dental_segmentation.cpp)
target_link_libraries(fuzz_dental_segmentation_objects PRIVATE dental_segmentation_compiled_interface)
target_compile_options(fuzz_dental_segmentation_objects PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
dental_segmentation_use_precompiled_headers(fuzz_dental_segmentation_objects)
add_executable(fuzz_dental_segmentation $<TARGET_OBJECTS:fuzz_dental_segmentation_objects>)
target_link_libraries(fuzz_dental_segmentation PRIVATE dental_segmentation_compiled)
foreach(target readers segment)
  add_test(NAME fuzz_${target}_short_pass
    COMMAND fuzz_dental_segmentation ${target} --cases 100000 --seconds 10 --seed 1 --timeout 60
            --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${target})
endforeach()

# ctest -j starts the tests of highest COST first; on a clean clone it has no timings of earlier
# runs, so these long ones (15 to 30 s each) would otherwise start anywhere, the last of them
# with the other core idle
set_tests_properties(user_project_add_subdirectory user_project_installed_config fuzz_segment_short_pass
                     executables_exit_codes_and_batch_mode PROPERTIES COST 30)
set_tests_properties(fuzz_readers_short_pass PROPERTIES COST 20)
