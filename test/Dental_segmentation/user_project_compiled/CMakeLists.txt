# A user's own project that segments a Surface_mesh, linking the installed compiled library.
cmake_minimum_required(VERSION 3.16)
project(user_of_the_compiled_library CXX)
find_package(CGAL_Dental_segmentation REQUIRED)
add_executable(user_segment user_segment.cpp)
target_link_libraries(user_segment PRIVATE CGAL::Dental_segmentation_compiled)
