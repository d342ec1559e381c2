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
foreach(module math shape geometry material mesh fem model forces solve scene io sim validate)
  include(src/fascia/${module}/sources.cmake)
endforeach()

# ---- Optional CUDA backend (src/fascia/gpu, docs/architecture.md "CUDA backend") ----------
# fascia_gpu_host: the flat tables and the CPU run of the backend's algorithm (always built).
# fascia_cuda: the kernels, built when a CUDA compiler is found (FASCIA_CUDA AUTO) or required (ON).
set(FASCIA_CUDA AUTO CACHE STRING "Build the CUDA backend: AUTO (when nvcc is found), ON or OFF")
set_property(CACHE FASCIA_CUDA PROPERTY STRINGS AUTO ON OFF)
add_library(fascia_gpu_host STATIC src/fascia/gpu/flat_tables.cpp)
target_link_libraries(fascia_gpu_host PUBLIC fascia PRIVATE fascia_warnings)
set(FASCIA_HAVE_CUDA OFF)
if(NOT FASCIA_CUDA STREQUAL "OFF")
  if(NOT DEFINED CMAKE_CUDA_COMPILER AND NOT DEFINED ENV{CUDACXX} AND EXISTS /usr/local/cuda/bin/nvcc)
    set(ENV{CUDACXX} /usr/local/cuda/bin/nvcc)
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90 CACHE STRING "CUDA architectures (90: H100; native: the build machine's GPU)")
    endif()
    enable_language(CUDA)
    find_package(CUDAToolkit REQUIRED)
    set(FASCIA_HAVE_CUDA ON)
  elseif(FASCIA_CUDA STREQUAL "ON")
    message(FATAL_ERROR "FASCIA_CUDA=ON but no CUDA compiler was found (set CMAKE_CUDA_COMPILER)")
  endif()
endif()
if(FASCIA_HAVE_CUDA)
  add_library(fascia_cuda STATIC src/fascia/gpu/gpu_backend.cpp src/fascia/gpu/gpu_kernels.cu)
  set_target_properties(fascia_cuda PROPERTIES CUDA_STANDARD 17 CUDA_STANDARD_REQUIRED ON)
  target_compile_options(fascia_cuda PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>)
  target_link_libraries(fascia_cuda PUBLIC fascia_gpu_host fascia PRIVATE CUDA::cudart)
  target_compile_definitions(fascia_cuda PUBLIC FASCIA_HAVE_CUDA=1)
  message(STATUS "fascia: CUDA backend ON (${CMAKE_CUDA_COMPILER}, architectures ${CMAKE_CUDA_ARCHITECTURES})")
else()
  message(STATUS "fascia: CUDA backend OFF (no CUDA compiler)")
endif()
# ---- end of the CUDA backend block -------------------------------------------------------

add_subdirectory(apps/fascia)

if(FASCIA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FASCIA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
