cmake_minimum_required(VERSION 3.25)
project(sisph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SISPH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SISPH_BUILD_TESTS "Build the test suite" ON)
option(SISPH_FUZZ "Build the libFuzzer target for the scene parser (clang; not in CI)" OFF)

# Warnings are errors for our own targets (applied through sisph_warnings).
add_library(sisph_warnings INTERFACE)
target_compile_options(sisph_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror -Wno-unused-parameter)
if(SISPH_SANITIZE)
  # -O1 -g1 (after the build type's -O2 -g): half the compile time of -O2 -g, line numbers kept in
  # the sanitizer reports.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SISPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SISPH_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Coverage for the fuzzer in every library; ASan + UBSan turn memory and UB errors into crashes.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
set(HDF5_PREFER_PARALLEL TRUE)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(Zoltan REQUIRED)
add_library(sisph_zoltan INTERFACE)
target_include_directories(sisph_zoltan SYSTEM INTERFACE ${Zoltan_INCLUDE_DIRS})
target_link_libraries(sisph_zoltan INTERFACE ${Zoltan_LIBRARIES} MPI::MPI_C)

include(cmake/SisphModule.cmake)
add_subdirectory(src)
add_subdirectory(apps)
if(SISPH_FUZZ)
  # The loader alone: sisph::config links scene, core and yaml-cpp, no PETSc, HDF5 or Zoltan.
  add_executable(fuzz_scene tests/fuzz/fuzz_scene.cpp)
  target_link_libraries(fuzz_scene PRIVATE sisph::config sisph_warnings)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
endif()

if(SISPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(cmake/SisphTesting.cmake)
  add_subdirectory(tests)
endif()
