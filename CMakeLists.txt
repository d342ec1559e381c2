cmake_minimum_required(VERSION 3.25)
project(fascia VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Frame-based meshless simulation of soft and connective tissue")

option(FASCIA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FASCIA_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(FASCIA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Warnings and sanitizers as interface targets, not global flags.
add_library(fascia_warnings INTERFACE)
target_compile_options(fascia_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local)
add_library(fascia_sanitizers INTERFACE)
if(FASCIA_SANITIZE)
  target_compile_options(fascia_sanitizers INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fascia_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

add_library(fascia STATIC)
add_library(fascia::fascia ALIAS fascia)
target_include_directories(fascia PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fascia
  PUBLIC Eigen3::Eigen fascia_sanitizers
  PRIVATE fascia_warnings yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)

# Each module lists its own sources.
foreach(module math shape geometry material mesh fem shell model forces solve scene io sim validate)
  include(src/fascia/${module}/sources.cmake)
endforeach()

add_subdirectory(apps/fascia)

if(FASCIA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FASCIA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
