# The Python binding (pybind11): the module _dental_segmentation and the package
# dental_segmentation, built into ${CMAKE_BINARY_DIR}/python (put it on PYTHONPATH).
# Debian's Python, for which pybind11-dev, python3-numpy and python3-pytest are installed, unless
# the user names another (-DPython3_EXECUTABLE=...)
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Dental_segmentation: pybind11 or the Python headers not found (Debian: pybind11-dev python3-dev); "
                 "no Python binding")
  return()
endif()
message(STATUS "Dental_segmentation: Python binding with pybind11 ${pybind11_VERSION} for Python ${Python3_VERSION}")
set(DENTAL_SEGMENTATION_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/dental_segmentation)
# NO_EXTRAS: no link-time optimisation of this large translation unit (it links the compiled library)
pybind11_add_module(_dental_segmentation NO_EXTRAS dental_segmentation_module.cpp)
target_link_libraries(_dental_segmentation PRIVATE dental_segmentation_compiled)
target_compile_options(_dental_segmentation PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
set_target_properties(_dental_segmentation PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DENTAL_SEGMENTATION_PYTHON_DIR})
foreach(file __init__.py batch.py)
  configure_file(dental_segmentation/${file} ${DENTAL_SEGMENTATION_PYTHON_DIR}/${file} COPYONLY)
endforeach()

if(DENTAL_SEGMENTATION_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest)
    message(STATUS "Dental_segmentation: python3-pytest or python3-numpy not found; no Python tests")
  else()
    add_test(NAME python_binding
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    add_test(NAME python_example
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/segment_and_correct.py "" ${CMAKE_CURRENT_BINARY_DIR}/example_output)
    set_tests_properties(python_example PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
    set_tests_properties(python_binding PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DS_SEGMENT_TEETH=$<TARGET_FILE:segment_teeth>;DS_TEST_DIR=${CMAKE_CURRENT_BINARY_DIR}/test_output")
  endif()
endif()
