cmake_minimum_required(VERSION 3.25)
project(fascia VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Frame-based meshless simulation of soft and connective tissue")

option(FASCIA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FASCIA_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(FASCIA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FASCIA_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang only; implies FASCIA_SANITIZE)" OFF)
option(FASCIA_NATIVE "Compile for the building machine's processor (-march=native: AVX2/AVX-512 for the kernels)" ON)
option(FASCIA_OPENMP "Thread the kernels with OpenMP" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Before any add_subdirectory: python/ registers tests too.
if(FASCIA_BUILD_TESTS)
  enable_testing()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# CHOLMOD (SuiteSparse, Debian's libsuitesparse-dev: no CMake package in Debian 12, so by path).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# SuiteSparse_config: its allocator hooks (solve/cholmod_block_cache.cpp).
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(fascia_cholmod INTERFACE)
target_include_directories(fascia_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(fascia_cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY})
if(FASCIA_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
if(FASCIA_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native FASCIA_HAS_MARCH_NATIVE)
  if(FASCIA_HAS_MARCH_NATIVE)
    # For every target here, and PUBLIC on fascia below: Eigen's fixed-size types must have the
    # same alignment in the library and in the programs that embed it.
    add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-march=native>)
    # GCC 12 reports false "may be used uninitialized" in its AVX-512 intrinsics under Eigen.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
    endif()
  endif()
endif()

# Warnings and sanitizers as interface targets, not global flags.
add_library(fascia_warnings INTERFACE)
target_compile_options(fascia_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)
add_library(fascia_sanitizers INTERFACE)
if(FASCIA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FASCIA_FUZZ=ON needs clang (libFuzzer): use the `fuzz` preset or -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(FASCIA_SANITIZE ON CACHE BOOL "" FORCE)
endif()
if(FASCIA_SANITIZE)
  target_compile_options(fascia_sanitizers INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fascia_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
if(FASCIA_FUZZ)
  # Coverage instrumentation for everything (library, CLI, tests); only fuzz/ links libFuzzer's main.
  # The tests of this build are the sanitizer suite: the coverage hooks are no-ops without libFuzzer.
  target_compile_options(fascia_sanitizers INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_library(fascia STATIC)
add_library(fascia::fascia ALIAS fascia)
target_include_directories(fascia PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fascia
  PUBLIC Eigen3::Eigen fascia_sanitizers
  PRIVATE fascia_warnings yaml-cpp nlohmann_json::nlohmann_json Threads::Threads fascia_cholmod)
if(FASCIA_OPENMP)
  target_link_libraries(fascia PUBLIC OpenMP::OpenMP_CXX)
endif()
if(FASCIA_NATIVE AND FASCIA_HAS_MARCH_NATIVE)
  target_compile_options(fascia PUBLIC $<$<COMPILE_LANGUAGE:CXX>:-march=native>)
endif()

# Each module lists its own sources.
foreach(module math assembly shape geometry material mesh fem shell model forces potentials solve scene builders io sim validate)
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
  message(STATUS "fascia: CUDA backend OFF (FASCIA_CUDA=${FASCIA_CUDA}, no usable CUDA compiler or switched off)")
endif()
# ---- end of the CUDA backend block -------------------------------------------------------

add_subdirectory(apps/fascia)

# ---- Python module (python/, docs/python.md) ----------------------------------------------
# AUTO: built when pybind11 and Python's headers are found (Debian: pybind11-dev, python3-dev),
# except under the sanitizers (an ASan library cannot be loaded into an uninstrumented python3).
set(FASCIA_PYTHON AUTO CACHE STRING "Build the Python module `fascia`: AUTO (when pybind11 is found), ON or OFF")
set_property(CACHE FASCIA_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(FASCIA_HAVE_PYTHON OFF)
if(NOT FASCIA_PYTHON STREQUAL "OFF" AND NOT FASCIA_SANITIZE)
  # Debian's python3 (the one python3-numpy and python3-pybind11 serve), not another earlier on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(FASCIA_HAVE_PYTHON ON)
  elseif(FASCIA_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "FASCIA_PYTHON=ON but pybind11 or Python's headers were not found (Debian: pybind11-dev python3-dev)")
  endif()
endif()
if(FASCIA_HAVE_PYTHON)
  set_target_properties(fascia PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
  # `fascia view` runs the module's viewer with this Python and this tree's package.
  target_compile_definitions(fascia_cli PRIVATE FASCIA_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}"
                                                FASCIA_PYTHON_PATH="${CMAKE_BINARY_DIR}/python")
  # ... and the CLI's build brings them along, so `fascia view` works wherever `fascia` was built.
  add_dependencies(fascia_cli fascia_python)
  if(TARGET fascia_viewer_page)
    add_dependencies(fascia_cli fascia_viewer_page)
  endif()
  message(STATUS "fascia: Python module ON (${Python3_EXECUTABLE})")
else()
  message(STATUS "fascia: Python module OFF (FASCIA_PYTHON=${FASCIA_PYTHON})")
endif()

if(FASCIA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FASCIA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(FASCIA_FUZZ)
  add_subdirectory(fuzz)
endif()
