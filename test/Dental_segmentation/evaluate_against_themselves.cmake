# Runs evaluate_segmentation on the evaluation folder with the ground truth as prediction and
# checks that every file scores TSA 1 and that all teeth are found. When the folder is absent it
# prints "SKIP:", which the test's SKIP_REGULAR_EXPRESSION reports as skipped.
if(NOT IS_DIRECTORY "${EVAL_DIR}")
  message("SKIP: no evaluation folder at '${EVAL_DIR}' (set DENTAL_SEGMENTATION_EVAL_DIR)")
  return()
endif()
execute_process(COMMAND ${TOOL} --gt-dir ${EVAL_DIR} --pred-dir ${EVAL_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "evaluate_segmentation failed with ${rc}")
endif()
string(REGEX MATCH "([0-9]+) files, ([0-9]+) ground-truth teeth, ([0-9]+) found" m "${out}")
if(NOT m OR NOT CMAKE_MATCH_2 EQUAL CMAKE_MATCH_3 OR CMAKE_MATCH_1 EQUAL 0)
  message(FATAL_ERROR "not every tooth was found against itself: ${m}")
endif()
string(REGEX MATCH "worst +([0-9.]+)" w "${out}")
if(NOT CMAKE_MATCH_1 STREQUAL "1.000")
  message(FATAL_ERROR "worst TSA against itself is ${CMAKE_MATCH_1}, not 1.000")
endif()
