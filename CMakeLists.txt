cmake_minimum_required(VERSION 3.20)
project(taut VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Shapes of thick, self-avoiding curves")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TAUT_BUILD_TESTS "Build the tests" ON)
option(TAUT_BUILD_BENCH "Build the benchmarks" ON)
option(TAUT_VIEWER "Bundle the 3D viewer of HTML reports (three.js; needs Node.js and npm at build time)" ON)
option(TAUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TAUT_PYTHON "Build the Python module taut (pybind11, numpy; docs/python.md)" ON)
option(TAUT_FUZZ "Build the libFuzzer targets of tests/fuzz only (clang; `make fuzz`)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

if(TAUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TAUT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(TAUT_BUILD_TESTS OFF)
  set(TAUT_BUILD_BENCH OFF)
  set(TAUT_VIEWER OFF)
  set(TAUT_PYTHON OFF)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TAUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(UMFPACK REQUIRED)
find_package(KLU REQUIRED)
find_package(muparser REQUIRED CONFIG)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED CONFIG)

include(GNUInstallDirs)

add_subdirectory(src)
if(TAUT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(apps/taut)
if(TAUT_PYTHON)
  add_subdirectory(python)
endif()

if(TAUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TAUT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# Installation: library, headers and a CMake package for find_package(taut).
include(CMakePackageConfigHelpers)
install(TARGETS taut EXPORT tautTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS taut_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/taut DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT tautTargets NAMESPACE taut:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut)
configure_package_config_file(cmake/tautConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tautConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tautConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tautConfig.cmake ${PROJECT_BINARY_DIR}/tautConfigVersion.cmake
              cmake/FindCHOLMOD.cmake cmake/FindUMFPACK.cmake cmake/FindKLU.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/taut)
