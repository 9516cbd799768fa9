# A consumer project that vendors Tandem with add_subdirectory.
cmake_minimum_required(VERSION 3.21)
project(tandem_subproject_consumer LANGUAGES CXX)
set(TANDEM_SOURCE_DIR "" CACHE PATH "Tandem's source tree")
add_subdirectory(${TANDEM_SOURCE_DIR} tandem)
add_executable(consumer ../consumer/main.cpp)
target_link_libraries(consumer PRIVATE tandem::tandem)
