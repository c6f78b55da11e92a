# Configures, builds and runs the tiny user project of user_project/ against the package, either
# with add_subdirectory(SOURCE_DIR) or with find_package(CGAL_Dental_segmentation) after an install.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "'${ARGN}' failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()
set(project ${SOURCE_DIR}/test/Dental_segmentation/user_project)
if(MODE STREQUAL "installed")
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK}/package -G ${GENERATOR}
      -DDENTAL_SEGMENTATION_BUILD_TESTS=OFF -DDENTAL_SEGMENTATION_BUILD_EXAMPLES=OFF
      -DDENTAL_SEGMENTATION_BUILD_BENCHMARKS=OFF -DDENTAL_SEGMENTATION_BUILD_LIBRARY=OFF
      -DDENTAL_SEGMENTATION_BUILD_PYTHON=OFF -DCMAKE_INSTALL_PREFIX=${WORK}/prefix)
  run(${CMAKE_COMMAND} --install ${WORK}/package)
  run(${CMAKE_COMMAND} -S ${project} -B ${WORK}/build -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${WORK}/prefix)
elseif(MODE STREQUAL "compiled")
  # this build's compiled library, installed with the headers; a program that segments a
  # Surface_mesh links it (user_project_compiled/)
  run(${CMAKE_COMMAND} --install ${PACKAGE_BUILD} --prefix ${WORK}/prefix)
  set(project ${SOURCE_DIR}/test/Dental_segmentation/user_project_compiled)
  run(${CMAKE_COMMAND} -S ${project} -B ${WORK}/build -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${WORK}/prefix
      -DCMAKE_BUILD_TYPE=Release)
  string(TIMESTAMP start "%s")
  run(${CMAKE_COMMAND} --build ${WORK}/build)
  string(TIMESTAMP end "%s")
  math(EXPR seconds "${end} - ${start}")
  message(STATUS "the user's program that segments a Surface_mesh compiled and linked in ${seconds} s (-O3)")
  run(${WORK}/build/user_segment)
  return()
else()
  run(${CMAKE_COMMAND} -S ${project} -B ${WORK}/build -G ${GENERATOR}
      -DDENTAL_SEGMENTATION_SOURCE_DIR=${SOURCE_DIR})
endif()
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${WORK}/build/user_program)
