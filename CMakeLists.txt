cmake_minimum_required(VERSION 3.21)  # PROJECT_IS_TOP_LEVEL; Debian 12 ships 3.25
project(tandem VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Human-robot teams from plain language: LTL, minimal DFAs and team planning")

include(GNUInstallDirs)  # must precede the INSTALL_INTERFACE below

option(TANDEM_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(TANDEM_BUILD_EXAMPLES "Build the examples (and the tandem tool)" ${PROJECT_IS_TOP_LEVEL})
option(TANDEM_BUILD_BENCHMARKS "Build the benchmark programs" OFF)
option(TANDEM_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(TANDEM_INSTALL "Generate install rules" ${PROJECT_IS_TOP_LEVEL})
option(TANDEM_WARNINGS_AS_ERRORS "Treat warnings as errors in our own targets" OFF)
option(TANDEM_SANITIZE "Build our own targets with -fsanitize=address,undefined" OFF)

find_package(Boost 1.81 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(tandem INTERFACE)
add_library(tandem::tandem ALIAS tandem)
target_include_directories(tandem INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tandem INTERFACE cxx_std_20)
target_link_libraries(tandem INTERFACE Boost::headers Eigen3::Eigen)

if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  include(cmake/tandemWarnings.cmake)
endif()

if(TANDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TANDEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(TANDEM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(TANDEM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(TANDEM_INSTALL)
  include(CMakePackageConfigHelpers)
  set(TANDEM_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/tandem)
  install(TARGETS tandem EXPORT tandemTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT tandemTargets NAMESPACE tandem:: DESTINATION ${TANDEM_CMAKE_DIR})
  configure_package_config_file(cmake/tandemConfig.cmake.in
    ${PROJECT_BINARY_DIR}/tandemConfig.cmake INSTALL_DESTINATION ${TANDEM_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/tandemConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/tandemConfig.cmake
                ${PROJECT_BINARY_DIR}/tandemConfigVersion.cmake DESTINATION ${TANDEM_CMAKE_DIR})
endif()
