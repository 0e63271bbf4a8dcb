cmake_minimum_required(VERSION 3.19)
project(pcmdm CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_program(CCACHE ccache)
if(CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE})
endif()

option(PCMDM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PCMDM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

option(PCMDM_FUZZ "Build the libFuzzer targets of fuzz/ (clang; ASan + UBSan throughout)" OFF)
if(PCMDM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PCMDM_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DPCMDM_FUZZ=ON")
  endif()
  # Coverage for the fuzzer in every library it links; UB aborts, so libFuzzer records it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Torch REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# One static library per folder of src/. Plain C++ modules (no LibTorch) compile fast and stay
# reusable; modules marked TORCH get LibTorch and share one precompiled header.
set(PCMDM_PCH_DONOR "")
function(pcmdm_module name)
  cmake_parse_arguments(M "TORCH" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT srcs)  # a module still being written
    file(WRITE ${CMAKE_BINARY_DIR}/empty_${name}.cpp "")
    set(srcs ${CMAKE_BINARY_DIR}/empty_${name}.cpp)
  endif()
  add_library(pcmdm_${name} STATIC ${srcs})
  target_include_directories(pcmdm_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  foreach(d ${M_DEPS})
    target_link_libraries(pcmdm_${name} PUBLIC pcmdm_${d})
  endforeach()
  target_link_libraries(pcmdm_${name} PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
  if(M_TORCH)
    target_link_libraries(pcmdm_${name} PUBLIC ${TORCH_LIBRARIES})
    pcmdm_use_torch_pch(pcmdm_${name})
    set_target_properties(pcmdm_${name} PROPERTIES PCMDM_TORCH ON)
  endif()
endfunction()

# The torch PCH is built once (in pcmdm_torch_pch) and reused by every target that includes torch.
add_library(pcmdm_torch_pch STATIC ${CMAKE_SOURCE_DIR}/src/util/torch_pch.cpp)
target_link_libraries(pcmdm_torch_pch PUBLIC ${TORCH_LIBRARIES})
target_precompile_headers(pcmdm_torch_pch PRIVATE <torch/torch.h>)
function(pcmdm_use_torch_pch target)
  target_precompile_headers(${target} REUSE_FROM pcmdm_torch_pch)
endfunction()

pcmdm_module(util)
target_link_libraries(pcmdm_util PUBLIC ZLIB::ZLIB)
pcmdm_module(motion DEPS util)
pcmdm_module(io DEPS util motion)
target_link_libraries(pcmdm_io PUBLIC PkgConfig::LIBZIP ZLIB::ZLIB)
pcmdm_module(data DEPS util motion io)
pcmdm_module(render DEPS util motion io)  # io: reading an OUT_DIR (joints.npy)
pcmdm_module(export DEPS util motion io)  # decode + every output file format, plain C++
target_link_libraries(pcmdm_render PUBLIC PNG::PNG GIF::GIF)
pcmdm_module(diffusion TORCH DEPS util)
pcmdm_module(text TORCH DEPS util io)
pcmdm_module(model TORCH DEPS util io motion text diffusion)  # diffusion: the input skip's schedule
pcmdm_module(sampling TORCH DEPS util diffusion export model motion text)
pcmdm_module(train TORCH DEPS util data diffusion io model motion render text)
pcmdm_module(eval TORCH DEPS util data export io model motion render sampling text)
pcmdm_module(serve TORCH DEPS util diffusion export io model motion sampling text)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # libcpp-httplib-dev (a compiled library)
target_link_libraries(pcmdm_serve PRIVATE PkgConfig::HTTPLIB)

# Everything the binary links, also used by the end-to-end tests in tests/cli.
add_library(pcmdm_cli INTERFACE)
target_link_libraries(pcmdm_cli INTERFACE pcmdm_train pcmdm_eval pcmdm_serve pcmdm_sampling
                      pcmdm_render pcmdm_data pcmdm_io)
set_target_properties(pcmdm_cli PROPERTIES PCMDM_TORCH ON)

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(pcmdm ${cli_srcs})
target_link_libraries(pcmdm PRIVATE pcmdm_train pcmdm_eval pcmdm_serve pcmdm_sampling pcmdm_render
                      pcmdm_data pcmdm_io CLI11::CLI11)
pcmdm_use_torch_pch(pcmdm)

# Tests: tests/<module>/*.cpp becomes the executable test_<module>, linked to that module.
enable_testing()
include(GoogleTest)
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tests/*)
foreach(dir ${test_dirs})
  get_filename_component(mod ${dir} NAME)
  if(IS_DIRECTORY ${dir})
    file(GLOB tsrcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(tsrcs AND TARGET pcmdm_${mod})
      add_executable(test_${mod} ${tsrcs} ${CMAKE_SOURCE_DIR}/tests/test_support.cpp)
      target_include_directories(test_${mod} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
      target_link_libraries(test_${mod} PRIVATE pcmdm_${mod} GTest::gtest GTest::gtest_main)
      target_compile_definitions(test_${mod} PRIVATE
        PCMDM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PCMDM_BINARY_DIR="${CMAKE_BINARY_DIR}")
      get_target_property(is_torch pcmdm_${mod} PCMDM_TORCH)
      if(is_torch)
        pcmdm_use_torch_pch(test_${mod})
      endif()
      if(mod STREQUAL "cli")
        add_dependencies(test_${mod} pcmdm)
      endif()
      gtest_discover_tests(test_${mod} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
    endif()
  endif()
endforeach()

# The motion tests read the reference test vectors (.npy files) through io.
if(TARGET test_motion)
  target_link_libraries(test_motion PRIVATE pcmdm_io)
endif()
# The command-line tests train on the training tests' synthetic data set.
if(TARGET test_cli)
  target_sources(test_cli PRIVATE ${CMAKE_SOURCE_DIR}/tests/train/train_test_data.cpp)
  target_include_directories(test_cli PRIVATE ${CMAKE_SOURCE_DIR}/tests/train)
endif()
# The serve tests talk to the server through cpp-httplib's client.
if(TARGET test_serve)
  target_link_libraries(test_serve PRIVATE PkgConfig::HTTPLIB)
endif()
# The diffusion tests read the reference schedules (.npy files) through io.
if(TARGET test_diffusion)
  target_link_libraries(test_diffusion PRIVATE pcmdm_io)
endif()
# Data-parallel training on LibTorch's c10d (Gloo, NCCL).
include(${CMAKE_SOURCE_DIR}/cmake/distributed.cmake)

if(PCMDM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Root travel of real takes (docs/TRAINING.md, "Session 11"); plain C++.
add_executable(pcmdm_take_travel ${CMAKE_SOURCE_DIR}/bench/take_travel.cpp)
target_link_libraries(pcmdm_take_travel PRIVATE pcmdm_io pcmdm_motion)
set_target_properties(pcmdm_take_travel PROPERTIES EXCLUDE_FROM_ALL ON)

# The server's load test (scripts/load-test.sh): plain C++, talks to `pcmdm serve` over loopback.
add_executable(pcmdm_load_test ${CMAKE_SOURCE_DIR}/bench/load_test.cpp)
target_link_libraries(pcmdm_load_test PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(pcmdm_load_test PROPERTIES EXCLUDE_FROM_ALL ON)

# Operator-level profile of the denoiser's forward (docs/PERFORMANCE.md "Where the time goes").
add_executable(pcmdm_profile_forward ${CMAKE_SOURCE_DIR}/bench/profile_forward.cpp ${CMAKE_SOURCE_DIR}/src/cli/cpu_threads.cpp)
target_link_libraries(pcmdm_profile_forward PRIVATE pcmdm_model pcmdm_train)
pcmdm_use_torch_pch(pcmdm_profile_forward)
set_target_properties(pcmdm_profile_forward PROPERTIES EXCLUDE_FROM_ALL ON)

# Whether bfloat16 matrix products pay on this CPU (docs/TRAINING.md, "bf16 on the CPU").
add_executable(pcmdm_bf16_matmul ${CMAKE_SOURCE_DIR}/bench/bf16_matmul.cpp ${CMAKE_SOURCE_DIR}/src/cli/cpu_threads.cpp)
target_link_libraries(pcmdm_bf16_matmul PRIVATE pcmdm_util ${TORCH_LIBRARIES})
pcmdm_use_torch_pch(pcmdm_bf16_matmul)
set_target_properties(pcmdm_bf16_matmul PROPERTIES EXCLUDE_FROM_ALL ON)

# Where a frame-to-frame flicker enters: the sampling trace and the denoiser's temporal frequency
# response (docs/QUALITY.md).
add_executable(pcmdm_flicker_probe ${CMAKE_SOURCE_DIR}/bench/flicker_probe.cpp ${CMAKE_SOURCE_DIR}/src/cli/cpu_threads.cpp)
target_link_libraries(pcmdm_flicker_probe PRIVATE pcmdm_model pcmdm_sampling pcmdm_data pcmdm_train)
pcmdm_use_torch_pch(pcmdm_flicker_probe)
set_target_properties(pcmdm_flicker_probe PROPERTIES EXCLUDE_FROM_ALL ON)
add_executable(pcmdm_copy_probe ${CMAKE_SOURCE_DIR}/bench/copy_probe.cpp ${CMAKE_SOURCE_DIR}/src/cli/cpu_threads.cpp)
target_link_libraries(pcmdm_copy_probe PRIVATE pcmdm_model pcmdm_data pcmdm_train)
pcmdm_use_torch_pch(pcmdm_copy_probe)
set_target_properties(pcmdm_copy_probe PROPERTIES EXCLUDE_FROM_ALL ON)
