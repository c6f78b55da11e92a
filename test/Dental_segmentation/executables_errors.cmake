# The example executables turn bad input into a one-line message and a distinct exit code.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/gt/sub)
function(expect_exit code)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${code})
    message(FATAL_ERROR "'${ARGN}' exited with ${rc}, expected ${code}:\n${out}${err}")
  endif()
endfunction()
expect_exit(1 ${TOOL} -o ${OUT}/x.ply --faces 10)
expect_exit(1 ${TOOL} -o ${OUT}/x.ply --missing 99)
expect_exit(1 ${TOOL} -o ${OUT}/x.ply --jaw sideways)
expect_exit(1 ${TOOL})
expect_exit(2 ${TOOL} -o ${OUT}/no/such/folder/x.ply --faces 5000)

# evaluate_segmentation: bad command lines (1), missing or wrong files (2), batch with a missing prediction (0)
expect_exit(1 ${EVAL})
expect_exit(1 ${EVAL} a.ply --gt-dir x)
execute_process(COMMAND ${TOOL} -o ${OUT}/gt/jaw.ply --faces 5000 --seed 3 RESULT_VARIABLE rc OUTPUT_QUIET)
execute_process(COMMAND ${TOOL} -o ${OUT}/gt/sub/other.ply --faces 5000 --seed 4 RESULT_VARIABLE rc2 OUTPUT_QUIET)
if(NOT rc EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "make_synthetic_jaw failed")
endif()
expect_exit(2 ${EVAL} ${OUT}/gt/jaw.ply ${OUT}/no_such_prediction.ply)
expect_exit(2 ${EVAL} ${OUT}/gt/jaw.ply ${OUT}/gt/sub/other.ply) # other faces
file(MAKE_DIRECTORY ${OUT}/pred/sub)
file(COPY ${OUT}/gt/sub/other.ply DESTINATION ${OUT}/pred/sub)
execute_process(COMMAND ${EVAL} --gt-dir ${OUT}/gt --pred-dir ${OUT}/pred --json ${OUT}/scores.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "jaw.ply[^\n]*no prediction: all gingiva" OR NOT out MATCHES "1 without prediction")
  message(FATAL_ERROR "batch mode with a missing prediction:\n${out}")
endif()
if(NOT EXISTS ${OUT}/scores.json)
  message(FATAL_ERROR "no JSON written")
endif()

# cut_gingiva: bad command lines (1), unreadable scan (2), a plaster model cut (0) with its planes
# printed, and the fallback (3) when the cut would have to be deeper than the scan
expect_exit(1 ${CUT})
expect_exit(1 ${CUT} ${OUT}/gt/jaw.ply ${OUT}/cut.ply --step 0)
file(WRITE ${OUT}/empty.ply "")
expect_exit(2 ${CUT} ${OUT}/empty.ply ${OUT}/cut.ply)
execute_process(COMMAND ${TOOL} -o ${OUT}/cast.ply --faces 8000 --seed 5 --style plaster RESULT_VARIABLE rc OUTPUT_QUIET)
execute_process(COMMAND ${CUT} ${OUT}/cast.ply ${OUT}/cast_cut.ply --kept ${OUT}/cast_kept.ply
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "<- chosen" OR NOT out MATCHES "cut at -[0-9.]+ mm \\(energy, closed scan\\)"
   OR NOT EXISTS ${OUT}/cast_cut.ply OR NOT EXISTS ${OUT}/cast_kept.ply)
  message(FATAL_ERROR "cut_gingiva on a plaster model exited with ${rc}:\n${out}${err}")
endif()
expect_exit(3 ${CUT} ${OUT}/cast.ply ${OUT}/cast_cut.ply --depth 80)
expect_exit(0 ${EVAL} --cut ${OUT}/cast.ply)

# segment_teeth: bad command lines (1), unreadable scan (2), not a dental arch (3), a bad seeds
# file (5), and a generated jaw segmented (0) with its scores against the file's labels and all
# outputs written
expect_exit(1 ${SEG})
expect_exit(1 ${SEG} ${OUT}/cast.ply --jaw sideways)
expect_exit(2 ${SEG} ${OUT}/empty.ply)
file(WRITE ${OUT}/octahedron.off "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n")
expect_exit(3 ${SEG} ${OUT}/octahedron.off)
file(WRITE ${OUT}/not_json.json "[{\"point\": [0, 0")
expect_exit(5 ${SEG} ${OUT}/cast.ply --seeds ${OUT}/not_json.json)
file(WRITE ${OUT}/both.json "[{\"point\": [0, 0, 0], \"label\": 1, \"fdi\": 44}]")
expect_exit(5 ${SEG} ${OUT}/cast.ply --seeds ${OUT}/both.json)
file(WRITE ${OUT}/unknown_key.json "[{\"label\": 1, \"fdi\": 44, \"jaw\": \"lower\"}]")
expect_exit(5 ${SEG} ${OUT}/cast.ply --seeds ${OUT}/unknown_key.json)
file(WRITE ${OUT}/bad_fdi.json "[{\"label\": 3, \"fdi\": 49}]")
expect_exit(5 ${SEG} ${OUT}/cast.ply --seeds ${OUT}/bad_fdi.json)
file(WRITE ${OUT}/far_point.json "[{\"point\": [0, 0, -500], \"fdi\": 44}]")
expect_exit(5 ${SEG} ${OUT}/cast.ply --seeds ${OUT}/far_point.json)
# a user's number: the generated cast's third tooth (45) is 44, the teeth beyond it move on to 38
file(WRITE ${OUT}/number.json "[{\"label\": 3, \"fdi\": 44}]")
execute_process(COMMAND ${SEG} ${OUT}/cast.ply --seeds ${OUT}/number.json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\n +3 +44 premolar" OR NOT out MATCHES "\n +14 +38 molar")
  message(FATAL_ERROR "segment_teeth --seeds with a number exited with ${rc}:\n${out}${err}")
endif()
expect_exit(1 ${SEG} ${OUT}/cast.ply --refinement-band -1)
file(WRITE ${OUT}/a_file "")
expect_exit(2 ${SEG} ${OUT}/cast.ply --teeth-dir ${OUT}/a_file/teeth)
execute_process(COMMAND ${SEG} ${OUT}/cast.ply -o ${OUT}/cast_labels.ply --json ${OUT}/cast_labels.json
                        --field ${OUT}/cast_field.ply --teeth-dir ${OUT}/cast_teeth --isoloop-cut ${OUT}/cast_isoloops.ply
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "against the file's labels: TSA_binary 0\\.9"
   OR NOT err MATCHES "segment_teeth: boundaries" OR NOT EXISTS ${OUT}/cast_labels.ply
   OR NOT EXISTS ${OUT}/cast_labels.json OR NOT EXISTS ${OUT}/cast_field.ply
   OR NOT out MATCHES "cast_teeth/tooth_36.ply: [0-9]+ faces from the scan, [0-9]+ left out, [0-9]+ hole\\(s\\) filled \\([0-9]+ faired\\), closed"
   OR NOT EXISTS ${OUT}/cast_teeth/tooth_41.ply OR out MATCHES "NOT closed" OR NOT EXISTS ${OUT}/cast_isoloops.ply)
  message(FATAL_ERROR "segment_teeth on a plaster model exited with ${rc}:\n${out}${err}")
endif()
# its labelled PLY scores like the printed line
execute_process(COMMAND ${EVAL} ${OUT}/cast.ply ${OUT}/cast_labels.ply --errors ${OUT}/cast_errors.ply
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
file(SIZE ${OUT}/cast_errors.ply errors_size)
if(NOT rc EQUAL 0 OR errors_size LESS 100000)
  message(FATAL_ERROR "evaluate_segmentation of segment_teeth's output exited with ${rc}:\n${out}")
endif()
