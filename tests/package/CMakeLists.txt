# A consumer project that uses an installed Tandem through find_package.
cmake_minimum_required(VERSION 3.21)
project(tandem_package_consumer LANGUAGES CXX)
find_package(tandem 0.1 REQUIRED)
add_executable(consumer ../consumer/main.cpp)
target_link_libraries(consumer PRIVATE tandem::tandem)
